// handover diff: two campaign outputs compared as a regression gate (campaign/campaign_diff.hpp):
// each property's success probability, and the Fig. 14 cells when both are Fig. 14 campaigns.
// Exit status: 0 without a significant regression, 2 with one, 1 on an error (a directory that
// is no campaign output, campaigns that drew different trial parameters).
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <string>

#include "campaign/campaign_diff.hpp"
#include "core/atomic_file.hpp"
#include "core/config.hpp"
#include "core/error.hpp"
#include "core/text_file.hpp"
#include "tools/commands.hpp"

namespace handover::cli {
namespace {

struct DiffOptions {
  std::string a, b;
  std::optional<double> confidence;
  bool allow_different_parameters = false;
  std::string json;
};

nlohmann::json read_json(const std::string& path) {
  const std::string text = read_text_file(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& error) {
    throw InputError(path, 0, "", std::string("not valid JSON: ") + error.what());
  }
}

// A finished campaign's directory: its summary and what campaign.json says it was.
struct CampaignOutput {
  std::string directory;
  nlohmann::json summary;
  std::optional<YAML::Node> campaign;  // the campaign file's content, when campaign.json has it
  nlohmann::json fig14;                // null unless a Fig. 14 campaign
};

CampaignOutput read_output(const std::string& directory) {
  namespace fs = std::filesystem;
  if (!fs::is_directory(directory))
    throw InputError(directory, 0, "", "not a directory; expected a campaign's output directory");
  if (!fs::exists(directory + "/summary.json"))
    throw InputError(directory, 0, "",
                     "not a finished campaign's output: no summary.json (a campaign writes it "
                     "when it ends; rerun the campaign to finish it)");
  CampaignOutput output;
  output.directory = directory;
  output.summary = read_json(directory + "/summary.json");
  if (fs::exists(directory + "/campaign.json")) {
    const nlohmann::json campaign = read_json(directory + "/campaign.json");
    if (campaign.contains("campaign") && campaign["campaign"].contains("text"))
      output.campaign = YAML::Load(campaign["campaign"]["text"].get<std::string>());
  }
  if (fs::exists(directory + "/fig14.json")) output.fig14 = read_json(directory + "/fig14.json");
  return output;
}

// The keys of the campaign files that differ; "parameters" and "scenarios" decide what a trial
// draws, the rest (model, estimator, policy...) is what a comparison usually changes.
std::vector<std::string> differing_keys(const YAML::Node& a, const YAML::Node& b) {
  std::set<std::string> keys;
  for (const YAML::Node* node : {&a, &b})
    for (const auto& entry : *node) keys.insert(entry.first.Scalar());
  std::vector<std::string> differing;
  for (const std::string& key : keys) {
    if (key == "name" || key == "requirements" || key == "failure_traces") continue;
    const std::string ca = a[key] ? canonical_yaml(a[key]) : "~";
    const std::string cb = b[key] ? canonical_yaml(b[key]) : "~";
    if (ca != cb) differing.push_back(key);
  }
  return differing;
}

// The Fig. 14 cells both campaigns have, as means where larger is worse.
std::vector<MeanSamples> fig14_cells(const nlohmann::json& a, const nlohmann::json& b) {
  std::vector<MeanSamples> means;
  if (a.is_null() || b.is_null()) return means;
  for (const nlohmann::json& cell_a : a.at("cells"))
    for (const nlohmann::json& cell_b : b.at("cells")) {
      if (cell_a.at("scenario") != cell_b.at("scenario") ||
          cell_a.at("mass_kg") != cell_b.at("mass_kg"))
        continue;
      char name[96];
      std::snprintf(name, sizeof name, "fig14 %s %.3f kg, MAP wrong %%",
                    cell_a.at("scenario").get<std::string>().c_str(),
                    cell_a.at("mass_kg").get<double>());
      means.push_back({name, cell_a.at("error_percent_per_trial").get<std::vector<double>>(),
                       cell_b.at("error_percent_per_trial").get<std::vector<double>>()});
    }
  return means;
}

void run_diff(const DiffOptions& o) {
  if (!o.json.empty()) check_writable(o.json);
  const CampaignOutput a = read_output(o.a), b = read_output(o.b);
  if (a.campaign && b.campaign) {
    const std::vector<std::string> keys = differing_keys(*a.campaign, *b.campaign);
    std::string list;
    bool draws_differ = false;
    for (const std::string& key : keys) {
      list += (list.empty() ? "" : ", ") + key;
      draws_differ |= key == "parameters" || key == "scenarios";
    }
    if (draws_differ && !o.allow_different_parameters)
      throw InputError(o.b, 0, "campaign.json",
                       "draws its trials from other parameter distributions or scenarios than " +
                           o.a + " (the campaigns differ in: " + list +
                           "), so their rates are not comparable; pass "
                           "--allow-different-parameters to compare them anyway");
    std::cout << "Comparing " << o.a << " (A) with " << o.b << " (B)"
              << (keys.empty() ? ": the same campaign file"
                               : "; their campaign files differ in: " + list)
              << (draws_differ ? " (WARNING: other trial parameters)" : "") << ".\n";
  } else {
    std::cout << "Comparing " << o.a << " (A) with " << o.b
              << " (B); WARNING: cannot check that they drew the same trial parameters (a "
                 "campaign.json without the campaign file, written by an older handover).\n";
  }
  const double confidence = o.confidence.value_or(a.summary.value("confidence", 0.95));
  const CampaignDiff diff =
      diff_campaigns(a.summary, b.summary, fig14_cells(a.fig14, b.fig14), confidence);
  std::cout << diff.table();
  if (!o.json.empty()) {
    AtomicFile file(o.json);
    file.stream() << diff.to_json().dump(2) << '\n';
    file.commit();
  }
  if (diff.regressed()) throw CLI::RuntimeError(2);
}

}  // namespace

void add_diff_command(CLI::App& app) {
  auto options = std::make_shared<DiffOptions>();
  CLI::App* command = app.add_subcommand(
      "diff",
      "Compare two campaign outputs property by property; exit 2 on a significant regression "
      "of B against A (a CI gate)");
  command->add_option("A", options->a, "The reference campaign's output directory")->required();
  command->add_option("B", options->b, "The campaign's output directory to judge")->required();
  command
      ->add_option("--confidence", options->confidence,
                   "Confidence of the intervals; 1 - confidence bounds the chance of any false "
                   "alarm (default: A's campaign confidence)")
      ->check(number_in(0.5, 0.999999));
  command->add_flag("--allow-different-parameters", options->allow_different_parameters,
                    "Compare campaigns that drew other trial parameters or scenarios (warned)");
  command->add_option("--json", options->json, "Also write the comparison as JSON here");
  command->callback([options] { run_diff(*options); });
}

}  // namespace handover::cli
