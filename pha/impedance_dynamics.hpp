#pragma once
// Eqs. 4-6 of the paper (x_d1 in eq. 6, docs/model.md erratum) as linear dynamics per mode, shared
// by the impedance PHA model and its calibration.
#include <vector>

#include "core/impedance_parameters.hpp"
#include "pha/model.hpp"

namespace handover {

// Modes empty, WAM2, both; state [x, y, z, vx, vy, vz], inputs [x_d1, x_d2]; plus a constant
// force on WAM2's endpoint (the gravity-compensation error a calibration finds; zero in the
// paper's model).
std::vector<ModeDynamics> impedance_mode_dynamics(const ImpedanceParameters& parameters,
                                                  double object_mass_kg,
                                                  const Eigen::Vector3d& bias_force_N);

}  // namespace handover
