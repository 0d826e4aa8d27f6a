#pragma once
// White noise on WAM2's endpoint readings, as every simulated plant adds it.

namespace handover {

struct EncoderNoise {
  double position_sigma_m = 0.001;
  double velocity_sigma_m_per_s = 0.01;
};

}  // namespace handover
