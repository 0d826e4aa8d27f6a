#pragma once
// `handover campaign --falsify`: the falsification options of the campaign command, its runs
// (one search, or an ARCH-COMP-style report of --repeat runs per property) and --validate,
// which re-simulates the falsifying rows of a validation CSV.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "campaign/falsification.hpp"
#include "properties/handover_campaign.hpp"

namespace handover::cli {

struct FalsifyCommandOptions {
  std::vector<std::string> properties;  // --falsify, repeatable or comma-separated
  std::string optimiser = "compass";
  std::optional<uint64_t> repeat;  // given: runs per property, each stopping at its first failure
  std::string validate;            // a validation CSV to re-simulate
  FalsificationOptions search;
};

void add_falsify_options(CLI::App& command, FalsifyCommandOptions& options);
// Throws std::invalid_argument for --repeat without --falsify, or --falsify with --validate.
void check_falsify_options(const FalsifyCommandOptions& options);

// Writes <output>/falsification.json and <output>/falsification.csv (the caller has checked
// that both can be written) and prints the result or the report's table.
void run_falsification(const HandoverCampaign& campaign, const FalsifyCommandOptions& options,
                       uint64_t trial, int threads, const std::string& output);

// Prints each falsified row re-simulated; exit 2 when one of them does not fail again.
void run_validation(const HandoverCampaign& campaign, const std::string& csv, int threads);

}  // namespace handover::cli
