#pragma once
// The validation CSV of a falsification report, as ARCH-COMP asks for: one row per run
// (property, optimiser, seed, trial, simulations, first_failure, falsified, robustness, then
// every parameter of the campaign at the lowest robustness), and its re-simulation: each
// falsified row is run again from the CSV's numbers alone and must fail again (ρ < 0).
#include <ostream>
#include <string>
#include <vector>

#include "properties/falsification_report.hpp"

namespace handover {

void write_validation_csv(const FalsificationReport& report, std::ostream& out);

struct ValidationResult {
  int line = 0;  // of the row in the CSV
  std::string property;
  uint64_t trial = 0;
  std::string recorded;     // the robustness the search found, as written
  double robustness = 0.0;  // re-simulated
  bool fails_again() const { return robustness < 0.0; }
};

struct ValidationSummary {
  std::vector<ValidationResult> results;  // the falsified rows, in file order
  uint64_t not_falsified = 0;             // rows with nothing to confirm
  bool all_fail_again() const;
  std::string table() const;
};

// Throws InputError naming the file, line and column for a malformed CSV, a column that is no
// parameter of the campaign or a parameter without a column, and std::invalid_argument for a
// property the campaign does not check. The rows run on `threads` threads (0: all cores).
ValidationSummary validate_falsifications(const HandoverCampaign& campaign,
                                          const std::string& csv_path, int threads);

}  // namespace handover
