#include "properties/fig14.hpp"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <memory>
#include <optional>
#include <sstream>

#include "campaign/statistics.hpp"
#include "core/random.hpp"
#include "pha/scoring.hpp"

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
  double estimator_seconds = 0.0;
  long steps = 0;
};

// One simulated trial, estimated by every variant: results[v] for variant v.
// `timed`: replay each estimator once more, recording nothing, for its CPU time per step.
void run_trial(const Plant& plant, double period, const Task& task, const PhaModel& model,
               const DiscreteModel& discrete, const std::vector<EstimatorVariant>& variants,
               bool timed, double mass, uint64_t seed, uint64_t trial, TrialResult* results) {
  const Trace trace = simulate(plant, task, {mass, seed, trial}, period);
  const EstimatorInputs inputs = bind_trace(model, trace, "simulated trace");
  for (size_t v = 0; v < variants.size(); ++v) {
    auto estimator = make_estimator(variants[v].estimator, discrete, variants[v].options);
    TrialResult& result = results[v];
    const EstimateScore score =
        score_estimates(estimate_trace(*estimator, inputs), inputs.true_modes, model.mode_count());
    result.error_percent = score.map_error_percent;
    result.steps = static_cast<long>(inputs.times_s.size()) - 1;
    if (timed) result.estimator_seconds = result.steps * time_steps(*estimator, inputs);
    int detected = 0;
    for (const TransitionDelay& d : score.delays) {
      if (d.delay_s)
        result.mean_delay_s += *d.delay_s, ++detected;
      else
        ++result.undetected;
    }
    if (detected > 0) result.mean_delay_s /= detected;
  }
}

}  // namespace

std::vector<EstimatorVariant> comparison_variants(const EstimatorOptions& base) {
  std::vector<EstimatorVariant> variants;
  for (const int k : {1, 5, 20, 100}) {
    EstimatorOptions options = base;
    options.k = k;
    variants.push_back({"kbest k=" + std::to_string(k), "kbest", options});
  }
  variants.push_back(
      {"kbest-merge k=" + std::to_string(base.k) + " h=" + std::to_string(base.merge_history_steps),
       "kbest-merge", base});
  variants.push_back({"imm", "imm", base});
  variants.push_back({"gpb2", "gpb2", base});
  return variants;
}

Fig14Summary run_fig14(const Plant& plant, double period, const TaskConfig& tasks,
                       const std::string& model_path, const Fig14Options& options) {
  return run_fig14_variants(plant, period, tasks, model_path, options,
                            {{options.estimator, options.estimator, options.estimator_options}})
      .front();
}

std::vector<Fig14Summary> run_fig14_variants(const Plant& plant, double period,
                                             const TaskConfig& tasks, const std::string& model_path,
                                             const Fig14Options& options,
                                             const std::vector<EstimatorVariant>& variants) {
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
  std::vector<Fig14Summary> summaries(variants.size());
  for (const std::string& scenario : options.scenarios)
    for (double mass : options.masses_kg) {
      auto model = std::make_unique<PhaModel>(PhaModel::load(model_path, mass));
      auto discrete = std::make_unique<DiscreteModel>(discretise(*model));
      setups.push_back({tasks.task(scenario), std::move(model), std::move(discrete),
                        mix_seed(options.seed ^ cell_key(scenario, mass))});
      Fig14Cell cell;
      cell.scenario = scenario;
      cell.mass_kg = mass;
      for (Fig14Summary& summary : summaries) summary.cells.push_back(cell);
    }
  const size_t trials = static_cast<size_t>(options.trials), count = variants.size();
  std::vector<TrialResult> results(setups.size() * trials * count);
  tbb::parallel_for(size_t{0}, setups.size() * trials, [&](size_t i) {
    const size_t c = i / trials, trial = i % trials;
    const CellSetup& s = setups[c];
    run_trial(plant, period, s.task, *s.model, *s.discrete, variants, variants.size() > 1,
              summaries[0].cells[c].mass_kg, s.seed, trial, &results[i * count]);
  });
  const double wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (size_t v = 0; v < count; ++v) {
    Fig14Summary& summary = summaries[v];
    for (size_t c = 0; c < setups.size(); ++c) {
      Fig14Cell& cell = summary.cells[c];
      for (size_t t = 0; t < trials; ++t) {
        const TrialResult& r = results[(c * trials + t) * count + v];
        cell.error_percent.push_back(r.error_percent);
        cell.mean_detection_delay_s.push_back(r.mean_delay_s);
        cell.undetected_transitions += r.undetected;
        cell.estimator_seconds += r.estimator_seconds;
        cell.estimator_steps += r.steps;
      }
      const MeanInterval interval =
          mean_confidence_interval(cell.error_percent, options.confidence);
      cell.mean_error_percent = interval.mean;
      // A percentage is never negative: clip the symmetric t interval at 0.
      cell.interval_low = std::max(0.0, interval.lower);
      cell.interval_high = interval.upper;
    }
    summary.wall_time_s = wall_time_s;
  }
  return summaries;
}

double Fig14Summary::microseconds_per_step() const {
  double seconds = 0.0;
  long steps = 0;
  for (const Fig14Cell& c : cells) seconds += c.estimator_seconds, steps += c.estimator_steps;
  return steps > 0 ? 1e6 * seconds / static_cast<double>(steps) : 0.0;
}

std::string comparison_table(const std::vector<EstimatorVariant>& variants,
                             const std::vector<Fig14Summary>& summaries) {
  std::vector<std::string> scenarios;
  std::vector<double> masses;
  for (const Fig14Cell& c : summaries.front().cells) {
    if (std::find(masses.begin(), masses.end(), c.mass_kg) == masses.end())
      masses.push_back(c.mass_kg);
    if (std::find(scenarios.begin(), scenarios.end(), c.scenario) == scenarios.end())
      scenarios.push_back(c.scenario);
  }
  std::ostringstream text;
  text << std::fixed;
  for (const std::string& scenario : scenarios) {
    text << "\n"
         << scenario << ": MAP error % / mean detection delay s, per object mass\n\n"
         << "| estimator |";
    for (double m : masses) text << ' ' << std::setprecision(3) << m << " kg |";
    text << " µs/step |\n|---|";
    for (size_t i = 0; i <= masses.size(); ++i) text << "---:|";
    text << '\n';
    for (size_t v = 0; v < variants.size(); ++v) {
      text << "| " << variants[v].label << " |";
      for (double m : masses)
        for (const Fig14Cell& c : summaries[v].cells)
          if (c.scenario == scenario && c.mass_kg == m) {
            double delay = 0.0;
            for (double d : c.mean_detection_delay_s) delay += d;
            delay /= static_cast<double>(c.mean_detection_delay_s.size());
            text << ' ' << std::setprecision(2) << c.mean_error_percent << " / " << delay << " |";
          }
      text << ' ' << std::setprecision(2) << summaries[v].microseconds_per_step() << " |\n";
    }
  }
  return text.str();
}

std::string Fig14Summary::table() const {
  std::vector<double> masses;
  std::vector<std::string> scenarios;
  for (const Fig14Cell& c : cells) {
    if (std::find(masses.begin(), masses.end(), c.mass_kg) == masses.end())
      masses.push_back(c.mass_kg);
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
  json["k"] = options.estimator_options.k;
  if (options.estimator == "kbest-merge")
    json["merge_history_steps"] = options.estimator_options.merge_history_steps;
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
