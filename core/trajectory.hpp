#pragma once
// Time-parameterised set-point trajectories: waypoints joined by quintic segments with zero
// velocity and acceleration at every waypoint (paper Sec. 3.2), sampled at any time.
#include <Eigen/Core>
#include <vector>

namespace handover {

struct Waypoint {
  double time_s = 0.0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  double q3_rad = 0.0;  // the elbow twist the arm plants also hold (paper Sec. 3.1)
};

struct SetPoint {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_m_per_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_m_per_s2 = Eigen::Vector3d::Zero();
  double q3_rad = 0.0;
  double q3_rate_rad_per_s = 0.0;
};

class Trajectory {
 public:
  // Waypoints in strictly increasing time; at least one. Before the first and after the last
  // the set point holds still.
  explicit Trajectory(std::vector<Waypoint> waypoints);

  SetPoint sample(double time_s) const;
  // Waypoint times: where the set point's higher derivatives are not smooth, so integrators stop.
  std::vector<double> knot_times() const;
  const std::vector<Waypoint>& waypoints() const { return waypoints_; }

  // The same plan up to `time_s`, then holding still where it is at that time: what a task
  // executive does before it plans anew.
  Trajectory held_from(double time_s) const;
  // This plan followed by `more` (times after the last waypoint's).
  Trajectory followed_by(const std::vector<Waypoint>& more) const;

 private:
  std::vector<Waypoint> waypoints_;
};

}  // namespace handover
