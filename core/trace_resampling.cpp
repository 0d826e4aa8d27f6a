#include "core/trace_resampling.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace handover {

Trace resample(const Trace& trace, const std::vector<double>& times_s) {
  const auto& samples = trace.samples;
  if (samples.empty()) throw std::invalid_argument("cannot resample an empty trace");
  Trace out;
  out.extra_columns = trace.extra_columns;
  const size_t width = trace.extra_columns.size();
  out.samples.reserve(times_s.size());
  out.extra_values.reserve(times_s.size() * width);
  size_t upper = 0;  // first sample at or after the time; times increase, so it only moves on
  for (double t : times_s) {
    if (!out.samples.empty() && !(t > out.samples.back().time_s))
      throw std::invalid_argument("resampling times must increase strictly");
    if (t < samples.front().time_s || t > samples.back().time_s)
      throw std::invalid_argument("resampling time " + std::to_string(t) +
                                  " s lies outside the trace (" +
                                  std::to_string(samples.front().time_s) + " to " +
                                  std::to_string(samples.back().time_s) + " s)");
    while (samples[upper].time_s < t) ++upper;
    const size_t lower = samples[upper].time_s == t ? upper : upper - 1;
    const TraceSample& a = samples[lower];
    const TraceSample& b = samples[upper];
    const double w = upper == lower ? 0.0 : (t - a.time_s) / (b.time_s - a.time_s);
    TraceSample s;
    s.time_s = t;
    s.position_m = (1 - w) * a.position_m + w * b.position_m;
    s.velocity_m_per_s = (1 - w) * a.velocity_m_per_s + w * b.velocity_m_per_s;
    s.setpoint1_m = (1 - w) * a.setpoint1_m + w * b.setpoint1_m;
    s.setpoint2_m = (1 - w) * a.setpoint2_m + w * b.setpoint2_m;
    s.command = a.command;
    s.mode = a.mode;
    out.samples.push_back(s);
    for (size_t column = 0; column < width; ++column)
      out.extra_values.push_back((1 - w) * trace.extra(lower, static_cast<int>(column)) +
                                 w * trace.extra(upper, static_cast<int>(column)));
  }
  return out;
}

std::vector<double> uniform_times(double first_s, double last_s, double period_s) {
  if (!(period_s > 0.0)) throw std::invalid_argument("resampling period must be positive");
  std::vector<double> times;
  const long steps = std::lround(std::floor((last_s - first_s) / period_s + 1e-6));
  for (long k = 0; k <= steps; ++k) times.push_back(first_s + static_cast<double>(k) * period_s);
  if (times.back() > last_s) times.back() = last_s;  // the 1e-6 slack, never past the end
  return times;
}

}  // namespace handover
