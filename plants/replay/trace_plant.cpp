#include "plants/replay/trace_plant.hpp"

#include <algorithm>
#include <cmath>

#include "core/csv.hpp"
#include "core/error.hpp"

namespace handover {
namespace {

// Recorded times are decimal text; a requested k·Δt matches a row within this.
constexpr double kTimeTolerance_s = 1e-9;

struct ReplayState final : PlantState {
  size_t row = 0;
};

}  // namespace

TracePlant::TracePlant(Trace trace, std::string file)
    : trace_(std::move(trace)), file_(std::move(file)) {
  if (trace_.samples.size() < 2)
    throw InputError(file_, 0, "", "a replayed trace needs at least two samples");
  if (std::abs(trace_.samples.front().time_s) > kTimeTolerance_s)
    throw InputError(file_, 2, "time",
                     "a replayed trace must start at 0 s, it starts at " +
                         format_number(trace_.samples.front().time_s) +
                         " s (import with time.start_at_zero: true)");
}

TracePlant TracePlant::load(const std::string& path) { return TracePlant(read_trace(path), path); }

double TracePlant::sample_period_s() const {
  return trace_.samples[1].time_s - trace_.samples[0].time_s;
}

std::unique_ptr<PlantState> TracePlant::do_start(const Task&, const TrialConditions&) const {
  return std::make_unique<ReplayState>();
}

void TracePlant::do_advance(PlantState& state, const Plan&, double time_s) const {
  auto& replay = static_cast<ReplayState&>(state);
  const auto& samples = trace_.samples;
  const auto after =
      std::lower_bound(samples.begin() + replay.row, samples.end(), time_s - kTimeTolerance_s,
                       [](const TraceSample& s, double t) { return s.time_s < t; });
  if (after == samples.end() || std::abs(after->time_s - time_s) > kTimeTolerance_s)
    throw InputError(file_, 0, "time",
                     "replay cannot advance to " + format_number(time_s) +
                         " s: the trace has no sample at that time (it runs from 0 to " +
                         format_number(samples.back().time_s) + " s, first step " +
                         format_number(sample_period_s()) + " s)");
  replay.row = static_cast<size_t>(after - samples.begin());
}

PlantSample TracePlant::do_sample(PlantState& state, const Plan&) const {
  const size_t row = static_cast<ReplayState&>(state).row;
  const size_t width = trace_.extra_columns.size();
  return {trace_.samples[row],
          std::vector<double>(trace_.extra_values.begin() + row * width,
                              trace_.extra_values.begin() + (row + 1) * width)};
}

}  // namespace handover
