#include "plants/wam_driver/wam_recording.hpp"

#include <algorithm>

namespace handover {
namespace {

constexpr double kTimeTolerance_s = 1e-9;

}  // namespace

std::vector<std::string> wam2_reading_columns() {
  return {"q2_1", "q2_2", "q2_3", "q2_4", "tau2_1", "tau2_2", "tau2_3", "tau2_4"};
}

PlantSample wam2_sample(const ArmModel& wam2, const Task& task, const WamReading& reading) {
  PlantSample out;
  TraceSample& sample = out.sample;
  const double t = reading.time_s;
  sample.time_s = t;
  sample.position_m = wam2.tool_position_m(reading.joint_angles_rad);
  sample.velocity_m_per_s =
      wam2.position_jacobian(reading.joint_angles_rad) * reading.joint_rates_rad_per_s;
  sample.setpoint1_m = task.wam1.sample(t).position_m;
  sample.setpoint2_m = task.wam2.sample(t).position_m;
  sample.command = task.command_at(t);
  out.extras.reserve(2 * kArmJointCount);
  for (int j = 0; j < kArmJointCount; ++j) out.extras.push_back(reading.joint_angles_rad(j));
  for (int j = 0; j < kArmJointCount; ++j) out.extras.push_back(reading.torques_N_m(j));
  return out;
}

std::vector<HandCommand> wam2_hand_commands_due(const Task& task, double from_s, double to_s) {
  std::vector<HandCommand> due;
  for (const CommandWindow& window : task.commands)
    if (commanded_hand(window.command) == 1 && window.start_s >= from_s - kTimeTolerance_s &&
        window.start_s < to_s - kTimeTolerance_s)
      due.push_back(window.command);
  return due;
}

WamRecorder::WamRecorder(size_t capacity) : readings_(capacity) {}

bool WamRecorder::push(const WamReading& reading) noexcept {
  const size_t at = size_.load(std::memory_order_relaxed);
  if (at == readings_.size()) {
    overflowed_.store(true, std::memory_order_release);
    return false;
  }
  readings_[at] = reading;
  size_.store(at + 1, std::memory_order_release);
  return true;
}

std::optional<WamReading> WamRecorder::latest_at(double time_s) const {
  const auto end = readings_.begin() + static_cast<std::ptrdiff_t>(size());
  const auto after = std::upper_bound(readings_.begin(), end, time_s + kTimeTolerance_s,
                                      [](double t, const WamReading& r) { return t < r.time_s; });
  if (after == readings_.begin()) return std::nullopt;
  return *(after - 1);
}

}  // namespace handover
