#pragma once
// Putting two recordings of one task on a common clock: the lag between them, estimated by
// cross-correlating one signal, and the second trace resampled onto the first's times.
#include <string>
#include <vector>

#include "core/trace.hpp"

namespace handover {

// Signals a lag can be estimated from: a standard numeric column (pos_x ... xd2_z) or "speed",
// the norm of the velocity. Throws std::invalid_argument for other names.
std::vector<double> trace_signal(const Trace& trace, const std::string& signal);

struct LagEstimate {
  double lag_s = 0.0;        // second(t + lag) matches first(t): the second runs late by lag
  double correlation = 0.0;  // Pearson correlation at that lag, over the overlap
};

// Tries every lag j·Δ (Δ the first trace's first step) with |lag| ≤ max_lag_s, the second
// interpolated linearly; the resolution is Δ. Throws when no lag leaves 3 overlapping samples.
LagEstimate estimate_lag(const Trace& first, const Trace& second, const std::string& signal,
                         double max_lag_s);

struct AlignedTraces {
  std::vector<size_t> first_rows;  // rows of the first trace inside the overlap
  Trace second;                    // the second at those rows' times + lag (times: the first's)
};

// The second trace, shifted back by `lag_s`, at the first's times where both are defined.
AlignedTraces align(const Trace& first, const Trace& second, double lag_s);

}  // namespace handover
