#pragma once
// Coverage of the hybrid automaton: which of the model's command outcomes (Table 1's entries:
// command, mode before, mode after) a campaign's trials realised, under which faults, and how
// often and how fast the estimator's MAP mode caught each. Read from the true modes of the
// traces, so a plant's physics can also show outcomes the model calls impossible.
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "campaign/trial_log.hpp"
#include "core/trace.hpp"
#include "pha/model.hpp"
#include "pha/trace_estimation.hpp"

namespace handover {

// One realised command outcome of one trial. A command with no name ("") stands for a true
// mode change outside every command window (a drop, on a contact plant).
struct CommandOutcome {
  std::string command;
  std::string from, to;  // true grasp modes before the command and after it acted
  // When the outcome took effect: the true change, or the window's start when the mode stayed.
  double start_s = 0.0;
  // From start_s until the MAP mode first equals `to`, searched up to the next true change;
  // none when it never did.
  std::optional<double> caught_after_s;
};

// The command outcomes of a trace with true modes and its estimate rows (one per sample). A
// command's outcome is the first true mode change inside its window or within one window length
// after it (a hand told to act late); none means the mode stayed.
std::vector<CommandOutcome> command_outcomes(const Trace& trace,
                                             const std::vector<EstimateRow>& estimates);

nlohmann::json to_json(const std::vector<CommandOutcome>& outcomes);

struct CoverageEntry {
  std::string command, from, to;
  double model_probability = 0.0;  // Table 1's; 0 for an outcome the model calls impossible
  struct Count {
    int occurrences = 0;
    int caught = 0;
    double delay_sum_s = 0.0;  // over the caught ones
  };
  Count all;
  std::map<std::string, Count> by_fault;  // "no fault" for trials without one
};

struct Coverage {
  std::vector<std::string> fault_kinds;  // "no fault" first, then the kinds the trials named
  std::vector<CoverageEntry> entries;    // every Table 1 entry with p > 0, then the rest seen
  int trials = 0;                        // trials whose details carried command outcomes
  std::vector<const CoverageEntry*> never_exercised() const;
  std::string table() const;
  nlohmann::json to_json() const;
  // The entry of this outcome, appended when new.
  size_t entry(const std::string& command, const std::string& from, const std::string& to);
};

// Coverage over trial records fed one at a time (memory: the table, not the trials).
class CoverageTally {
 public:
  explicit CoverageTally(const PhaModel& model);
  // Counts the record's details.command_outcomes and details.faults (hand-over campaign
  // trials; records without them, such as errored trials, are skipped). Throws
  // std::invalid_argument, naming the trial, for a command or mode the model does not know.
  void add(const TrialRecord& record);
  const Coverage& coverage() const { return coverage_; }

 private:
  const PhaModel& model_;
  Coverage coverage_;
};

}  // namespace handover
