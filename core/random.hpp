#pragma once
// Random streams per (seed, trial, purpose): a trial's draws never depend on which other trials
// ran, in which order or on how many threads, and one purpose's draws (say, encoder noise)
// never shift another's (say, the gravity-compensation bias).
#include <cstdint>
#include <random>

namespace handover {

// Purposes used across the project; each gets its own independent stream.
enum class RandomPurpose : uint64_t {
  plant_parameters = 1,
  sensor_noise = 2,
  command_timing = 3,
  campaign_parameters = 4,
  falsification = 5,
  rare_event = 6,
};

class RandomStream {
 public:
  RandomStream(uint64_t seed, uint64_t trial, RandomPurpose purpose);

  double uniform(double low, double high);
  double normal(double mean, double sigma);  // Box-Muller: the same numbers on every platform
  std::mt19937_64& engine() { return engine_; }

 private:
  double unit();  // uniform in [0, 1) with 53 random bits
  std::mt19937_64 engine_;
};

// SplitMix64 finaliser: decorrelates nearby seeds.
uint64_t mix_seed(uint64_t value);

}  // namespace handover
