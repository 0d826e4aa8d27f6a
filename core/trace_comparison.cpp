#include "core/trace_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/trace_alignment.hpp"

namespace handover {
namespace {

struct Accumulator {
  double sum_squares = 0, max_abs = 0, steady_sum = 0;
  int samples = 0, steady_samples = 0;

  void add(double difference, bool steady) {
    sum_squares += difference * difference;
    max_abs = std::max(max_abs, std::abs(difference));
    ++samples;
    if (steady) steady_sum += difference, ++steady_samples;
  }
  SignalDifference result() const {
    SignalDifference d;
    d.rms = samples ? std::sqrt(sum_squares / samples) : 0.0;
    d.max_abs = max_abs;
    d.samples = samples;
    d.steady_samples = steady_samples;
    if (steady_samples) d.steady_offset = steady_sum / steady_samples;
    return d;
  }
};

using Accumulators = std::array<Accumulator, kComparedSignalCount>;

std::array<SignalDifference, kComparedSignalCount> results(const Accumulators& accumulators) {
  std::array<SignalDifference, kComparedSignalCount> out;
  for (int i = 0; i < kComparedSignalCount; ++i) out[i] = accumulators[i].result();
  return out;
}

// Per row of the first trace: have both set points been still for the settle time?
std::vector<bool> steady_rows(const Trace& trace, const ComparisonOptions& options) {
  std::vector<bool> steady(trace.samples.size(), false);
  double last_move_s = trace.samples.front().time_s;
  for (size_t row = 1; row < trace.samples.size(); ++row) {
    const TraceSample& s = trace.samples[row];
    const TraceSample& previous = trace.samples[row - 1];
    if ((s.setpoint1_m - previous.setpoint1_m).lpNorm<Eigen::Infinity>() >
            options.still_tolerance_m ||
        (s.setpoint2_m - previous.setpoint2_m).lpNorm<Eigen::Infinity>() >
            options.still_tolerance_m)
      last_move_s = s.time_s;
    steady[row] = s.time_s - last_move_s >= options.settle_time_s - 1e-9;
  }
  return steady;
}

}  // namespace

const std::array<std::string, kComparedSignalCount>& compared_signals() {
  static const std::array<std::string, kComparedSignalCount> names = {"pos_x", "pos_y", "pos_z",
                                                                      "vel_x", "vel_y", "vel_z"};
  return names;
}

TraceComparison compare_traces(const Trace& first, const Trace& second,
                               const ComparisonOptions& options) {
  TraceComparison comparison;
  comparison.lag_signal = options.lag_signal;
  const LagEstimate lag = estimate_lag(first, second, options.lag_signal, options.max_lag_s);
  comparison.lag_s = lag.lag_s;
  comparison.lag_correlation = lag.correlation;
  const AlignedTraces aligned = align(first, second, lag.lag_s);
  const std::vector<bool> steady = steady_rows(first, options);
  comparison.compared_samples = static_cast<int>(aligned.first_rows.size());

  Accumulators overall{}, segment{};
  SegmentComparison current;
  auto close_segment = [&](double end_s) {
    current.end_s = end_s;
    current.signals = results(segment);
    comparison.segments.push_back(current);
    segment = Accumulators{};
  };
  for (size_t k = 0; k < aligned.first_rows.size(); ++k) {
    const TraceSample& a = first.samples[aligned.first_rows[k]];
    const TraceSample& b = aligned.second.samples[k];
    if (k == 0)
      current = {a.mode, a.time_s, a.time_s, {}};
    else if (a.mode != current.mode) {
      close_segment(a.time_s);
      current = {a.mode, a.time_s, a.time_s, {}};
    }
    const bool is_steady = steady[aligned.first_rows[k]];
    for (int i = 0; i < 3; ++i) {
      for (Accumulators* target : {&overall, &segment}) {
        (*target)[i].add(b.position_m[i] - a.position_m[i], is_steady);
        (*target)[3 + i].add(b.velocity_m_per_s[i] - a.velocity_m_per_s[i], is_steady);
      }
    }
  }
  close_segment(first.samples[aligned.first_rows.back()].time_s);
  comparison.overall = results(overall);
  return comparison;
}

std::string TraceComparison::BriefReport() const {
  std::ostringstream text;
  text.precision(4);
  text << "Lag " << lag_s << " s (" << lag_signal << ", correlation " << lag_correlation << "), "
       << compared_samples << " samples compared, " << segments.size() << " mode segments.\n";
  text << "signal      RMS          max          steady offset\n";
  for (int i = 0; i < kComparedSignalCount; ++i) {
    const SignalDifference& d = overall[i];
    text << compared_signals()[i] << "   " << std::fixed;
    text.precision(6);
    text << d.rms << "     " << d.max_abs << "     ";
    if (d.steady_offset)
      text << *d.steady_offset << " (" << d.steady_samples << " samples)";
    else
      text << "none (no steady samples)";
    text << '\n' << std::defaultfloat;
    text.precision(4);
  }
  return text.str();
}

}  // namespace handover
