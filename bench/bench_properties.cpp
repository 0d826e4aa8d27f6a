// Robustness throughput on a long trace: samples per second, with the evaluator and result
// reused as a Monte-Carlo campaign would reuse them.
#include <benchmark/benchmark.h>

#include <string>
#include <utility>
#include <vector>

#include "core/random.hpp"
#include "properties/robustness.hpp"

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

}  // namespace
}  // namespace handover

BENCHMARK_MAIN();
