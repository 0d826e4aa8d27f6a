#pragma once
// The columns a plant that knows WAM2's true endpoint state records beside its observations:
// position and velocity of WAM2's hand without encoder offset, quantisation or noise, for the
// estimator's consistency (NEES) against the truth.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace handover {

inline const std::vector<std::string>& true_state_columns() {
  static const std::vector<std::string> names = {"true_x",  "true_y",  "true_z",
                                                 "true_vx", "true_vy", "true_vz"};
  return names;
}

// Appends the values of true_state_columns(), in order.
inline void append_true_state(const Eigen::Vector3d& position_m,
                              const Eigen::Vector3d& velocity_m_per_s,
                              std::vector<double>& extras) {
  extras.insert(extras.end(), position_m.data(), position_m.data() + 3);
  extras.insert(extras.end(), velocity_m_per_s.data(), velocity_m_per_s.data() + 3);
}

}  // namespace handover
