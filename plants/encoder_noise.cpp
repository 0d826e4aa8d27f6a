#include "plants/encoder_noise.hpp"

namespace handover {

const ConfigSchema<EncoderNoise>& encoder_noise_schema() {
  static const ConfigSchema<EncoderNoise> schema{
      field("position_sigma_m", &EncoderNoise::position_sigma_m, kNonNegative),
      field("velocity_sigma_m_per_s", &EncoderNoise::velocity_sigma_m_per_s, kNonNegative),
  };
  return schema;
}

}  // namespace handover
