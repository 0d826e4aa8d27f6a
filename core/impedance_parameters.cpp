#include "core/impedance_parameters.hpp"

namespace handover {

ImpedanceParameters read_impedance_parameters(const ConfigMap& map) {
  ImpedanceParameters p;
  p.wam1_mass_kg = map.number("wam1_mass_kg", kPositive);
  p.wam2_mass_kg = map.number("wam2_mass_kg", kPositive);
  p.wam1_stiffness_N_per_m = map.vector3("wam1_stiffness_N_per_m", kPositive);
  p.wam2_stiffness_N_per_m = map.vector3("wam2_stiffness_N_per_m", kPositive);
  p.wam1_damping_N_s_per_m = map.vector3("wam1_damping_N_s_per_m", kPositive);
  p.wam2_damping_N_s_per_m = map.vector3("wam2_damping_N_s_per_m", kPositive);
  p.gravity_m_per_s2 = map.number("gravity_m_per_s2", kPositive);
  return p;
}

}  // namespace handover
