#include <gtest/gtest.h>

#include "plants/plant.hpp"

namespace handover {
namespace {

// A plant whose state is its clock: enough to check what the base class enforces.
class ClockPlant final : public Plant {
 public:
  std::string name() const override { return "clock"; }
  std::vector<std::string> extra_columns() const override { return {"ticks"}; }

 private:
  struct State final : PlantState {
    int ticks = 0;
  };
  std::unique_ptr<PlantState> do_start(const Task&, const TrialConditions&) const override {
    return std::make_unique<State>();
  }
  void do_advance(PlantState& state, const Plan&, double) const override {
    ++static_cast<State&>(state).ticks;
  }
  PlantSample do_sample(PlantState& state, const Plan&) const override {
    PlantSample sample;
    sample.sample.time_s = state.time_s;
    sample.extras = {static_cast<double>(static_cast<State&>(state).ticks)};
    return sample;
  }
};

TEST(Plant, SimulateSamplesOnTheGridFromZeroToTheEnd) {
  Task task;
  task.plan.duration_s = 1.0;
  const Trace trace = simulate(ClockPlant(), task, {}, 0.1);
  ASSERT_EQ(trace.samples.size(), 11u);
  for (size_t k = 0; k < trace.samples.size(); ++k) {
    EXPECT_EQ(trace.samples[k].time_s, k * 0.1);
    EXPECT_EQ(trace.extra(k, 0), static_cast<double>(k));
  }
  EXPECT_EQ(trace.extra_columns, std::vector<std::string>{"ticks"});
}

TEST(Plant, RefusesToGoBackInTimeOrBadMass) {
  Task task;
  ClockPlant plant;
  auto state = plant.start(task, {});
  plant.advance(*state, task.plan, 0.5);
  EXPECT_THROW(plant.advance(*state, task.plan, 0.5), std::invalid_argument);
  EXPECT_THROW(plant.advance(*state, task.plan, std::nan("")), std::invalid_argument);
  TrialConditions negative;
  negative.object_mass_kg = -1.0;
  EXPECT_THROW(plant.start(task, negative), std::invalid_argument);
}

}  // namespace
}  // namespace handover
