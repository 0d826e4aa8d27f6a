// Plant speed: one 60 s run of the hand-over task on one core (goals: endpoint plant ≤ 12 ms,
// ≥ 5000× real time; two-arm plant ≤ 300 ms, ≥ 200× real time; Bullet plant ≤ 1.2 s, ≥ 50×).
// And the real WAM driver's 500 Hz tick against its 2 ms period (docs/hardware.md).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "plants/arm/two_arm_plant.hpp"
#ifdef HANDOVER_WITH_BULLET
#include "plants/bullet/bullet_plant.hpp"
#endif
#include "plants/endpoint/endpoint_plant.hpp"
#include "support/wam_tick_run.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

// One transfer run per iteration with the 2.05 kg object, a new trial each time.
void run_transfers(benchmark::State& state, const Plant& plant, const std::string& task_file) {
  const Task task = TaskConfig::load(kConfigDir + "/" + task_file).task("transfer");
  uint64_t trial = 0;
  for (auto _ : state) {
    Trace trace = simulate(plant, task, {2.05, 1, trial++}, 0.1);
    benchmark::DoNotOptimize(trace.samples.back().position_m);
  }
  state.counters["real_time_factor"] =
      benchmark::Counter(task.plan.duration_s * state.iterations(), benchmark::Counter::kIsRate);
}

void BM_EndpointPlantTransfer60s(benchmark::State& state) {
  const EndpointPlant plant(EndpointPlantConfig::load(kConfigDir + "/plant_endpoint.yaml"));
  run_transfers(state, plant, "task.yaml");
}
BENCHMARK(BM_EndpointPlantTransfer60s)->Unit(benchmark::kMillisecond);

void BM_TwoArmPlantTransfer60s(benchmark::State& state) {
  const TwoArmPlant plant(TwoArmPlantConfig::load(kConfigDir + "/plant_arm.yaml"));
  run_transfers(state, plant, "task_arm.yaml");
}
BENCHMARK(BM_TwoArmPlantTransfer60s)->Unit(benchmark::kMillisecond);

#ifdef HANDOVER_WITH_BULLET
void BM_BulletPlantTransfer60s(benchmark::State& state) {
  const BulletPlant plant(BulletPlantConfig::load(kConfigDir + "/plant_bullet.yaml"));
  run_transfers(state, plant, "task_bullet.yaml");
}
BENCHMARK(BM_BulletPlantTransfer60s)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();
#endif

// The driver's tick (controller, plan handoff, recorder) over a 60 s task's 30 000 ticks per
// iteration, each timed alone (the clock's own ~20 ns included): its mean, 99.9th percentile
// and longest, and the percentile as a share of the 2 ms period.
void BM_WamDriverTick(benchmark::State& state) {
  const testing::WamTickRun run(kConfigDir);
  const long ticks = run.ticks();
  std::vector<double> seconds;
  seconds.reserve(static_cast<size_t>(ticks) * 64);
  for (auto _ : state) {
    PlanHandoff handoff(run.task().plan);
    WamRecorder recorder(static_cast<size_t>(ticks));
    WamTick tick(run.controller(), testing::WamTickRun::kPeriod_s, handoff, recorder);
    BarrettArm::Joints angles, rates, torques{};
    for (long k = 0; k < ticks; ++k) {
      run.reading(k, angles, rates);
      const auto before = std::chrono::steady_clock::now();
      tick.tick(k, angles, rates, torques);
      seconds.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - before).count());
    }
    benchmark::DoNotOptimize(torques);
  }
  double sum = 0.0, longest = 0.0;
  for (double s : seconds) {
    sum += s;
    longest = std::max(longest, s);
  }
  const auto p999 = seconds.begin() + static_cast<std::ptrdiff_t>(0.999 * (seconds.size() - 1));
  std::nth_element(seconds.begin(), p999, seconds.end());
  state.counters["ticks"] = static_cast<double>(seconds.size());
  state.counters["mean_us"] = 1e6 * sum / static_cast<double>(seconds.size());
  state.counters["p99.9_us"] = 1e6 * *p999;
  state.counters["p99.9_of_period"] = *p999 / testing::WamTickRun::kPeriod_s;
  state.counters["max_us"] = 1e6 * longest;
}
BENCHMARK(BM_WamDriverTick)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace handover

BENCHMARK_MAIN();
