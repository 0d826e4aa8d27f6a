#include "properties/fig14.hpp"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <memory>
#include <optional>
#include <sstream>

#include "core/random.hpp"
#include "pha/scoring.hpp"
#include "properties/online_trial.hpp"
#include "properties/statistics.hpp"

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

struct TrialResult {
  double error_percent = 0.0;
  double mean_delay_s = 0.0;
  int undetected = 0;
};

TrialResult run_trial(const Plant& plant, double period, const Task& task, const PhaModel& model,
                      const DiscreteModel& discrete, const Fig14Options& options, double mass,
                      uint64_t seed, uint64_t trial) {
  // The paper's experiments: the scripted task, the estimator run on what WAM2 observed.
  Task scripted = task;
  scripted.executive.policy = ExecutiveOptions::Policy::scripted;
  const OnlineTrial run =
      run_online_trial(plant, period, scripted, discrete, {mass, seed, trial}, {options.estimator, options.k});
  std::vector<int> truth;
  for (const TraceSample& s : run.trace.samples)
    truth.push_back(s.mode ? model.mode_index(std::string(to_string(*s.mode))) : -1);
  const EstimateScore score = score_estimates(run.estimates, truth, model.mode_count());
  TrialResult result{score.map_error_percent, 0.0, 0};
  int detected = 0;
  for (const TransitionDelay& d : score.delays) {
    if (d.delay_s) result.mean_delay_s += *d.delay_s, ++detected;
    else ++result.undetected;
  }
  if (detected > 0) result.mean_delay_s /= detected;
  return result;
}

}  // namespace

Fig14Summary run_fig14(const Plant& plant, double period, const TaskConfig& tasks,
                       const std::string& model_path, const Fig14Options& options) {
  if (options.trials < 2) throw std::invalid_argument("fig14 needs at least 2 trials per cell");
  const auto start = std::chrono::steady_clock::now();
  std::optional<tbb::global_control> limit;
  if (options.threads > 0)
    limit.emplace(tbb::global_control::max_allowed_parallelism, options.threads);

  struct CellSetup {
    Task task;
    std::unique_ptr<PhaModel> model;
    std::unique_ptr<DiscreteModel> discrete;
    uint64_t seed;
  };
  std::vector<CellSetup> setups;
  Fig14Summary summary;
  for (const std::string& scenario : options.scenarios)
    for (double mass : options.masses_kg) {
      auto model = std::make_unique<PhaModel>(PhaModel::load(model_path, mass));
      auto discrete = std::make_unique<DiscreteModel>(discretise(*model));
      setups.push_back({tasks.task(scenario), std::move(model), std::move(discrete),
                        mix_seed(options.seed ^ cell_key(scenario, mass))});
      Fig14Cell cell;
      cell.scenario = scenario;
      cell.mass_kg = mass;
      summary.cells.push_back(cell);
    }
  const size_t trials = static_cast<size_t>(options.trials);
  std::vector<TrialResult> results(setups.size() * trials);
  tbb::parallel_for(size_t{0}, results.size(), [&](size_t i) {
    const size_t c = i / trials, trial = i % trials;
    const CellSetup& s = setups[c];
    results[i] = run_trial(plant, period, s.task, *s.model, *s.discrete, options,
                           summary.cells[c].mass_kg, s.seed, trial);
  });
  for (size_t c = 0; c < setups.size(); ++c) {
    Fig14Cell& cell = summary.cells[c];
    for (size_t t = 0; t < trials; ++t) {
      const TrialResult& r = results[c * trials + t];
      cell.error_percent.push_back(r.error_percent);
      cell.mean_detection_delay_s.push_back(r.mean_delay_s);
      cell.undetected_transitions += r.undetected;
    }
    const MeanInterval interval = mean_confidence_interval(cell.error_percent, options.confidence);
    cell.mean_error_percent = interval.mean;
    // A percentage is never negative: clip the symmetric t interval at 0.
    cell.interval_low = std::max(0.0, interval.lower);
    cell.interval_high = interval.upper;
  }
  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

std::string Fig14Summary::table() const {
  std::vector<double> masses;
  std::vector<std::string> scenarios;
  for (const Fig14Cell& c : cells) {
    if (std::find(masses.begin(), masses.end(), c.mass_kg) == masses.end()) masses.push_back(c.mass_kg);
    if (std::find(scenarios.begin(), scenarios.end(), c.scenario) == scenarios.end())
      scenarios.push_back(c.scenario);
  }
  std::ostringstream text;
  text << std::fixed << std::setprecision(2) << std::left << std::setw(10) << "scenario";
  for (double m : masses) text << std::setw(26) << (std::to_string(m).substr(0, 5) + " kg");
  text << '\n';
  for (const std::string& s : scenarios) {
    text << std::setw(10) << s;
    for (double m : masses)
      for (const Fig14Cell& c : cells)
        if (c.scenario == s && c.mass_kg == m) {
          std::ostringstream cell;
          cell << std::fixed << std::setprecision(2) << c.mean_error_percent << " % ["
               << c.interval_low << ", " << c.interval_high << "]";
          text << std::setw(26) << cell.str();
        }
    text << '\n';
  }
  return text.str();
}

nlohmann::json Fig14Summary::to_json(const Fig14Options& options) const {
  nlohmann::json json;
  json["metric"] = "percentage of steps with MAP mode != true mode";
  json["estimator"] = options.estimator;
  json["k"] = options.k;
  json["trials_per_cell"] = options.trials;
  json["seed"] = options.seed;
  json["confidence"] = options.confidence;
  json["cells"] = nlohmann::json::array();
  for (const Fig14Cell& c : cells) {
    double delay = 0.0;
    for (double d : c.mean_detection_delay_s) delay += d;
    json["cells"].push_back({{"scenario", c.scenario},
                             {"mass_kg", c.mass_kg},
                             {"mean_error_percent", c.mean_error_percent},
                             {"interval", {c.interval_low, c.interval_high}},
                             {"mean_detection_delay_s", delay / c.mean_detection_delay_s.size()},
                             {"undetected_transitions", c.undetected_transitions},
                             {"error_percent_per_trial", c.error_percent}});
  }
  return json;
}

}  // namespace handover
