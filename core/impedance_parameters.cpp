#include "core/impedance_parameters.hpp"

namespace handover {

const ConfigSchema<ImpedanceParameters>& impedance_parameters_schema() {
  using P = ImpedanceParameters;
  static const ConfigSchema<P> schema{
      field("wam1_mass_kg", &P::wam1_mass_kg, kPositive),
      field("wam2_mass_kg", &P::wam2_mass_kg, kPositive),
      field("wam1_stiffness_N_per_m", &P::wam1_stiffness_N_per_m, kPositive),
      field("wam2_stiffness_N_per_m", &P::wam2_stiffness_N_per_m, kPositive),
      field("wam1_damping_N_s_per_m", &P::wam1_damping_N_s_per_m, kPositive),
      field("wam2_damping_N_s_per_m", &P::wam2_damping_N_s_per_m, kPositive),
      field("gravity_m_per_s2", &P::gravity_m_per_s2, kPositive),
  };
  return schema;
}

}  // namespace handover
