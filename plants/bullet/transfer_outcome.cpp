#include "plants/bullet/transfer_outcome.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace handover {
namespace {

std::string format(const char* pattern, double a, double b) {
  char text[200];
  std::snprintf(text, sizeof text, pattern, a, b);
  return text;
}

}  // namespace

TransferOutcome transfer_outcome(const Trace& trace, double gravity_m_per_s2) {
  const auto release =
      std::find_if(trace.samples.begin(), trace.samples.end(),
                   [](const TraceSample& s) { return s.command == HandCommand::WAM2_OPEN; });
  if (release == trace.samples.begin() || release == trace.samples.end())
    throw std::invalid_argument(
        "transfer outcome: the trace has no WAM2-OPEN after its first sample");
  const size_t last = static_cast<size_t>(release - trace.samples.begin()) - 1;  // before it
  const bool ever_both = std::any_of(trace.samples.begin(), release, [](const TraceSample& s) {
    return s.mode == GraspMode::both;
  });
  TransferOutcome outcome;
  const GraspMode mode = trace.samples[last].mode.value_or(GraspMode::empty);
  const auto column = [&](const std::string& name) {
    const int index = trace.extra_column(name);
    if (index < 0)
      throw std::invalid_argument("transfer outcome: the trace has no " + name + " column");
    return trace.extra(last, index);
  };
  if (mode == GraspMode::WAM2) {
    outcome.transferred = true;
    return outcome;
  }
  if (!ever_both) {
    outcome.failure = "missed";
    outcome.cause = format(
        "WAM2's hand never closed on the object: its encoders' initialisation "
        "error puts the hand %.1f cm from where it believes (%.0f N on the pads)",
        100.0 * column("wam2_encoder_error_m"), column("wam2_normal_force_N"));
  } else if (mode == GraspMode::both) {
    outcome.failure = "stuck";
    outcome.cause =
        column("wam1_stuck_closed") > 0.5
            ? "WAM1's finger actuator did not open on WAM1-OPEN"
            : format("WAM1's pads still press on the object (%.0f N) with WAM2's (%.0f N)",
                     column("wam1_normal_force_N"), column("wam2_normal_force_N"));
  } else {
    outcome.failure = "slipped";
    const double hold = column("wam2_friction") * column("wam2_grip_force_N");
    const double need = 0.5 * column("object_mass_kg") * gravity_m_per_s2;
    outcome.cause = format(hold < need ? "WAM2's grip cannot carry the object alone: mu F = %.1f N "
                                         "< m g / 2 = %.1f N"
                                       : "the object slid out of WAM2's hand although mu F = "
                                         "%.1f N >= m g / 2 = %.1f N (a grasp off its centre)",
                           hold, need);
  }
  return outcome;
}

}  // namespace handover
