#pragma once
// libbarrett behind a wall. libbarrett 3's headers compile only as C++14 (they use dynamic
// exception specifications, removed in C++17) while the project is C++20, so only
// barrett_arm.cpp includes them, compiled as C++14; this header is valid in both.
// Joint vectors are std::array<double, 4> (q1..q4, rad; rad/s; N·m).
#include <array>
#include <memory>
#include <string>

namespace handover {

class BarrettArm {
 public:
  using Joints = std::array<double, 4>;

  // Run by libbarrett's execution manager once a control period, in its real-time thread.
  class Controller {
   public:
    virtual ~Controller() = default;
    // Tick `index` (0 at start()): the WAM's joint angles and rates in, joint torques out.
    virtual void tick(long index, const Joints& angles, const Joints& rates,
                      Joints& torques) noexcept = 0;
  };

  // Opens the bus (libbarrett's ProductManager file; empty: its default), waits for a 4-DOF
  // WAM (the zeroing prompt) and for Shift-activate, and initialises the BarrettHand if `hand`.
  // Throws std::runtime_error when the WAM or the hand is missing.
  BarrettArm(const std::string& product_manager_config, double control_period_s, bool hand);
  ~BarrettArm();
  BarrettArm(const BarrettArm&) = delete;
  BarrettArm& operator=(const BarrettArm&) = delete;

  // libbarrett's joint trajectory to `angles`, gravity-compensated by libbarrett; blocks.
  void move_to(const Joints& angles, double velocity_rad_per_s, double acceleration_rad_per_s2);
  // From the next tick the controller's torques drive the arm; libbarrett's gravity
  // compensation is off (the controller's torques include gravity).
  void start(Controller& controller);
  // Back to libbarrett: gravity compensation on, holding the current joint angles.
  void hold();
  // The safety module is in active mode (not E-stopped, not Shift-idled).
  bool active() const;
  bool has_hand() const;
  void close_hand();  // all three fingers; returns at once
  void open_hand();

 private:
  struct Parts;
  std::unique_ptr<Parts> parts_;
};

}  // namespace handover
