#pragma once
// Time-based sliding windows on a non-uniform sample grid, in time linear in the trace length.
//
// For sample i and interval [a, b] (seconds), the window is every sample j with
//   future: a - ε <= t_j - t_i <= b + ε        past: a - ε <= t_i - t_j <= b + ε
// with ε = kWindowTolerance_s. Sample times such as 0.1 · 3 are not exact in binary, so
// t_j - t_i comes out a rounding error above or below the interval's end; ε, far above that
// rounding and far below any sample period, makes the decision independent of it (a sample
// 0.3 s ahead is in [0, 0.3] at every sample of a 0.1 s trace). As t is strictly increasing,
// each window is a contiguous index range whose ends never move backwards as i grows; samples
// past either end of the trace are simply absent.
#include <span>
#include <vector>

namespace handover {

enum class TimeDirection { future, past };

inline constexpr double kWindowTolerance_s = 1e-9;

// Whether a sample `offset_s` ahead (future) or behind (past) lies in the interval.
inline bool in_interval(double offset_s, double lower_s, double upper_s) {
  return offset_s >= lower_s - kWindowTolerance_s && offset_s <= upper_s + kWindowTolerance_s;
}

// Scratch storage the window algorithms reuse between calls; sized on first use.
struct WindowWorkspace {
  std::vector<int> first;  // first[i]..last[i]: window of sample i, empty when first > last
  std::vector<int> last;
  std::vector<int> deque;  // monotone deque of sample indices
  std::vector<int> prefix_first;
  std::vector<int> prefix_last;
  std::vector<double> prefix_minimum;
  struct Clamp {  // x -> max(floor, min(ceiling, x))
    double floor;
    double ceiling;
  };
  std::vector<Clamp> front_stack;
};

// Fills workspace.first/last with every sample's window.
void compute_windows(std::span<const double> times_s, double lower_s, double upper_s,
                     TimeDirection direction, WindowWorkspace& workspace);

// out[i] = min (max) of values over the window [first[i], last[i]]; +inf (-inf) when empty.
// Lemire's monotone deque: every index enters and leaves the deque at most once.
void sliding_minimum(std::span<const double> values, std::span<const int> first,
                     std::span<const int> last, std::span<double> out, std::vector<int>& deque);
void sliding_maximum(std::span<const double> values, std::span<const int> first,
                     std::span<const int> last, std::span<double> out, std::vector<int>& deque);

// Robust bounded until on the sample grid:
//   out[i] = max_{j in window(i)} min(right[j], min_{i <= k < j} left[k])   (-inf when empty)
// The window is the future window of [lower_s, upper_s]. Uses min_{i<=k<first(i)} left[k] and
// a two-stack queue over the window whose elements compose clamps
// x -> max(right[j], min(left[j], x)), so it too runs in amortised linear time.
void bounded_until(std::span<const double> times_s, std::span<const double> left,
                   std::span<const double> right, double lower_s, double upper_s,
                   std::span<double> out, WindowWorkspace& workspace);

}  // namespace handover
