#include <gtest/gtest.h>

#include "core/trajectory.hpp"

namespace handover {
namespace {

Trajectory three_points() {
  return Trajectory(
      {{0.0, {0, 0, 0}, 0.0}, {2.0, {1.0, -0.5, 0.2}, 0.4}, {5.0, {1.0, 0.5, 0.0}, 0.0}});
}

TEST(Trajectory, PassesThroughWaypointsAtRest) {
  const Trajectory trajectory = three_points();
  for (const Waypoint& w : trajectory.waypoints()) {
    SetPoint p = trajectory.sample(w.time_s);
    EXPECT_NEAR((p.position_m - w.position_m).norm(), 0.0, 1e-15);
    EXPECT_NEAR(p.velocity_m_per_s.norm(), 0.0, 1e-15);
    EXPECT_NEAR(p.acceleration_m_per_s2.norm(), 0.0, 1e-15);
    EXPECT_NEAR(p.q3_rad, w.q3_rad, 1e-15);
  }
}

TEST(Trajectory, PositionVelocityAccelerationContinuousAtKnots) {
  const Trajectory trajectory = three_points();
  const double eps = 1e-7;
  for (double knot : trajectory.knot_times()) {
    SetPoint before = trajectory.sample(knot - eps), after = trajectory.sample(knot + eps);
    EXPECT_NEAR((before.position_m - after.position_m).norm(), 0.0, 1e-6);
    EXPECT_NEAR((before.velocity_m_per_s - after.velocity_m_per_s).norm(), 0.0, 1e-5);
    EXPECT_NEAR((before.acceleration_m_per_s2 - after.acceleration_m_per_s2).norm(), 0.0, 1e-4);
  }
}

TEST(Trajectory, DerivativesMatchFiniteDifferences) {
  const Trajectory trajectory = three_points();
  const double h = 1e-6;
  for (double t = 0.1; t < 5.0; t += 0.37) {
    SetPoint p = trajectory.sample(t);
    SetPoint plus = trajectory.sample(t + h), minus = trajectory.sample(t - h);
    EXPECT_NEAR((p.velocity_m_per_s - (plus.position_m - minus.position_m) / (2 * h)).norm(), 0.0,
                1e-7);
    EXPECT_NEAR(
        (p.acceleration_m_per_s2 - (plus.velocity_m_per_s - minus.velocity_m_per_s) / (2 * h))
            .norm(),
        0.0, 1e-6);
  }
}

TEST(Trajectory, NoOvershootBeyondSegmentEnds) {
  const Trajectory trajectory = three_points();
  const auto& w = trajectory.waypoints();
  for (size_t segment = 0; segment + 1 < w.size(); ++segment)
    for (double t = w[segment].time_s; t <= w[segment + 1].time_s; t += 0.01) {
      Eigen::Vector3d p = trajectory.sample(t).position_m;
      for (int axis = 0; axis < 3; ++axis) {
        double lo = std::min(w[segment].position_m[axis], w[segment + 1].position_m[axis]);
        double hi = std::max(w[segment].position_m[axis], w[segment + 1].position_m[axis]);
        EXPECT_GE(p[axis], lo - 1e-15);
        EXPECT_LE(p[axis], hi + 1e-15);
      }
    }
}

TEST(Trajectory, HoldsBeforeFirstAndAfterLast) {
  const Trajectory trajectory = three_points();
  EXPECT_EQ(trajectory.sample(-1.0).position_m, trajectory.waypoints().front().position_m);
  EXPECT_EQ(trajectory.sample(9.0).position_m, trajectory.waypoints().back().position_m);
}

TEST(Trajectory, RejectsNonIncreasingTimes) {
  EXPECT_THROW(Trajectory({{1.0, {0, 0, 0}, 0}, {1.0, {1, 0, 0}, 0}}), std::invalid_argument);
  EXPECT_THROW(Trajectory({}), std::invalid_argument);
}

}  // namespace
}  // namespace handover
