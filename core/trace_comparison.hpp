#pragma once
// How far a second recording of a task (hardware) is from a first (simulation): per endpoint
// signal and per mode segment of the first trace, the RMS and largest difference and the
// steady-state offset, after aligning the two in time.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/trace.hpp"

namespace handover {

struct ComparisonOptions {
  // See trace_signal(). A position, not "speed": the velocity's largest features are the transients
  // at grasp changes, whose instants differ from run to run and drag the correlation peak off.
  std::string lag_signal = "pos_x";
  double max_lag_s = 2.0;  // lags tried: ±this, in steps of the first trace's period
  // A sample is steady when both set points have not moved for this long before it.
  double settle_time_s = 2.0;
  double still_tolerance_m = 1e-9;  // a set point that moves less than this is still
};

inline constexpr int kComparedSignalCount = 6;
// pos_x, pos_y, pos_z, vel_x, vel_y, vel_z
const std::array<std::string, kComparedSignalCount>& compared_signals();

struct SignalDifference {  // of second − first, in m or m/s
  double rms = 0.0;
  double max_abs = 0.0;
  std::optional<double> steady_offset;  // mean over steady samples; none if there are none
  int samples = 0;
  int steady_samples = 0;
};

struct SegmentComparison {
  std::optional<GraspMode> mode;  // the first trace's true mode; none: unknown
  double start_s = 0.0;
  double end_s = 0.0;
  std::array<SignalDifference, kComparedSignalCount> signals;
};

struct TraceComparison {
  double lag_s = 0.0;
  double lag_correlation = 0.0;
  std::string lag_signal;
  int compared_samples = 0;
  std::array<SignalDifference, kComparedSignalCount> overall;
  std::vector<SegmentComparison> segments;

  std::string BriefReport() const;
};

// Estimates the lag, aligns the second onto the first's times, and compares them.
TraceComparison compare_traces(const Trace& first, const Trace& second,
                               const ComparisonOptions& options = {});

}  // namespace handover
