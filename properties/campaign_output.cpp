#include "properties/campaign_output.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

#include "campaign/campaign_runner.hpp"
#include "campaign/index_order.hpp"
#include "campaign/trial_log.hpp"
#include "core/error.hpp"

namespace handover {
namespace {

namespace fs = std::filesystem;

std::string in(const std::string& directory, const std::string& name) {
  return (fs::path(directory) / name).string();
}

// trials.jsonl, read only (a last line cut short by a kill is skipped, not cut from the file):
// each record of a trial the estimates use, in index order.
void stream_trials(const std::string& path, uint64_t used,
                   const std::function<void(const TrialRecord&)>& take) {
  std::ifstream stream(path, std::ios::binary);
  if (!stream) throw InputError(path, 0, "", "cannot open file for reading");
  IndexOrder order(take);
  std::string line;
  int number = 0;
  while (std::getline(stream, line)) {
    ++number;
    if (stream.eof()) break;  // no newline: a record a kill cut short
    if (line.empty()) continue;
    nlohmann::json value;
    try {
      value = nlohmann::json::parse(line);
    } catch (const nlohmann::json::parse_error& error) {
      throw InputError(path, number, "", std::string("not valid JSON: ") + error.what());
    }
    try {
      TrialRecord record = trial_record_from_json(value);
      if (record.index < used) order.add(std::move(record));
    } catch (const std::exception& error) {
      throw InputError(path, number, "", error.what());
    }
  }
  if (order.next_index() < used)
    throw InputError(path, 0, "",
                     "holds no record of trial " + std::to_string(order.next_index()) +
                         ", which summary.json counts (" + std::to_string(used) + " trials)");
}

struct ParameterTally {
  uint64_t trials = 0;
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  double sum = 0.0;
  std::map<double, uint64_t> values;  // until there are too many
  bool many = false;
  std::vector<uint64_t> bins;
};

size_t bin_of(double value, double min, double max) {
  if (!(max > min)) return 0;
  const double at = (value - min) / (max - min) * static_cast<double>(CampaignOutput::kBins);
  return std::min(CampaignOutput::kBins - 1, static_cast<size_t>(std::max(0.0, at)));
}

// Each number in details.parameters of each record (parameters a trial did not draw are absent).
void tally_parameters(const TrialRecord& record, std::map<std::string, ParameterTally>& tallies) {
  const nlohmann::json& details = record.outcome.details;
  if (!details.is_object() || !details.contains("parameters") || !details["parameters"].is_object())
    return;
  for (const auto& [name, value] : details["parameters"].items()) {
    if (!value.is_number()) continue;
    const double x = value.get<double>();
    ParameterTally& t = tallies[name];
    ++t.trials;
    t.min = std::min(t.min, x);
    t.max = std::max(t.max, x);
    t.sum += x;
    if (t.many) continue;
    ++t.values[x];
    if (t.values.size() > CampaignOutput::kDistinctValues) {
      t.many = true;
      t.values.clear();
    }
  }
}

void read_campaign_text(CampaignOutput& output) {
  const nlohmann::json& c = output.campaign.value;
  if (!c.contains("campaign") || !c["campaign"].is_object()) return;
  const nlohmann::json& description = c["campaign"];
  if (description.contains("file"))
    output.campaign_file = report_string(output.campaign, description, "file", "campaign.file");
  if (!description.contains("text")) return;
  output.campaign_text = report_string(output.campaign, description, "text", "campaign.text");
}

// The campaign file's name and each parameter's distribution, as it gives them.
std::map<std::string, std::string> parse_campaign_text(CampaignOutput& output) {
  std::map<std::string, std::string> distributions;
  if (output.campaign_text.empty()) return distributions;
  YAML::Node root;
  try {
    root = YAML::Load(output.campaign_text);
  } catch (const YAML::Exception& error) {
    throw InputError(output.campaign.path, 0, "campaign.text",
                     "the campaign file it keeps is not valid YAML: " + error.msg);
  }
  if (!root.IsMap()) return distributions;
  if (root["name"] && root["name"].IsScalar()) output.name = root["name"].Scalar();
  if (root["parameters"] && root["parameters"].IsMap())
    for (const auto& entry : root["parameters"]) {
      YAML::Emitter flow;
      flow << YAML::Flow << entry.second;
      distributions[entry.first.Scalar()] = flow.c_str();
    }
  return distributions;
}

void read_failures(CampaignOutput& output) {
  const std::string path = in(output.directory, "failures.tsv");
  if (!fs::exists(path)) return;
  std::ifstream stream(path, std::ios::binary);
  if (!stream) throw InputError(path, 0, "", "cannot open file for reading");
  output.has_failure_list = true;
  const fs::path traces = fs::path(output.directory) / "failures";
  std::string line;
  int number = 0;
  size_t shown_without_trace = 0;
  while (std::getline(stream, line)) {
    ++number;
    if (line.empty() || line[0] == '#' || line.rfind("trial\t", 0) == 0) continue;
    std::istringstream fields(line);
    ReportedFailure failure;
    std::string index;
    if (!std::getline(fields, index, '\t') || !std::getline(fields, failure.scenario, '\t') ||
        !std::getline(fields, failure.failed) || index.empty() ||
        index.find_first_not_of("0123456789") != std::string::npos)
      throw InputError(path, number, "",
                       "expected trial<TAB>scenario<TAB>failed properties, found '" + line + "'");
    failure.trial = std::stoull(index);
    ++output.failing_trials;
    failure.has_trace = fs::exists(traces / ("trial_" + index + ".csv"));
    if (!failure.has_trace && shown_without_trace >= CampaignOutput::kShownFailures) continue;
    if (!failure.has_trace) ++shown_without_trace;
    output.failures.push_back(std::move(failure));
  }
  if (fs::is_directory(traces))
    for (const fs::directory_entry& entry : fs::directory_iterator(traces)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("trial_", 0) == 0 && entry.path().extension() == ".csv") ++output.kept_traces;
    }
}

}  // namespace

CampaignOutput read_campaign_output(const std::string& directory) {
  if (!fs::exists(directory))
    throw InputError(directory, 0, "",
                     "no such directory; expected a finished campaign's output directory");
  if (!fs::is_directory(directory))
    throw InputError(directory, 0, "",
                     "not a directory; expected a finished campaign's output directory");
  if (!fs::exists(in(directory, "summary.json")))
    throw InputError(directory, 0, "",
                     "not a finished campaign's output: no summary.json (a campaign writes it "
                     "when it ends; rerun the campaign to finish it)");
  CampaignOutput output;
  output.directory = directory;
  output.summary = read_report_json(in(directory, "summary.json"));
  output.campaign = read_report_json(in(directory, "campaign.json"));
  output.timing = read_report_json(in(directory, "timing.json"));
  output.coverage = read_report_json(in(directory, "coverage.json"));
  output.counterexample = read_report_json(in(directory, "counterexample.json"));
  output.fig14 = read_report_json(in(directory, "fig14.json"));

  const std::string fingerprint =
      report_string(output.summary, output.summary.value, "fingerprint", "fingerprint");
  output.name = fingerprint.substr(0, fingerprint.find('/'));
  if (output.campaign.present()) read_campaign_text(output);
  const std::map<std::string, std::string> distributions = parse_campaign_text(output);
  read_failures(output);

  const std::string log = in(directory, "trials.jsonl");
  if (!fs::exists(log)) return output;
  const nlohmann::json& used_json =
      report_field(output.summary, output.summary.value, "trials", "trials");
  if (!used_json.is_number_unsigned())
    throw InputError(output.summary.path, 0, "trials", "expected a count");
  const uint64_t used = used_json.get<uint64_t>();
  const double confidence =
      report_number(output.summary, output.summary.value, "confidence", "confidence");

  MapErrorByScenario map_errors;
  bool has_map_errors = false;
  std::map<std::string, ParameterTally> tallies;
  stream_trials(log, used, [&](const TrialRecord& record) {
    const nlohmann::json& details = record.outcome.details;
    if (!is_error(record.outcome) && details.is_object() && details.contains("scenario") &&
        details.contains("map_error_percent")) {
      map_errors.add(record);
      has_map_errors = true;
    }
    tally_parameters(record, tallies);
  });
  if (has_map_errors) output.map_errors = map_errors.scenarios(confidence);

  // A second pass only for a parameter with many values: its histogram over [min, max].
  if (std::any_of(tallies.begin(), tallies.end(), [](const auto& t) { return t.second.many; })) {
    for (auto& [name, t] : tallies)
      if (t.many) t.bins.assign(CampaignOutput::kBins, 0);
    stream_trials(log, used, [&](const TrialRecord& record) {
      const nlohmann::json& details = record.outcome.details;
      if (!details.is_object() || !details.contains("parameters")) return;
      for (const auto& [name, value] : details["parameters"].items()) {
        const auto found = tallies.find(name);
        if (found == tallies.end() || !found->second.many || !value.is_number()) continue;
        ParameterTally& t = found->second;
        ++t.bins[bin_of(value.get<double>(), t.min, t.max)];
      }
    });
  }
  for (const auto& [name, t] : tallies) {
    DrawnParameter p;
    p.name = name;
    const auto distribution = distributions.find(name);
    if (distribution != distributions.end()) p.distribution = distribution->second;
    p.trials = t.trials;
    p.min = t.min;
    p.max = t.max;
    p.mean = t.sum / static_cast<double>(t.trials);
    p.values.assign(t.values.begin(), t.values.end());
    p.bins = t.bins;
    output.parameters.push_back(std::move(p));
  }
  return output;
}

}  // namespace handover
