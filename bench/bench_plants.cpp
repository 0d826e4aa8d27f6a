// Plant speed: one 60 s run of the hand-over task (goal for the endpoint plant: ≤ 12 ms,
// ≥ 5000× real time, on one core).
#include <benchmark/benchmark.h>

#include "plants/endpoint/endpoint_plant.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

void BM_EndpointPlantTransfer60s(benchmark::State& state) {
  const Task task = TaskConfig::load(kConfigDir + "/task.yaml").task("transfer");
  const EndpointPlant plant(EndpointPlantConfig::load(kConfigDir + "/plant_endpoint.yaml"));
  uint64_t trial = 0;
  for (auto _ : state) {
    Trace trace = simulate(plant, task, {2.05, 1, trial++}, 0.1);
    benchmark::DoNotOptimize(trace.samples.back().position_m);
  }
  state.counters["real_time_factor"] = benchmark::Counter(
      task.duration_s * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EndpointPlantTransfer60s)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace handover

BENCHMARK_MAIN();
