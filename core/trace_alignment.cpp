#include "core/trace_alignment.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/trace_resampling.hpp"

namespace handover {
namespace {

double component(const TraceSample& s, int column) {  // standard numeric column 1..12
  const int i = column - 1;
  const Vec3& v = i < 3   ? s.position_m
                  : i < 6 ? s.velocity_m_per_s
                  : i < 9 ? s.setpoint1_m
                          : s.setpoint2_m;
  return v[i % 3];
}

// Linear interpolation of `values` (at `times`, increasing) at t inside their range.
double interpolate(const std::vector<double>& times, const std::vector<double>& values, double t) {
  const auto upper = std::lower_bound(times.begin(), times.end(), t);
  const size_t b = static_cast<size_t>(upper - times.begin());
  if (times[b] == t || b == 0) return values[b];
  const double w = (t - times[b - 1]) / (times[b] - times[b - 1]);
  return (1 - w) * values[b - 1] + w * values[b];
}

std::vector<double> times_of(const Trace& trace) {
  std::vector<double> times;
  for (const TraceSample& s : trace.samples) times.push_back(s.time_s);
  return times;
}

}  // namespace

std::vector<double> trace_signal(const Trace& trace, const std::string& signal) {
  std::vector<double> values;
  if (signal == "speed") {
    for (const TraceSample& s : trace.samples) values.push_back(s.velocity_m_per_s.norm());
    return values;
  }
  const auto& standard = trace_standard_columns();
  for (int column = 1; column <= 12; ++column)
    if (standard[column] == signal) {
      for (const TraceSample& s : trace.samples) values.push_back(component(s, column));
      return values;
    }
  throw std::invalid_argument("unknown signal '" + signal + "'; expected speed or pos_x ... xd2_z");
}

LagEstimate estimate_lag(const Trace& first, const Trace& second, const std::string& signal,
                         double max_lag_s) {
  if (first.samples.size() < 3 || second.samples.size() < 3)
    throw std::invalid_argument("lag estimation needs at least 3 samples in each trace");
  const std::vector<double> a = trace_signal(first, signal), b = trace_signal(second, signal);
  const std::vector<double> times_a = times_of(first), times_b = times_of(second);
  const double step = times_a[1] - times_a[0];
  const long steps = std::lround(std::floor(max_lag_s / step + 1e-9));
  LagEstimate best{0.0, -2.0};
  for (long j = -steps; j <= steps; ++j) {
    const double lag = static_cast<double>(j) * step;
    double n = 0, sum_a = 0, sum_b = 0, sum_aa = 0, sum_bb = 0, sum_ab = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      const double t = times_a[i] + lag;
      if (t < times_b.front() || t > times_b.back()) continue;
      const double x = a[i], y = interpolate(times_b, b, t);
      n += 1, sum_a += x, sum_b += y, sum_aa += x * x, sum_bb += y * y, sum_ab += x * y;
    }
    if (n < 3) continue;
    const double covariance = sum_ab - sum_a * sum_b / n;
    const double spread = std::sqrt((sum_aa - sum_a * sum_a / n) * (sum_bb - sum_b * sum_b / n));
    const double correlation = spread > 0 ? covariance / spread : 0.0;
    if (correlation > best.correlation) best = {lag, correlation};
  }
  if (best.correlation < -1.5)
    throw std::invalid_argument("the traces do not overlap in time at any lag within " +
                                std::to_string(max_lag_s) + " s");
  return best;
}

AlignedTraces align(const Trace& first, const Trace& second, double lag_s) {
  if (second.samples.empty()) throw std::invalid_argument("cannot align to an empty trace");
  AlignedTraces aligned;
  std::vector<double> shifted;
  for (size_t row = 0; row < first.samples.size(); ++row) {
    const double t = first.samples[row].time_s + lag_s;
    if (t < second.samples.front().time_s || t > second.samples.back().time_s) continue;
    aligned.first_rows.push_back(row);
    shifted.push_back(t);
  }
  if (aligned.first_rows.empty()) throw std::invalid_argument("the aligned traces do not overlap");
  aligned.second = resample(second, shifted);
  for (size_t k = 0; k < shifted.size(); ++k)
    aligned.second.samples[k].time_s = first.samples[aligned.first_rows[k]].time_s;
  return aligned;
}

}  // namespace handover
