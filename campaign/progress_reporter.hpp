#pragma once
// Campaign progress for a person watching: trials done out of the total, failing trials,
// rate and estimated time left. On a terminal one line is rewritten in place ('\r'); in a log
// file a plain line is written every few seconds.
#include <cstdint>
#include <ostream>
#include <string>

namespace handover {

struct CampaignProgress {
  uint64_t done = 0;       // finished trials, resumed ones included
  uint64_t total = 0;      // planned trials (the budget, under a sequential test)
  uint64_t failures = 0;   // finished trials in which some property did not hold
  uint64_t run_now = 0;    // trials run by this invocation; the rate counts only these
  double elapsed_s = 0.0;  // since this invocation started running trials
};

// "37/100 trials, 2 failing, 12.5 trials/s, ETA 5 s"
std::string format_progress(const CampaignProgress& progress);

class ProgressReporter {
 public:
  // `terminal`: rewrite a single line; otherwise print a line at most every `interval_s`.
  ProgressReporter(std::ostream& stream, bool terminal, double interval_s = 5.0);

  // Prints unless the previous print was less than the interval ago (by progress.elapsed_s).
  void report(const CampaignProgress& progress);
  // Always prints, with the trials done as the total, and ends the line a terminal was rewriting.
  void finish(const CampaignProgress& progress);

 private:
  std::ostream& stream_;
  bool terminal_;
  double interval_s_;
  double last_print_s_ = 0.0;
  bool printed_ = false;
};

}  // namespace handover
