#include "campaign/progress_reporter.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace handover {
namespace {

// A terminal is redrawn often enough to look live, not so often that printing costs time.
constexpr double kTerminalInterval_s = 0.2;

std::string format_duration(double seconds) {
  const auto whole = static_cast<uint64_t>(std::llround(seconds));
  if (whole < 60) return std::to_string(whole) + " s";
  if (whole < 3600) return std::to_string(whole / 60) + " min " + std::to_string(whole % 60) + " s";
  return std::to_string(whole / 3600) + " h " + std::to_string(whole % 3600 / 60) + " min";
}

}  // namespace

std::string format_progress(const CampaignProgress& progress) {
  std::ostringstream text;
  text << progress.done << "/" << progress.total << " trials, " << progress.failures << " failing";
  if (progress.run_now > 0 && progress.elapsed_s > 0.0) {
    const double rate = static_cast<double>(progress.run_now) / progress.elapsed_s;
    char rate_text[32];
    std::snprintf(rate_text, sizeof rate_text, "%.3g", rate);
    text << ", " << rate_text << " trials/s";
    if (progress.total > progress.done) {
      text << ", ETA "
           << format_duration(static_cast<double>(progress.total - progress.done) / rate);
    }
  }
  return text.str();
}

ProgressReporter::ProgressReporter(std::ostream& stream, bool terminal, double interval_s)
    : stream_(stream),
      terminal_(terminal),
      interval_s_(terminal ? kTerminalInterval_s : interval_s) {}

void ProgressReporter::report(const CampaignProgress& progress) {
  if (printed_ && progress.elapsed_s - last_print_s_ < interval_s_) return;
  printed_ = true;
  last_print_s_ = progress.elapsed_s;
  if (terminal_) {
    // Trailing spaces erase what is left of a longer previous line.
    stream_ << '\r' << format_progress(progress) << "    " << std::flush;
  } else {
    stream_ << format_progress(progress) << '\n' << std::flush;
  }
}

void ProgressReporter::finish(const CampaignProgress& progress) {
  // A sequential test can stop before its budget: the trials done are then the whole run.
  CampaignProgress final_progress = progress;
  final_progress.total = progress.done;
  if (terminal_) stream_ << '\r';
  stream_ << format_progress(final_progress) << (terminal_ ? "    \n" : "\n") << std::flush;
}

}  // namespace handover
