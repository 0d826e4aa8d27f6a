#include "stl/windows.hpp"

#include <algorithm>
#include <limits>

namespace handover {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// `keep_back(back, incoming)` says whether the deque's back survives an incoming sample: for a
// minimum, only samples smaller than everything after them can ever be a window's minimum.
template <typename KeepBack>
void sliding_extremum(std::span<const double> values, std::span<const int> first,
                      std::span<const int> last, std::span<double> out, std::vector<int>& deque,
                      double empty_value, KeepBack keep_back) {
  const int n = static_cast<int>(out.size());
  deque.resize(values.size());
  int head = 0, tail = 0, next = 0;  // deque[head, tail) holds increasing sample indices
  for (int i = 0; i < n; ++i) {
    for (; next <= last[i]; ++next) {
      while (tail > head && !keep_back(values[deque[tail - 1]], values[next])) --tail;
      deque[tail++] = next;
    }
    while (head < tail && deque[head] < first[i]) ++head;
    out[i] = head < tail ? values[deque[head]] : empty_value;
  }
}

using Clamp = WindowWorkspace::Clamp;

// (outer o inner)(x) = outer(inner(x)); clamps are closed under composition.
Clamp compose(const Clamp& outer, const Clamp& inner) {
  return {std::max(outer.floor, std::min(outer.ceiling, inner.floor)),
          std::min(outer.ceiling, inner.ceiling)};
}

}  // namespace

void compute_windows(std::span<const double> times_s, double lower_s, double upper_s,
                     TimeDirection direction, WindowWorkspace& workspace) {
  const int n = static_cast<int>(times_s.size());
  workspace.first.resize(n);
  workspace.last.resize(n);
  int first = 0, last = -1;
  for (int i = 0; i < n; ++i) {
    const double t = times_s[i];
    const double lower = lower_s - kWindowTolerance_s, upper = upper_s + kWindowTolerance_s;
    if (direction == TimeDirection::future) {
      while (first < n && times_s[first] - t < lower) ++first;
      while (last + 1 < n && times_s[last + 1] - t <= upper) ++last;
    } else {
      while (t - times_s[first] > upper) ++first;
      while (last + 1 < n && t - times_s[last + 1] >= lower) ++last;
    }
    workspace.first[i] = first;
    workspace.last[i] = last;
  }
}

void sliding_minimum(std::span<const double> values, std::span<const int> first,
                     std::span<const int> last, std::span<double> out, std::vector<int>& deque) {
  sliding_extremum(values, first, last, out, deque, kInfinity,
                   [](double back, double incoming) { return back < incoming; });
}

void sliding_maximum(std::span<const double> values, std::span<const int> first,
                     std::span<const int> last, std::span<double> out, std::vector<int>& deque) {
  sliding_extremum(values, first, last, out, deque, -kInfinity,
                   [](double back, double incoming) { return back > incoming; });
}

void bounded_until(std::span<const double> times_s, std::span<const double> left,
                   std::span<const double> right, double lower_s, double upper_s,
                   std::span<double> out, WindowWorkspace& workspace) {
  const int n = static_cast<int>(times_s.size());
  compute_windows(times_s, lower_s, upper_s, TimeDirection::future, workspace);

  // m_i = min_{i <= k < first(i)} left[k]: `left` must hold before the window opens.
  workspace.prefix_first.resize(n);
  workspace.prefix_last.resize(n);
  for (int i = 0; i < n; ++i) {
    workspace.prefix_first[i] = i;
    workspace.prefix_last[i] = workspace.first[i] - 1;
  }
  workspace.prefix_minimum.resize(n);
  sliding_minimum(left, workspace.prefix_first, workspace.prefix_last, workspace.prefix_minimum,
                  workspace.deque);

  // Inside the window [l, h]: max_{l<=j<=h} min(right[j], min_{l<=k<j} left[k])
  //   = (f_l o f_{l+1} o ... o f_h)(-inf),  f_j(x) = max(right[j], min(left[j], x)).
  // The queue holds samples [begin, end): [begin, begin + front size) as suffix compositions
  // on the front stack (top = begin), the rest composed into `back`.
  const Clamp identity{-kInfinity, kInfinity};
  std::vector<Clamp>& front = workspace.front_stack;
  front.clear();
  front.reserve(n);
  Clamp back = identity;
  int begin = 0, end = 0;
  for (int i = 0; i < n; ++i) {
    for (; end <= workspace.last[i]; ++end) back = compose(back, Clamp{right[end], left[end]});
    while (begin < workspace.first[i] && begin < end) {
      if (front.empty()) {
        Clamp suffix = identity;
        for (int j = end - 1; j >= begin; --j) {
          suffix = compose(Clamp{right[j], left[j]}, suffix);
          front.push_back(suffix);
        }
        back = identity;
      }
      front.pop_back();
      ++begin;
    }
    if (begin < workspace.first[i]) begin = end = workspace.first[i];  // skipped, never queued
    const Clamp window = front.empty() ? back : compose(front.back(), back);
    out[i] = std::min(workspace.prefix_minimum[i], window.floor);
  }
}

}  // namespace handover
