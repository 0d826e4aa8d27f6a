#include <gtest/gtest.h>

#include "core/trace_resampling.hpp"

namespace handover {
namespace {

TEST(TraceResampling, InterpolatesNumbersAndHoldsEvents) {
  Trace trace;
  for (int k = 0; k < 3; ++k) {
    TraceSample s;
    s.time_s = 0.1 * k;
    s.position_m = {1.0 * k, 0.0, 0.0};
    s.command = k == 1 ? std::optional(HandCommand::WAM2_CLOSE) : std::nullopt;
    trace.samples.push_back(s);
  }
  trace.add_extra_column("torque", {0.0, 2.0, 4.0});
  const Trace out = resample(trace, {0.05, 0.1, 0.15});
  EXPECT_NEAR(out.samples[0].position_m.x(), 0.5, 1e-12);
  EXPECT_NEAR(out.extra(2, 0), 3.0, 1e-12);
  EXPECT_FALSE(out.samples[0].command);
  EXPECT_EQ(out.samples[1].command, HandCommand::WAM2_CLOSE);
  EXPECT_EQ(out.samples[2].command, HandCommand::WAM2_CLOSE);
  EXPECT_THROW(resample(trace, {0.3}), std::invalid_argument);
}

TEST(TraceResampling, UniformTimesAreMultiplesOfThePeriod) {
  const std::vector<double> times = uniform_times(0.0, 1.0, 0.1);
  ASSERT_EQ(times.size(), 11u);
  EXPECT_EQ(times[3], 3 * 0.1);
}

}  // namespace
}  // namespace handover
