// Robustness throughput on a long trace: samples per second, with the evaluator and result
// reused as a Monte-Carlo campaign would reuse them. Campaign throughput: trials per second of
// the Fig. 14 campaign (configs/campaigns/fig14.yaml's cells on the endpoint plant, one thread).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/random.hpp"
#include "core/shipped_config.hpp"
#include "plants/plant_factory.hpp"
#include "properties/fig14_campaign.hpp"
#include "stl/robustness.hpp"

namespace handover {
namespace {

constexpr int kSampleCount = 1'000'000;

// About 1 kHz with jittered steps, so windows are time-based rather than fixed-length: a
// 5 s window holds about 5000 samples.
const SignalTable& long_table() {
  static const SignalTable table = [] {
    RandomStream random(7, 0, RandomPurpose::sensor_noise);
    std::vector<double> times_s(kSampleCount), x(kSampleCount), y(kSampleCount);
    std::vector<int> mode(kSampleCount), map_mode(kSampleCount);
    for (int i = 0; i < kSampleCount; ++i) {
      times_s[i] = i == 0 ? 0.0 : times_s[i - 1] + random.uniform(0.5e-3, 1.5e-3);
      x[i] = random.uniform(0.0, 1.0);
      y[i] = random.uniform(0.0, 1.0);
      mode[i] = (i / 2000) % 3;
      map_mode[i] = ((i + 300) / 2000) % 3;
    }
    SignalTable built(std::move(times_s));
    built.add_numeric("x", std::move(x));
    built.add_numeric("y", std::move(y));
    built.add_mode("mode", {"empty", "WAM2", "both"}, std::move(mode));
    built.add_mode("map_mode", {"empty", "WAM2", "both"}, std::move(map_mode));
    return built;
  }();
  return table;
}

void evaluate_formula(benchmark::State& state, const std::string& text) {
  const SignalTable& table = long_table();
  RobustnessEvaluator evaluator(bind(parse_formula(text), table));
  Robustness result;
  for (auto _ : state) {
    evaluator.evaluate(table, &result);
    benchmark::DoNotOptimize(result.values.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(table.size()));
}

BENCHMARK_CAPTURE(evaluate_formula, always, std::string("always[0,5] x < 0.5"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(evaluate_formula, eventually, std::string("eventually[0,5] x < 0.5"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(evaluate_formula, historically, std::string("historically[0,5] x < 0.5"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(evaluate_formula, until, std::string("x < 0.9 until[1,5] y > 0.5"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(evaluate_formula, hand_over,
                  std::string("always[0,60] (mode == both implies eventually[0,1.5] "
                              "map_mode == both)"))
    ->Unit(benchmark::kMillisecond);

// Fig. 14's 3 scenarios × 3 masses, `trials` per cell, one thread, through the campaign engine
// (trial log included): items are trials.
const std::string kFig14Directory =
    (std::filesystem::temp_directory_path() / "handover_bench_fig14").string();

void fig14_campaign(benchmark::State& state) {
  const PlantChoice plant = make_plant("endpoint", "");
  const TaskConfig tasks = TaskConfig::load(shipped_config("task.yaml"));
  Fig14Options options;
  options.scenarios = {"transfer", "missed", "stuck"};
  options.trials = static_cast<int>(state.range(0));
  options.threads = 1;
  for (auto _ : state) {
    const Fig14Summary summary =
        run_fig14_afresh(*plant.plant, plant.sample_period_s, tasks,
                         shipped_config("pha_model.yaml"), options, kFig14Directory);
    benchmark::DoNotOptimize(summary.cells.data());
  }
  state.SetItemsProcessed(state.iterations() * 9 * state.range(0));
}

BENCHMARK(fig14_campaign)->Arg(20)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace handover

BENCHMARK_MAIN();
