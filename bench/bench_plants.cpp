// Plant speed: one 60 s run of the hand-over task on one core (goals: endpoint plant ≤ 12 ms,
// ≥ 5000× real time; two-arm plant ≤ 300 ms, ≥ 200× real time; Bullet plant ≤ 1.2 s, ≥ 50×).
#include <benchmark/benchmark.h>

#include "plants/arm/two_arm_plant.hpp"
#ifdef HANDOVER_WITH_BULLET
#include "plants/bullet/bullet_plant.hpp"
#endif
#include "plants/endpoint/endpoint_plant.hpp"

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

}  // namespace
}  // namespace handover

BENCHMARK_MAIN();
