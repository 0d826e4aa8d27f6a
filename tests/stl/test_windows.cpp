#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "stl/windows.hpp"

namespace handover {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
const std::vector<double> kTimes = {0.0, 0.5, 1.0, 2.0, 2.25, 4.0};
const std::vector<double> kValues = {3.0, 1.0, 4.0, 1.0, 5.0, 9.0};

TEST(Windows, FutureWindowsOnANonUniformGrid) {
  WindowWorkspace workspace;
  compute_windows(kTimes, 0.5, 1.0, TimeDirection::future, workspace);
  EXPECT_EQ(workspace.first, (std::vector<int>{1, 2, 3, 5, 5, 6}));
  EXPECT_EQ(workspace.last, (std::vector<int>{2, 2, 3, 4, 4, 5}));
}

TEST(Windows, PastWindowsOnANonUniformGrid) {
  WindowWorkspace workspace;
  compute_windows(kTimes, 0.0, 0.5, TimeDirection::past, workspace);
  EXPECT_EQ(workspace.first, (std::vector<int>{0, 0, 1, 3, 3, 5}));
  EXPECT_EQ(workspace.last, (std::vector<int>{0, 1, 2, 3, 4, 5}));
}

// On a 0.1 s trace t_j - t_i is a rounding error off the interval's end at about half the
// samples (0.30000000000000004 > 0.3); membership must not depend on it. Both grids a trace
// can carry: times computed as k · 0.1, and times read from CSV text ("0.3").
TEST(Windows, IntervalEndsOnA0_1sGridDoNotDependOnRounding) {
  const int n = 601;
  std::vector<double> computed(n), parsed(n);
  for (int k = 0; k < n; ++k) {
    computed[k] = k * 0.1;
    parsed[k] = std::stod(std::to_string(k / 10) + "." + std::to_string(k % 10));
  }
  for (const std::vector<double>* times : {&computed, &parsed}) {
    for (const double bound_s : {0.3, 0.7, 1.3, 1.5, 5.0, 30.0}) {
      const int steps = static_cast<int>(std::lround(bound_s / 0.1));
      WindowWorkspace future, past, point;
      compute_windows(*times, 0.0, bound_s, TimeDirection::future, future);
      compute_windows(*times, 0.0, bound_s, TimeDirection::past, past);
      compute_windows(*times, bound_s, bound_s, TimeDirection::future, point);
      for (int i = 0; i < n; ++i) {
        ASSERT_EQ(future.first[i], i) << bound_s << " at " << i;
        ASSERT_EQ(future.last[i], std::min(i + steps, n - 1)) << bound_s << " at " << i;
        ASSERT_EQ(past.first[i], std::max(i - steps, 0)) << bound_s << " at " << i;
        ASSERT_EQ(past.last[i], i) << bound_s << " at " << i;
        if (i + steps < n) {
          ASSERT_EQ(point.first[i], i + steps) << bound_s << " at " << i;
          ASSERT_EQ(point.last[i], i + steps) << bound_s << " at " << i;
        }
      }
    }
  }
}

TEST(Windows, SlidingExtremaWithEmptyWindows) {
  WindowWorkspace workspace;
  std::vector<double> out(kTimes.size());
  compute_windows(kTimes, 0.5, 1.0, TimeDirection::future, workspace);
  sliding_minimum(kValues, workspace.first, workspace.last, out, workspace.deque);
  EXPECT_EQ(out, (std::vector<double>{1, 4, 1, kInfinity, kInfinity, kInfinity}));
  sliding_maximum(kValues, workspace.first, workspace.last, out, workspace.deque);
  EXPECT_EQ(out, (std::vector<double>{4, 4, 1, -kInfinity, -kInfinity, -kInfinity}));

  compute_windows(kTimes, 0.0, 0.5, TimeDirection::past, workspace);
  sliding_minimum(kValues, workspace.first, workspace.last, out, workspace.deque);
  EXPECT_EQ(out, (std::vector<double>{3, 1, 1, 1, 1, 9}));
  sliding_maximum(kValues, workspace.first, workspace.last, out, workspace.deque);
  EXPECT_EQ(out, (std::vector<double>{3, 3, 4, 1, 5, 9}));
}

TEST(Windows, BoundedUntilByHand) {
  const std::vector<double> times = {0, 1, 2, 3, 4};
  const std::vector<double> left = {2, 3, -1, 4, 5};
  const std::vector<double> right = {-5, 1, 6, -2, 7};
  WindowWorkspace workspace;
  std::vector<double> out(times.size());
  bounded_until(times, left, right, 1.0, 2.0, out, workspace);
  EXPECT_EQ(out, (std::vector<double>{2, 3, -1, 4, -kInfinity}));
  bounded_until(times, left, right, 0.0, 1.0, out, workspace);
  EXPECT_EQ(out, (std::vector<double>{1, 3, 6, 4, 7}));
  // A window past the next samples: they are skipped, not queued.
  bounded_until(times, left, right, 3.0, 3.0, out, workspace);
  EXPECT_EQ(out, (std::vector<double>{-2, -1, -kInfinity, -kInfinity, -kInfinity}));
}

}  // namespace
}  // namespace handover
