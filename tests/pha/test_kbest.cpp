#include "pha/kbest.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "pha/exact.hpp"
#include "pha/trace_estimation.hpp"
#include "plants/endpoint/endpoint_plant.hpp"

// Counts heap allocations while a test asks for it: estimator steps must make none.
namespace {
long allocations_seen = 0;
bool counting_allocations = false;
}  // namespace

void* operator new(std::size_t size) {
  if (counting_allocations) ++allocations_seen;
  if (void* memory = std::malloc(size ? size : 1)) return memory;
  throw std::bad_alloc();
}
void operator delete(void* memory) noexcept { std::free(memory); }
void operator delete(void* memory, std::size_t) noexcept { std::free(memory); }

namespace handover {
namespace {

// Keeps the probe allocation from being optimised away.
void keep_alive(std::vector<double>& values) { asm volatile("" : : "g"(values.data()) : "memory"); }

const std::string kConfigDir = HANDOVER_CONFIG_DIR;

// Every mode given the same dynamics: observations then carry no information about the mode.
PhaModel uninformative_model() {
  PhaModel model = PhaModel::load(kConfigDir + "/pha_model.yaml", 2.05);
  for (ModeDynamics& d : model.dynamics) d = model.dynamics[0];
  return model;
}

TEST(KBest, Table1HoldsForEveryRowWithUninformativeObservations) {
  for (int command = 0; command < 4; ++command)
    for (int from = 0; from < 3; ++from) {
      PhaModel model = uninformative_model();
      model.initial_mode_probabilities.setZero();
      model.initial_mode_probabilities[from] = 1.0;
      const DiscreteModel discrete = discretise(model);
      KBestEstimator estimator(discrete, 100);
      const Eigen::VectorXd y = Eigen::VectorXd::Constant(6, 0.4), u = y;
      estimator.initialise(y);
      for (int k = 0; k < model.command_window_steps; ++k) estimator.step(command, u, y);
      for (int k = 0; k < 5; ++k) estimator.step(-1, u, y);
      const Eigen::VectorXd expected = model.transitions[command].row(from).transpose();
      EXPECT_LE((estimator.estimate().mode_probabilities - expected).cwiseAbs().maxCoeff(), 1e-12)
          << model.commands[command] << " from " << model.modes[from];
    }
}

// The part of a simulated trace that holds WAM2-CLOSE and WAM1-OPEN, 33.0 s to 37.5 s.
EstimatorInputs handover_window(const PhaModel& model, const std::string& scenario, uint64_t trial) {
  const TaskConfig tasks = TaskConfig::load(kConfigDir + "/task.yaml");
  const EndpointPlant plant(EndpointPlantConfig::load(kConfigDir + "/plant_endpoint.yaml"));
  Trace trace = simulate(plant, tasks.task(scenario), {1.175, 11, trial}, 0.1);
  trace.samples = std::vector<TraceSample>(trace.samples.begin() + 330, trace.samples.begin() + 376);
  return bind_trace(model, trace, "window");
}

TEST(KBest, WithEnoughSlotsEqualsTheExactPosterior) {
  const PhaModel model = PhaModel::load(kConfigDir + "/pha_model.yaml", 1.175);
  const DiscreteModel discrete = discretise(model);
  for (const std::string scenario : {"transfer", "slipped"}) {
    const EstimatorInputs inputs = handover_window(model, scenario, 0);
    KBestEstimator kbest(discrete, 100000);
    ExactEstimator exact(discrete);
    const auto a = estimate_trace(kbest, inputs), b = estimate_trace(exact, inputs);
    for (size_t k = 0; k < a.size(); ++k) {
      EXPECT_LE((a[k].mode_probabilities - b[k].mode_probabilities).cwiseAbs().maxCoeff(), 1e-9)
          << scenario << " step " << k;
      EXPECT_LE((a[k].state_mean - b[k].state_mean).cwiseAbs().maxCoeff(), 1e-9);
      EXPECT_NEAR(a[k].captured_mass, 1.0, 1e-12);
    }
    // The exact estimator needs more hypotheses: the pending flag splits them.
    EXPECT_GT(exact.estimate().hypotheses, kbest.estimate().hypotheses);
  }
}

TEST(KBest, SmallKAgreesWithExactOnTheMapMode) {
  const PhaModel model = PhaModel::load(kConfigDir + "/pha_model.yaml", 1.175);
  const DiscreteModel discrete = discretise(model);
  int steps = 0, disagreements = 0;
  for (const std::string scenario : {"transfer", "missed", "stuck", "slipped"})
    for (uint64_t trial = 0; trial < 5; ++trial) {
      const EstimatorInputs inputs = handover_window(model, scenario, trial);
      KBestEstimator kbest(discrete, 20);
      ExactEstimator exact(discrete);
      const auto a = estimate_trace(kbest, inputs), b = estimate_trace(exact, inputs);
      for (size_t k = 0; k < a.size(); ++k) {
        EXPECT_LE(a[k].captured_mass, 1.0);
        EXPECT_GT(a[k].captured_mass, 0.0);
        EXPECT_NEAR(a[k].mode_probabilities.sum(), 1.0, 1e-12);
        ++steps;
        if (a[k].map_mode != b[k].map_mode) ++disagreements;
      }
    }
  EXPECT_EQ(disagreements, 0) << "of " << steps << " steps";
}

TEST(KBest, StepsAllocateNoMemoryAfterConstruction) {
  const PhaModel model = PhaModel::load(kConfigDir + "/pha_model.yaml", 1.175);
  const DiscreteModel discrete = discretise(model);
  const EstimatorInputs inputs = handover_window(model, "transfer", 0);
  KBestEstimator kbest(discrete, 20);
  kbest.initialise(inputs.observations.col(0));
  Eigen::VectorXd held(inputs.inputs.rows());
  counting_allocations = true;
  {
    std::vector<double> probe(16);  // the counter itself works
    keep_alive(probe);
  }
  ASSERT_GE(allocations_seen, 1);
  allocations_seen = 0;
  for (long k = 1; k < inputs.observations.cols(); ++k) {
    held = 0.5 * (inputs.inputs.col(k - 1) + inputs.inputs.col(k));
    kbest.step(inputs.commands[k - 1], held, inputs.observations.col(k));
  }
  counting_allocations = false;
  EXPECT_EQ(allocations_seen, 0);
  EXPECT_EQ(kbest.estimate().hypotheses, 20);
}

TEST(KBest, KEqualOneKeepsOneTrajectoryAndReportsLostMass) {
  const PhaModel model = PhaModel::load(kConfigDir + "/pha_model.yaml", 1.175);
  const DiscreteModel discrete = discretise(model);
  const EstimatorInputs inputs = handover_window(model, "transfer", 0);
  KBestEstimator kbest(discrete, 1);
  const auto rows = estimate_trace(kbest, inputs);
  double smallest = 1.0;
  for (const EstimateRow& row : rows) smallest = std::min(smallest, row.captured_mass);
  EXPECT_LT(smallest, 0.999);
  EXPECT_EQ(kbest.estimate().hypotheses, 1);
  EXPECT_THROW(KBestEstimator(discrete, 0), std::invalid_argument);
}

}  // namespace
}  // namespace handover
