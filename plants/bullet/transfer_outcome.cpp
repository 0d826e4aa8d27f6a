#include "plants/bullet/transfer_outcome.hpp"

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

TransferOutcome transfer_outcome(const Trace& trace, const Task& task, double gravity_m_per_s2) {
  double release_s = -1.0;
  for (const CommandWindow& window : task.commands)
    if (window.command == HandCommand::WAM2_OPEN) release_s = window.start_s;
  if (release_s < 0.0 || trace.samples.empty())
    throw std::invalid_argument("transfer outcome: needs a trace and a task with WAM2-OPEN");
  size_t last = 0;  // the last row before WAM2 is told to let go
  bool ever_both = false;
  for (size_t i = 0; i < trace.samples.size() && trace.samples[i].time_s < release_s; ++i) {
    last = i;
    ever_both = ever_both || trace.samples[i].mode == GraspMode::both;
  }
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
