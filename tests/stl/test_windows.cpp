#include <gtest/gtest.h>

#include <limits>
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
