#pragma once
// White noise on WAM2's endpoint readings, as every simulated plant adds it.
#include "core/config_schema.hpp"

namespace handover {

struct EncoderNoise {
  double position_sigma_m = 0.001;
  double velocity_sigma_m_per_s = 0.01;
};
const ConfigSchema<EncoderNoise>& encoder_noise_schema();

}  // namespace handover
