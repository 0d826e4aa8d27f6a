#pragma once
// A campaign's report as one self-contained HTML file (no network: inline CSS, charts as inline
// SVG): the requirements' verdicts, every property's estimate and interval, the Fig. 14 table
// or the MAP error per scenario, the worst counterexample with its shrunk parameters and the
// command that reproduces it, the failing trials with links to their kept traces, the
// distributions the trial parameters were drawn from, the coverage of the automaton, and the
// fingerprint, trial counts and timing. `handover report` and every finished `handover
// campaign` write it (report.html beside summary.json).
#include <cstdint>
#include <string>

#include "properties/campaign_output.hpp"

namespace handover {

// The page; links to files of the campaign directory are `link_base`/<file> (the directory as
// seen from the report's folder: "." when the report is in it).
std::string campaign_report_html(const CampaignOutput& output, const std::string& link_base);

struct WrittenReport {
  std::string path;
  uint64_t bytes = 0;
  size_t properties = 0, requirements = 0, failing_trials = 0;
};

// Reads `directory` (read_campaign_output) and writes its report to `path` atomically; nothing
// is written when reading fails.
WrittenReport write_campaign_report(const std::string& directory, const std::string& path);

}  // namespace handover
