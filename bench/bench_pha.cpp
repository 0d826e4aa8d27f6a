// Estimator speed: one k-best step (goal for k = 20: ≤ 1.5 µs on one core), one step of every
// bounded estimator, one Kalman update, one discretisation, and Fig. 14 with 100 trials.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "pha/kbest.hpp"
#include "pha/trace_estimation.hpp"
#include "plants/endpoint/endpoint_plant.hpp"
#include "properties/fig14_campaign.hpp"

namespace handover {
namespace {

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

EstimatorInputs transfer_inputs(const PhaModel& model) {
  const Task task = TaskConfig::load(kConfigDir + "/task.yaml").task("transfer");
  const EndpointPlant plant(EndpointPlantConfig::load(kConfigDir + "/plant_endpoint.yaml"));
  return bind_trace(model, simulate(plant, task, {2.05, 1, 0}, 0.1), "bench");
}

// The shipped model, discretised, and a transfer trace to step over.
struct TransferCase {
  PhaModel model = PhaModel::load(kConfigDir + "/pha_model.yaml", 2.05);
  DiscreteModel discrete = discretise(model);
  EstimatorInputs inputs = transfer_inputs(model);
};

// Steps over the whole trace, again and again, so quiet steps and command windows are both
// counted.
void step_over(benchmark::State& state, HybridEstimator& estimator, const EstimatorInputs& inputs) {
  estimator.initialise(inputs.observations.col(0));
  const long steps = inputs.observations.cols();
  long k = 1;
  Eigen::VectorXd held(inputs.inputs.rows());
  for (auto _ : state) {
    if (k == steps) {
      state.PauseTiming();
      estimator.initialise(inputs.observations.col(0));
      k = 1;
      state.ResumeTiming();
    }
    held = 0.5 * (inputs.inputs.col(k - 1) + inputs.inputs.col(k));
    estimator.step(inputs.commands[k - 1], held, inputs.observations.col(k));
    benchmark::DoNotOptimize(estimator.estimate().map_mode);
    ++k;
  }
}

void BM_KBestStep(benchmark::State& state) {
  const TransferCase transfer;
  KBestEstimator estimator(transfer.discrete, KBestOptions{.k = static_cast<int>(state.range(0))});
  step_over(state, estimator, transfer.inputs);
}
BENCHMARK(BM_KBestStep)->Arg(1)->Arg(5)->Arg(20)->Arg(100)->Unit(benchmark::kMicrosecond);

// Every estimator with a bounded step, as make_estimator builds it by default (k = 20).
void BM_EstimatorStep(benchmark::State& state, const char* name) {
  const TransferCase transfer;
  const auto estimator = make_estimator(name, transfer.discrete);
  step_over(state, *estimator, transfer.inputs);
}
BENCHMARK_CAPTURE(BM_EstimatorStep, kbest, "kbest")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_EstimatorStep, kbest_merge, "kbest-merge")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_EstimatorStep, imm, "imm")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_EstimatorStep, gpb2, "gpb2")->Unit(benchmark::kMicrosecond);

void BM_KalmanUpdateOneAxis(benchmark::State& state) {
  const DiscreteModel discrete = discretise(PhaModel::load(kConfigDir + "/pha_model.yaml", 2.05));
  const StateBlock& block = discrete.blocks[2];
  BlockGaussian gaussian{BlockVector::Zero(2), block.initial_covariance};
  BlockVector y(2), forcing = BlockVector::Zero(2);
  y << 0.01, -0.02;
  for (auto _ : state) {
    kalman_predict(gaussian, block.Ad[1], forcing, block.Qd[1]);
    benchmark::DoNotOptimize(kalman_update(gaussian, y, block.C, block.R));
  }
}
BENCHMARK(BM_KalmanUpdateOneAxis)->Unit(benchmark::kNanosecond);

void BM_Discretise(benchmark::State& state) {
  const PhaModel model = PhaModel::load(kConfigDir + "/pha_model.yaml", 2.05);
  for (auto _ : state) benchmark::DoNotOptimize(discretise(model).modes.size());
}
BENCHMARK(BM_Discretise)->Unit(benchmark::kMicrosecond);

void BM_Fig14_100Trials(benchmark::State& state) {
  const TaskConfig tasks = TaskConfig::load(kConfigDir + "/task.yaml");
  const EndpointPlant plant(EndpointPlantConfig::load(kConfigDir + "/plant_endpoint.yaml"));
  Fig14Options options;
  options.scenarios = {"transfer"};
  options.masses_kg = {1.175};
  options.trials = 100;
  options.threads = 1;
  for (auto _ : state)
    benchmark::DoNotOptimize(
        run_fig14_afresh(
            plant, 0.1, tasks, kConfigDir + "/pha_model.yaml", options,
            (std::filesystem::temp_directory_path() / "handover_bench_pha_fig14").string())
            .cells.size());
}
BENCHMARK(BM_Fig14_100Trials)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace handover

BENCHMARK_MAIN();
