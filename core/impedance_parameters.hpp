#pragma once
// The impedance-controlled endpoint of both arms as eqs. 4-6 of the paper see it: effective
// masses, per-axis stiffness and damping, gravity. Shared by the endpoint plant (the truth) and
// the PHA model (the estimator's belief), which may be given different values.
#include <Eigen/Core>

#include "core/config_schema.hpp"

namespace handover {

struct ImpedanceParameters {
  double wam1_mass_kg = 3.0;  // m1, effective endpoint mass
  double wam2_mass_kg = 3.0;  // m2
  Eigen::Vector3d wam1_stiffness_N_per_m = Eigen::Vector3d::Constant(500.0);  // K_P1
  Eigen::Vector3d wam2_stiffness_N_per_m = Eigen::Vector3d::Constant(500.0);  // K_P2
  Eigen::Vector3d wam1_damping_N_s_per_m = Eigen::Vector3d::Constant(50.0);   // K_D1
  Eigen::Vector3d wam2_damping_N_s_per_m = Eigen::Vector3d::Constant(50.0);   // K_D2
  double gravity_m_per_s2 = 9.81;
};

// The keys above, all required and positive.
const ConfigSchema<ImpedanceParameters>& impedance_parameters_schema();

}  // namespace handover
