#pragma once
// A finished campaign's output directory as a report reads it (properties/campaign_report_html
// draws it): summary.json (required), and whatever else is there: campaign.json, timing.json,
// coverage.json, counterexample.json, fig14.json, failures.tsv with the traces kept in
// failures/, and from trials.jsonl (one streaming pass, or two when a parameter takes many
// values) the Fig. 14 error per scenario and the values each trial parameter was drawn at.
// Reading changes nothing in the directory.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "campaign/campaign_report.hpp"
#include "properties/fig14.hpp"

namespace handover {

struct ReportedFailure {
  uint64_t trial = 0;
  std::string scenario;
  std::string failed;  // the requirements it failed, comma-separated
  bool has_trace = false;
};

// The values a trial parameter took over the trials the estimates use.
struct DrawnParameter {
  std::string name;
  std::string distribution;  // the campaign file's entry, in YAML flow style ("" if unknown)
  uint64_t trials = 0;
  double min = 0.0, max = 0.0, mean = 0.0;
  // At most kDistinctValues values: each with its count; else a histogram over [min, max].
  std::vector<std::pair<double, uint64_t>> values;
  std::vector<uint64_t> bins;
};

struct CampaignOutput {
  static constexpr size_t kDistinctValues = 12;
  static constexpr size_t kBins = 20;
  static constexpr size_t kShownFailures = 200;  // rows besides those with a kept trace

  std::string directory;
  ReportJson summary, campaign, timing, coverage, counterexample, fig14;
  std::string name;           // the campaign's name
  std::string campaign_file;  // as campaign.json names it ("" if it does not)
  std::string campaign_text;  // the campaign file's text, when campaign.json keeps it

  bool has_failure_list = false;
  uint64_t failing_trials = 0;            // rows of failures.tsv
  std::vector<ReportedFailure> failures;  // those with a kept trace, and the first ones
  uint64_t kept_traces = 0;               // failures/trial_<i>.csv files

  std::vector<ScenarioMapError> map_errors;  // hand-over campaigns (trials with map_error_percent)
  std::vector<DrawnParameter> parameters;    // by name
};

// Throws InputError naming the directory when it is not one or has no summary.json, and naming
// the file (and the line where it can) when one of the files is malformed.
CampaignOutput read_campaign_output(const std::string& directory);

}  // namespace handover
