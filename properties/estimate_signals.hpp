#pragma once
// The signals a property suite reads from one run: the trace's columns, the derived
// tracking error and, when an estimator was run over the trace, its est.csv columns.
#include <string>
#include <string_view>

#include "core/trace.hpp"
#include "stl/signals.hpp"

namespace handover {

// make_signal_table's signals plus `tracking_error` = |pos - xd2| (Euclidean, metres). A trace
// recorded with the estimator in the loop (a `map_mode_index` column) also gives `map_mode` and
// `estimate_error`, and, when the plant recorded WAM2's true state (plants/true_state.hpp),
// `nees` (the estimate's normalised estimation error squared against it, 6 degrees of freedom)
// and `nees_average` (its mean over the trailing 5 s); unless `recorded_estimates` is false:
// then the estimate columns it carries are left out, so that an est.csv can provide them instead.
SignalTable make_run_signal_table(const Trace& trace, bool recorded_estimates = true);

// Adds an est.csv (see pha/trace_estimation.hpp) to a table made from the trace it was
// computed from: `map_mode` (mode signal: empty, WAM2, both), every `p_<mode>`, each state
// column under the prefix `est_` (est_x ...), `captured_mass`, `recovered` (when present: 1
// where the estimator re-initialised) and, when the states include x, y and z,
// `estimate_error` = |est position - pos| (Euclidean, metres).
// Throws InputError naming the file, line and field: a missing time or map_mode column, a time
// that differs from the trace's at the same sample, a row count that differs from the trace's,
// an unknown map_mode, a number that is not finite.
void add_estimate_signals(const std::string& estimates_path, SignalTable* table);

// True for the names only an est.csv provides, so a property that reads one is not
// applicable to a run without estimates rather than misspelt.
bool is_estimate_signal(std::string_view name);

}  // namespace handover
