#include "properties/failure_traces.hpp"

#include <filesystem>

namespace handover {

FailureTraces::FailureTraces(std::string directory, const CampaignConfig& config,
                             KeptFailureCounts counts)
    : directory_(std::move(directory)), provisional_(config, counts) {}

std::string FailureTraces::path(uint64_t trial) const {
  return directory_ + "/trial_" + std::to_string(trial) + ".csv";
}

void FailureTraces::offer(uint64_t trial, const TrialOutcome& outcome, const Trace& trace) {
  {
    // A trial outside the kept ones of those seen so far stays outside as more arrive.
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!provisional_.add(trial, outcome)) return;
  }
  std::filesystem::create_directories(directory_);
  write_trace(trace, path(trial));
}

std::vector<uint64_t> FailureTraces::prune(const std::set<uint64_t>& kept) const {
  namespace fs = std::filesystem;
  std::set<uint64_t> found;
  if (fs::is_directory(directory_))
    for (const fs::directory_entry& entry : fs::directory_iterator(directory_)) {
      const std::string name = entry.path().filename().string();
      if (entry.path().extension() == ".partial") {  // a trace a kill cut short
        fs::remove(entry.path());
        continue;
      }
      if (name.rfind("trial_", 0) != 0 || entry.path().extension() != ".csv") continue;
      const std::string number = name.substr(6, name.size() - 10);
      if (number.empty() || number.find_first_not_of("0123456789") != std::string::npos) continue;
      const uint64_t trial = std::stoull(number);
      if (kept.count(trial))
        found.insert(trial);
      else
        fs::remove(entry.path());
    }
  std::vector<uint64_t> missing;
  for (uint64_t trial : kept)
    if (!found.count(trial)) missing.push_back(trial);
  return missing;
}

}  // namespace handover
