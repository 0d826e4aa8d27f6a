#pragma once
// The per-trial log of a campaign, trials.jsonl: one JSON object per finished trial, appended
// and flushed as trials finish (in completion order), so an interrupted campaign can resume.
#include <cstdint>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace handover {

// What one trial reports: a verdict per property name (true: the property held) and anything
// else worth keeping (fault parameters, margins...).
struct TrialOutcome {
  std::map<std::string, bool> verdicts;
  nlohmann::json details = nlohmann::json::object();
};

// Verdicts named outcome.<name> are indicators (which way a trial ended) whose rates the
// campaign reports, not requirements: a trial fails when one of its other verdicts is false.
bool is_indicator(const std::string& verdict);
bool any_requirement_failed(const TrialOutcome& outcome);

struct TrialRecord {
  uint64_t index = 0;
  TrialOutcome outcome;
  double duration_s = 0.0;  // wall time of this trial's run
};

nlohmann::json to_json(const TrialRecord& record);
// Throws std::invalid_argument when `value` is not a trial record.
TrialRecord trial_record_from_json(const nlohmann::json& value);

// Reads a trial log left by an earlier run one line at a time, handing each record to `take` in
// file order (memory: one line, and a bit per index to find repeats). A last line without its
// newline (the run was killed mid-write) is dropped and cut from the file so appending resumes
// cleanly; any other malformed line, or an index seen twice, is an InputError naming the line.
void read_trial_log(const std::string& path, const std::function<void(TrialRecord)>& take);
// The same, all records at once, sorted by index (small logs: tests, reports of one figure).
std::vector<TrialRecord> recover_trial_log(const std::string& path);

class TrialLogWriter {
 public:
  explicit TrialLogWriter(const std::string& path);  // appends; creates the file if absent

  // Writes one line and flushes it; throws InputError if the write fails.
  void append(const TrialRecord& record);

 private:
  std::string path_;
  std::ofstream stream_;
};

}  // namespace handover
