#include "plants/bullet/transfer_outcome.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace handover {
namespace {

template <typename... Values>
std::string format(const char* pattern, Values... values) {
  char text[240];
  std::snprintf(text, sizeof text, pattern, values...);
  return text;
}

// The Bullet plant's extra columns, by name, at any row.
class Columns {
 public:
  explicit Columns(const Trace& trace) : trace_(trace) {}
  double operator()(const std::string& name, size_t row) const {
    const int index = trace_.extra_column(name);
    if (index < 0)
      throw std::invalid_argument("transfer outcome: the trace has no " + name + " column");
    return trace_.extra(row, index);
  }
  Eigen::Vector3d vector(const std::string& prefix, const std::string& suffix, size_t row) const {
    return {(*this)(prefix + "x" + suffix, row), (*this)(prefix + "y" + suffix, row),
            (*this)(prefix + "z" + suffix, row)};
  }

 private:
  const Trace& trace_;
};

size_t first_row_of(const Trace& trace, HandCommand command) {
  const auto row = std::find_if(trace.samples.begin(), trace.samples.end(),
                                [&](const TraceSample& s) { return s.command == command; });
  if (row == trace.samples.begin() || row == trace.samples.end())
    throw std::invalid_argument("transfer outcome: the trace has no " +
                                std::string(to_string(command)) + " after its first sample");
  return static_cast<size_t>(row - trace.samples.begin());
}

// WAM2 never carried the object: either it had left WAM1's hand before WAM2 closed, or WAM2's
// hand closed beside it.
TransferOutcome never_grasped(const Trace& trace, const Columns& column, double threshold_N,
                              double half_weight_N) {
  const size_t close = first_row_of(trace, HandCommand::WAM2_CLOSE);
  if (column("wam1_normal_force_N", close) < threshold_N) {
    size_t lost = close;
    while (lost > 0 && column("wam1_normal_force_N", lost - 1) < threshold_N) --lost;
    const double hold = column("wam1_friction", close) * column("wam1_grip_force_N", close);
    return {
        false, "dropped",
        format("the object left WAM1's hand at %.1f s, before WAM2 closed (WAM1's mu F = "
               "%.1f N %s m g / 2 = %.1f N)",
               trace.samples[lost].time_s, hold, hold < half_weight_N ? "<" : ">=", half_weight_N)};
  }
  size_t shut = close;  // the window's last row: the hand has closed by then
  while (shut + 1 < trace.samples.size() &&
         trace.samples[shut + 1].command == HandCommand::WAM2_CLOSE)
    ++shut;
  const double miss =
      (column.vector("object_", "_m", shut) - column.vector("true_", "", shut)).norm();
  return {false, "missed",
          format("WAM2's hand closed %.1f cm from the object's centre, which WAM1 still held "
                 "(WAM2's encoders put its hand %.1f cm from where it believes)",
                 100.0 * miss, 100.0 * column("wam2_encoder_error_m", shut))};
}

}  // namespace

TransferOutcome transfer_outcome(const Trace& trace, double gravity_m_per_s2,
                                 double normal_force_threshold_N) {
  if (trace.samples.size() < 2)
    throw std::invalid_argument("transfer outcome: the trace has fewer than two samples");
  // Every executive branch: the script's or a late delivery's WAM2-OPEN, an abort's WAM2-OPEN
  // where WAM2 stands, or none (WAM2 backed away believing its hand empty, or never decided):
  // then the verdict is taken at the end of the run.
  const auto opens =
      std::find_if(trace.samples.begin() + 1, trace.samples.end(),
                   [](const TraceSample& s) { return s.command == HandCommand::WAM2_OPEN; });
  const size_t release = opens == trace.samples.end()
                             ? trace.samples.size()
                             : static_cast<size_t>(opens - trace.samples.begin());
  const size_t last = release - 1;  // the row before WAM2 is told to let go (or the last row)
  const bool ever_both =
      std::any_of(trace.samples.begin(), trace.samples.begin() + static_cast<long>(release),
                  [](const TraceSample& s) { return s.mode == GraspMode::both; });
  const Columns column(trace);
  const double half_weight = 0.5 * column("object_mass_kg", last) * gravity_m_per_s2;
  const GraspMode mode = trace.samples[last].mode.value_or(GraspMode::empty);
  if (mode == GraspMode::WAM2) return {true, "", ""};
  if (!ever_both) return never_grasped(trace, column, normal_force_threshold_N, half_weight);
  // WAM1 still holds it: with WAM2's hand, or alone once the pull-away drew it out of WAM2's.
  if (mode == GraspMode::both || column("wam1_normal_force_N", last) > normal_force_threshold_N) {
    const bool actuator = column("wam1_stuck_closed", last) > 0.5;
    const std::string why = actuator ? "WAM1's finger actuator did not open on WAM1-OPEN"
                                     : format("WAM1's pads still press on the object (%.0f N)",
                                              column("wam1_normal_force_N", last));
    if (mode != GraspMode::both)
      return {false, "stuck",
              "WAM1 kept the object: " + why + "; the pull-away drew it out of WAM2's hand"};
    return {false, "stuck",
            actuator ? why
                     : why + format(" with WAM2's (%.0f N)", column("wam2_normal_force_N", last))};
  }
  const double hold = column("wam2_friction", last) * column("wam2_grip_force_N", last);
  return {false, "slipped",
          format(hold < half_weight ? "WAM2's grip cannot carry the object alone: mu F = %.1f N "
                                      "< m g / 2 = %.1f N"
                                    : "the object slid out of WAM2's hand although mu F = "
                                      "%.1f N >= m g / 2 = %.1f N (a grasp off its centre)",
                 hold, half_weight)};
}

}  // namespace handover
