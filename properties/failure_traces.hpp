#pragma once
// The failing traces of a campaign on disk, failures/trial_<i>.csv, bounded: while trials run, a
// failing trial's trace is written only when it may end among the kept failures (KeptFailures:
// the worst few per property and the first few); after the campaign, prune() removes those that
// did not stay kept. Every other failure is rerun from its index (`handover campaign <file>
// --trial <i> --trace t.csv`).
#include <cstdint>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "core/trace.hpp"
#include "properties/kept_failures.hpp"

namespace handover {

class FailureTraces {
 public:
  FailureTraces(std::string directory, const CampaignConfig& config, KeptFailureCounts counts);

  // Called from the trial threads: writes the trace of a failing trial that may stay kept.
  void offer(uint64_t trial, const TrialOutcome& outcome, const Trace& trace);
  // Removes every trace of a trial outside `kept`, and traces a kill left half-written; returns
  // the trials of `kept` that have none
  // (run by an earlier invocation that did not keep them, or deleted since).
  std::vector<uint64_t> prune(const std::set<uint64_t>& kept) const;

  const std::string& directory() const { return directory_; }
  std::string path(uint64_t trial) const;

 private:
  std::string directory_;
  std::mutex mutex_;
  KeptFailures provisional_;  // over the trials this process has run
};

}  // namespace handover
