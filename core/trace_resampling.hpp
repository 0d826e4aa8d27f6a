#pragma once
// A trace at other times: numeric columns (standard and extra) interpolated linearly, the hand
// command and the mode taken from the latest sample at or before each time (they are events).
#include <vector>

#include "core/trace.hpp"

namespace handover {

// `times_s` must increase strictly and lie within the trace's first and last time; throws
// std::invalid_argument otherwise.
Trace resample(const Trace& trace, const std::vector<double>& times_s);

// first, first + period, ... up to `last_s` (within a millionth of a period): times as k·period,
// never accumulated.
std::vector<double> uniform_times(double first_s, double last_s, double period_s);

}  // namespace handover
