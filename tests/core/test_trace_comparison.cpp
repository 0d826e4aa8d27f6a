#include <gtest/gtest.h>

#include <cmath>

#include "core/trace_comparison.hpp"

namespace handover {
namespace {

// A smooth motion with a set-point step every 6 s (so there are steady stretches), sampled at 0.1
// s; `delay_s` shifts the motion later in time, `offset_m` is added to pos_x.
Trace motion(double delay_s, double offset_m) {
  Trace trace;
  for (int k = 0; k <= 400; ++k) {
    TraceSample s;
    s.time_s = 0.1 * k;
    const double t = s.time_s - delay_s;
    const double x = 0.1 * std::sin(0.7 * t) + 0.05 * std::sin(1.9 * t);
    const double v = 0.07 * std::cos(0.7 * t) + 0.095 * std::cos(1.9 * t);
    s.position_m = {x + offset_m, 0.5 * x, 0.3 + 0.1 * x};
    s.velocity_m_per_s = {v, 0.5 * v, 0.1 * v};
    s.setpoint2_m = {0.1 * std::floor(s.time_s / 6.0), 0.0, 0.3};
    s.mode = s.time_s < 20.0 ? GraspMode::empty : GraspMode::WAM2;
    trace.samples.push_back(s);
  }
  return trace;
}

TEST(TraceComparison, ATraceAgainstItselfHasNoLagAndNoDifference) {
  const Trace trace = motion(0.0, 0.0);
  const TraceComparison c = compare_traces(trace, trace);
  EXPECT_EQ(c.lag_s, 0.0);
  EXPECT_NEAR(c.lag_correlation, 1.0, 1e-12);
  EXPECT_EQ(c.compared_samples, 401);
  for (const SignalDifference& d : c.overall) {
    EXPECT_EQ(d.rms, 0.0);
    EXPECT_EQ(d.max_abs, 0.0);
    ASSERT_TRUE(d.steady_offset);
    EXPECT_EQ(*d.steady_offset, 0.0);
  }
  ASSERT_EQ(c.segments.size(), 2u);
  EXPECT_EQ(c.segments[0].mode, GraspMode::empty);
  EXPECT_EQ(c.segments[1].mode, GraspMode::WAM2);
  EXPECT_DOUBLE_EQ(c.segments[1].start_s, 20.0);
}

TEST(TraceComparison, RecoversAKnownShiftAndOffset) {
  const Trace simulated = motion(0.0, 0.0);
  const Trace hardware = motion(0.3, 0.005);  // 0.3 s late, 5 mm off in x
  const TraceComparison c = compare_traces(simulated, hardware);
  EXPECT_NEAR(c.lag_s, 0.3, 1e-9);
  // Once aligned, only the offset remains.
  ASSERT_TRUE(c.overall[0].steady_offset);
  EXPECT_NEAR(*c.overall[0].steady_offset, 0.005, 1e-9);
  EXPECT_NEAR(c.overall[0].rms, 0.005, 1e-9);
  for (int i = 1; i < kComparedSignalCount; ++i) EXPECT_NEAR(c.overall[i].max_abs, 0.0, 1e-9);
  EXPECT_EQ(c.compared_samples, 401 - 3);  // the last 0.3 s of the first have no partner
}

TEST(TraceComparison, SteadyOffsetNeedsStillSetPoints) {
  Trace moving = motion(0.0, 0.0);
  for (size_t k = 0; k < moving.samples.size(); ++k) moving.samples[k].setpoint2_m.x() = 0.001 * k;
  const TraceComparison c = compare_traces(moving, moving);
  EXPECT_FALSE(c.overall[0].steady_offset);
  EXPECT_EQ(c.overall[0].steady_samples, 0);
}

TEST(TraceComparison, UnknownLagSignalIsRejected) {
  const Trace trace = motion(0.0, 0.0);
  ComparisonOptions options;
  options.lag_signal = "pos_w";
  EXPECT_THROW(compare_traces(trace, trace, options), std::invalid_argument);
}

}  // namespace
}  // namespace handover
