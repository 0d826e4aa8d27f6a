#include "plants/wam_driver/wam_recording.hpp"

#include <algorithm>

namespace handover {
namespace {

constexpr double kTimeTolerance_s = 1e-9;

}  // namespace

std::vector<HandCommand> wam2_hand_commands_due(const Plan& plan, double from_s, double to_s) {
  std::vector<HandCommand> due;
  for (const CommandWindow& window : plan.commands)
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
  const std::optional<size_t> index = latest_index_at(time_s);
  if (!index) return std::nullopt;
  return readings_[*index];
}

std::optional<size_t> WamRecorder::latest_index_at(double time_s) const {
  const auto end = readings_.begin() + static_cast<std::ptrdiff_t>(size());
  const auto after = std::upper_bound(readings_.begin(), end, time_s + kTimeTolerance_s,
                                      [](double t, const WamReading& r) { return t < r.time_s; });
  if (after == readings_.begin()) return std::nullopt;
  return static_cast<size_t>(after - readings_.begin()) - 1;
}

}  // namespace handover
