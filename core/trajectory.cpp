#include "core/trajectory.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace handover {

Trajectory::Trajectory(std::vector<Waypoint> waypoints) : waypoints_(std::move(waypoints)) {
  if (waypoints_.empty()) throw std::invalid_argument("a trajectory needs at least one waypoint");
  for (size_t i = 1; i < waypoints_.size(); ++i)
    if (!(waypoints_[i].time_s > waypoints_[i - 1].time_s))
      throw std::invalid_argument("waypoint times must increase strictly (waypoint " +
                                  std::to_string(i) + ")");
}

SetPoint Trajectory::sample(double time_s) const {
  SetPoint point;
  if (time_s <= waypoints_.front().time_s || waypoints_.size() == 1) {
    point.position_m = waypoints_.front().position_m;
    point.q3_rad = waypoints_.front().q3_rad;
    return point;
  }
  if (time_s >= waypoints_.back().time_s) {
    point.position_m = waypoints_.back().position_m;
    point.q3_rad = waypoints_.back().q3_rad;
    return point;
  }
  auto next = std::upper_bound(waypoints_.begin(), waypoints_.end(), time_s,
                               [](double t, const Waypoint& w) { return t < w.time_s; });
  const Waypoint& b = *next;
  const Waypoint& a = *(next - 1);
  const double duration = b.time_s - a.time_s;
  const double tau = (time_s - a.time_s) / duration;
  // s(τ) = 10τ³ − 15τ⁴ + 6τ⁵: s(0)=0, s(1)=1, s' and s'' vanish at both ends, s monotone.
  const double tau2 = tau * tau, tau3 = tau2 * tau;
  const double s = tau3 * (10.0 - 15.0 * tau + 6.0 * tau2);
  const double ds = 30.0 * tau2 * (1.0 - 2.0 * tau + tau2) / duration;
  const double dds = 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * tau2) / (duration * duration);
  const Eigen::Vector3d delta = b.position_m - a.position_m;
  point.position_m = a.position_m + s * delta;
  point.velocity_m_per_s = ds * delta;
  point.acceleration_m_per_s2 = dds * delta;
  point.q3_rad = a.q3_rad + s * (b.q3_rad - a.q3_rad);
  point.q3_rate_rad_per_s = ds * (b.q3_rad - a.q3_rad);
  return point;
}

Trajectory Trajectory::held_from(double time_s) const {
  std::vector<Waypoint> kept;
  for (const Waypoint& w : waypoints_)
    if (w.time_s < time_s) kept.push_back(w);
  const SetPoint here = sample(time_s);
  kept.push_back({time_s, here.position_m, here.q3_rad});
  return Trajectory(std::move(kept));
}

Trajectory Trajectory::followed_by(const std::vector<Waypoint>& more) const {
  std::vector<Waypoint> all = waypoints_;
  all.insert(all.end(), more.begin(), more.end());
  return Trajectory(std::move(all));
}

std::vector<double> Trajectory::knot_times() const {
  std::vector<double> times;
  for (const Waypoint& w : waypoints_) times.push_back(w.time_s);
  return times;
}

}  // namespace handover
