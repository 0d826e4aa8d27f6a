#include "properties/fig14_campaign.hpp"

#include <filesystem>
#include <functional>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "core/random.hpp"
#include "pha/scoring.hpp"
#include "pha/trace_estimation.hpp"

namespace handover {
namespace {

// FNV-1a: a seed offset per cell that is the same on every platform and build.
uint64_t cell_key(const std::string& scenario, double mass_kg) {
  std::ostringstream text;
  text << scenario << '/' << std::setprecision(17) << mass_kg;
  uint64_t hash = 1469598103934665603ULL;
  for (char c : text.str()) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
  return hash;
}

// One estimator's score of one trace, as the table needs it.
nlohmann::json score_variant(const EstimatorVariant& variant, const DiscreteModel& discrete,
                             const PhaModel& model, const EstimatorInputs& inputs, bool timed) {
  auto estimator = make_estimator(variant.estimator, discrete, variant.options);
  const EstimateScore score =
      score_estimates(estimate_trace(*estimator, inputs), inputs.true_modes, model.mode_count());
  double delay_s = 0.0;
  int detected = 0, undetected = 0;
  for (const TransitionDelay& d : score.delays) {
    if (d.delay_s)
      delay_s += *d.delay_s, ++detected;
    else
      ++undetected;
  }
  if (detected > 0) delay_s /= detected;
  nlohmann::json result = {{"map_error_percent", score.map_error_percent},
                           {"mean_detection_delay_s", delay_s},
                           {"undetected_transitions", undetected}};
  if (timed) {
    const long steps = static_cast<long>(inputs.times_s.size()) - 1;
    result["label"] = variant.label;
    result["estimator_steps"] = steps;
    result["estimator_seconds"] = steps * time_steps(*estimator, inputs);
  }
  return result;
}

}  // namespace

struct Fig14Campaign::Cell {
  std::string scenario;
  double mass_kg;
  Task task;
  PhaModel model;
  DiscreteModel discrete;
  uint64_t seed;
};

Fig14Campaign::Fig14Campaign(const Plant& plant, double sample_period_s, const TaskConfig& tasks,
                             const std::string& model_path, Fig14Options options,
                             std::vector<EstimatorVariant> variants)
    : plant_(plant),
      sample_period_s_(sample_period_s),
      options_(std::move(options)),
      variants_(std::move(variants)) {
  if (options_.trials < 2) throw std::invalid_argument("fig14 needs at least 2 trials per cell");
  if (variants_.empty())
    variants_.push_back({options_.estimator, options_.estimator, options_.estimator_options});
  for (const std::string& scenario : options_.scenarios)
    for (double mass : options_.masses_kg) {
      PhaModel model = PhaModel::load(model_path, mass);
      DiscreteModel discrete = discretise(model);
      cells_.push_back(std::make_unique<Cell>(
          Cell{scenario, mass, tasks.task(scenario), std::move(model), std::move(discrete),
               mix_seed(options_.seed ^ cell_key(scenario, mass))}));
    }
}

Fig14Campaign::~Fig14Campaign() = default;

uint64_t Fig14Campaign::trials() const {
  return cells_.size() * static_cast<uint64_t>(options_.trials);
}

TrialOutcome Fig14Campaign::operator()(uint64_t trial) const {
  const uint64_t per_cell = static_cast<uint64_t>(options_.trials);
  const Cell& cell = *cells_.at(trial / per_cell);
  const uint64_t cell_trial = trial % per_cell;
  const Trace trace =
      simulate(plant_, cell.task, {cell.mass_kg, cell.seed, cell_trial}, sample_period_s_);
  const EstimatorInputs inputs = bind_trace(cell.model, trace, "simulated trace");
  TrialOutcome outcome;
  outcome.details = {{"scenario", cell.scenario},
                     {"mass_kg", cell.mass_kg},
                     {"cell", trial / per_cell},
                     {"cell_trial", cell_trial}};
  if (variants_.size() == 1) {
    outcome.details.update(score_variant(variants_[0], cell.discrete, cell.model, inputs, false));
    outcome.verdicts["estimator.detects_every_transition"] =
        outcome.details["undetected_transitions"].get<int>() == 0;
    return outcome;
  }
  outcome.details["variants"] = nlohmann::json::array();
  for (const EstimatorVariant& variant : variants_)
    outcome.details["variants"].push_back(
        score_variant(variant, cell.discrete, cell.model, inputs, true));
  return outcome;
}

CampaignOptions Fig14Campaign::runner_options(const std::string& output_directory,
                                              const std::string& fingerprint, int threads) const {
  CampaignOptions runner;
  runner.output_directory = output_directory;
  runner.fingerprint = fingerprint;
  runner.threads = threads;
  runner.confidence = options_.confidence;
  runner.trials = trials();
  return runner;
}

std::vector<Fig14Summary> Fig14Campaign::report(const std::string& output_directory,
                                                const CampaignSummary& summary) const {
  const std::vector<TrialRecord> records = recover_trial_log(output_directory + "/trials.jsonl");
  std::vector<Fig14Summary> summaries;
  for (size_t v = 0; v < variants_.size(); ++v) {
    summaries.push_back(fig14_from_records(
        records, options_, variants_.size() > 1 ? std::optional<size_t>(v) : std::nullopt));
    summaries.back().wall_time_s = summary.timing.wall_time_s;
  }
  return summaries;
}

std::vector<Fig14Summary> Fig14Campaign::run(const CampaignOptions& runner) const {
  const CampaignSummary summary =
      run_campaign(runner, [this](uint64_t trial) { return (*this)(trial); });
  return report(runner.output_directory, summary);
}

Fig14Summary run_fig14_afresh(const Plant& plant, double sample_period_s, const TaskConfig& tasks,
                              const std::string& model_path, const Fig14Options& options,
                              const std::string& directory) {
  std::filesystem::remove_all(directory);
  const Fig14Campaign campaign(plant, sample_period_s, tasks, model_path, options);
  CampaignOptions runner = campaign.runner_options(directory, "fig14", options.threads);
  runner.show_progress = false;
  return campaign.run(runner).front();
}

std::string fig14_fingerprint(const Fig14Campaign& campaign, const std::string& inputs) {
  const Fig14Options& o = campaign.options();
  nlohmann::json json = {{"inputs", inputs},
                         {"scenarios", o.scenarios},
                         {"masses_kg", o.masses_kg},
                         {"trials", o.trials},
                         {"seed", o.seed},
                         {"confidence", o.confidence},
                         {"variants", nlohmann::json::array()}};
  for (const EstimatorVariant& v : campaign.variants())
    json["variants"].push_back({{"estimator", v.estimator},
                                {"k", v.options.k},
                                {"merge_history_steps", v.options.merge_history_steps},
                                {"fixed_size_blocks", v.options.fixed_size_blocks}});
  return "fig14/" + std::to_string(o.seed) + "/" +
         std::to_string(std::hash<std::string>{}(json.dump()));
}

}  // namespace handover
