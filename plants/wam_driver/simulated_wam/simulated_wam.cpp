#include "plants/wam_driver/simulated_wam/simulated_wam.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace handover {
namespace {

constexpr double kTimeTolerance_s = 1e-9;

std::atomic<SimulatedWam*> bus{nullptr};
std::atomic<double> clock{0.0};

bool is_wam2_hand(HandCommand command) {
  return command == HandCommand::WAM2_CLOSE || command == HandCommand::WAM2_OPEN;
}

}  // namespace

SimulatedWam::SimulatedWam(SimulatedWamConfig config)
    : config_(std::move(config)),
      plant_(config_.world),
      wam2_(config_.world.wam2),
      world_task_(TaskConfig::load(config_.task_file).task(config_.scenario)) {
  std::vector<CommandWindow>& commands = world_task_.plan.commands;
  std::copy_if(commands.begin(), commands.end(), std::back_inserter(wam2_windows_),
               [](const CommandWindow& w) { return is_wam2_hand(w.command); });
  std::erase_if(commands, [](const CommandWindow& w) { return is_wam2_hand(w.command); });
  // The rest pose: a trial's reading at t = 0, before anything drives the arm.
  plant_.start_driven(world_task_, {config_.object_mass_kg, config_.seed, config_.trial}, *this);
  hold_target_ = angles_;
  if (SimulatedWam* expected = nullptr; !bus.compare_exchange_strong(expected, this))
    throw std::logic_error("simulated WAM: one per process (one bus)");
}

SimulatedWam::~SimulatedWam() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  started_.notify_all();
  if (thread_.joinable()) thread_.join();
  bus = nullptr;
}

SimulatedWam* SimulatedWam::on_bus() { return bus.load(); }

double SimulatedWam::clock_s() { return clock.load(std::memory_order_relaxed); }

void SimulatedWam::attach(barrett::systems::Wam<4>& wam) {
  const std::lock_guard lock(mutex_);
  wam4_ = &wam;
}

void SimulatedWam::start_execution(double period_s) {
  const std::lock_guard lock(mutex_);
  if (thread_.joinable()) return;
  period_s_ = period_s;
  thread_ = std::thread([this] { run(); });
}

barrett::SafetyModule::SafetyMode SimulatedWam::safety_mode() const {
  const std::lock_guard lock(mutex_);
  return safety_;
}

void SimulatedWam::track(TorqueOutput& reference) {
  const std::lock_guard lock(mutex_);
  reference_ = &reference;
  holding_ = false;
  // The world's t = 0 tick runs the reference at once, here.
  if (!running_) {
    running_ = true;
    world_ = plant_.start_driven(world_task_, {config_.object_mass_kg, config_.seed, config_.trial},
                                 *this);
    started_.notify_all();
  }
}

void SimulatedWam::release(const barrett::systems::System& system) {
  const std::lock_guard lock(mutex_);
  if (reference_ && reference_->parentSystem() == &system) reference_ = nullptr;
}

void SimulatedWam::gravity_compensate(bool on) {
  const std::lock_guard lock(mutex_);
  gravity_ = on;
}

bool SimulatedWam::gravity_compensated() const {
  const std::lock_guard lock(mutex_);
  return gravity_;
}

void SimulatedWam::move_to(const JointVector& destination) {
  const std::lock_guard lock(mutex_);
  if (!world_ && (destination - angles_).cwiseAbs().maxCoeff() > config_.rest_tolerance_rad)
    throw std::runtime_error(
        "simulated WAM: moveTo before the world starts must name the rest pose (the task's "
        "first WAM2 set point); it is " +
        std::to_string((destination - angles_).cwiseAbs().maxCoeff()) + " rad away");
  log_.held = log_.held || world_ != nullptr;
  reference_ = nullptr;  // libbarrett's joint trajectory replaces the tracked signal
  holding_ = true;
  hold_target_ = destination;
}

void SimulatedWam::idle() {
  const std::lock_guard lock(mutex_);
  reference_ = nullptr;
  holding_ = false;
}

void SimulatedWam::hand(HandCommand command) {
  const std::lock_guard lock(mutex_);
  const double now = world_ ? world_->time_s : 0.0;
  log_.hand_commands.emplace_back(command, now);
  // As long as the task's window for this command (the hand's grasp takes its time in it).
  const auto window = std::find_if(wam2_windows_.begin(), wam2_windows_.end(),
                                   [&](const CommandWindow& w) { return w.command == command; });
  const double duration_s = window != wam2_windows_.end() ? window->duration_s : 1.0;
  if (window != wam2_windows_.end()) wam2_windows_.erase(window);
  std::vector<CommandWindow>& commands = world_task_.plan.commands;
  const auto at = std::upper_bound(commands.begin(), commands.end(), now,
                                   [](double t, const CommandWindow& w) { return t < w.start_s; });
  commands.insert(at, CommandWindow{command, now, duration_s});
}

JointVector SimulatedWam::joint_angles() const {
  const std::lock_guard lock(mutex_);
  return angles_;
}

JointVector SimulatedWam::joint_rates() const {
  const std::lock_guard lock(mutex_);
  return rates_;
}

JointTorques SimulatedWam::applied_torques() const {
  const std::lock_guard lock(mutex_);
  return applied_;
}

SimulatedWam::Log SimulatedWam::log() const {
  const std::lock_guard lock(mutex_);
  return log_;
}

bool SimulatedWam::dropped(double time_s) const {
  const SimulatedWamFaults& f = config_.faults;
  return time_s >= f.drop_from_s - kTimeTolerance_s &&
         time_s <
             f.drop_from_s + static_cast<double>(f.dropped_ticks) * period_s_ - kTimeTolerance_s;
}

JointTorques SimulatedWam::controller_torques(double time_s, const JointVector& angles_rad,
                                              const JointVector& rates_rad_per_s) {
  if (reference_) {
    if (dropped(time_s)) {
      ++log_.dropped_ticks;
      return applied_;  // the pucks keep the last torques
    }
    wam4_->publish(angles_rad, rates_rad_per_s);
    if (barrett::systems::System* system = reference_->parentSystem())
      system->update(reference_ticks_++);
    const JointTorques reference =
        reference_->valueDefined() ? JointTorques(reference_->value()) : JointTorques::Zero();
    return gravity_ ? JointTorques(reference + wam2_.gravity_torques(angles_rad)) : reference;
  }
  if (holding_)
    return wam2_.gravity_torques(angles_rad) +
           config_.hold_stiffness_N_m_per_rad.cwiseProduct(hold_target_ - angles_rad) -
           config_.hold_damping_N_m_s_per_rad.cwiseProduct(rates_rad_per_s);
  return JointTorques::Zero();  // idle
}

JointTorques SimulatedWam::tick(double time_s, const JointVector& angles_rad,
                                const JointVector& rates_rad_per_s) {
  clock.store(time_s, std::memory_order_relaxed);
  angles_ = angles_rad;
  rates_ = rates_rad_per_s;
  if (!running_) return applied_ = JointTorques::Zero();  // the rest pose's reading
  ++log_.ticks;
  const SimulatedWamFaults& faults = config_.faults;
  if (faults.estop_at_s && time_s >= *faults.estop_at_s - kTimeTolerance_s &&
      safety_ == barrett::SafetyModule::ACTIVE) {
    safety_ = barrett::SafetyModule::ESTOP;
    log_.safety_fault_s = time_s;
  }
  if (safety_ != barrett::SafetyModule::ACTIVE) return applied_ = JointTorques::Zero();
  JointTorques torques = controller_torques(time_s, angles_rad, rates_rad_per_s);
  if (faults.safety_torque_limit_N_m &&
      (torques.cwiseAbs().array() > faults.safety_torque_limit_N_m->array()).any()) {
    safety_ = barrett::SafetyModule::IDLE;  // a torque fault
    log_.safety_fault_s = time_s;
    return applied_ = JointTorques::Zero();
  }
  if (faults.puck_torque_limit_N_m) {
    const JointTorques clipped =
        torques.cwiseMax(-*faults.puck_torque_limit_N_m).cwiseMin(*faults.puck_torque_limit_N_m);
    if (clipped != torques) ++log_.clipped_ticks;
    torques = clipped;
  }
  return applied_ = torques;
}

void SimulatedWam::run() {
  std::unique_lock lock(mutex_);
  started_.wait(lock, [this] { return stop_ || running_; });
  auto wall_start = std::chrono::steady_clock::now();
  const SimulatedWamFaults& faults = config_.faults;
  for (long k = 1; !stop_; ++k) {
    const double t = static_cast<double>(k) * period_s_;  // never accumulated
    plant_.step(*world_, world_task_.plan, t);
    if (t >= faults.stall_at_s - kTimeTolerance_s && t < faults.stall_at_s + period_s_) {
      const auto stall = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(faults.stall_wall_s));
      started_.wait_for(lock, stall, [this] { return stop_; });
      wall_start += stall;  // then on at the set pace, not catching up
    }
    // The bus is free between ticks; stopping wakes the wait.
    started_.wait_until(
        lock,
        wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                         std::chrono::duration<double>(t / config_.real_time_factor)),
        [this] { return stop_; });
  }
}

}  // namespace handover
