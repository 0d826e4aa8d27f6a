#include "core/random.hpp"

#include <cmath>
#include <numbers>

namespace handover {

uint64_t mix_seed(uint64_t value) {
  value += 0x9e3779b97f4a7c15ULL;
  value = (value ^ (value >> 30)) * 0xbf58476d1ce4e5b9ULL;
  value = (value ^ (value >> 27)) * 0x94d049bb133111ebULL;
  return value ^ (value >> 31);
}

RandomStream::RandomStream(uint64_t seed, uint64_t trial, RandomPurpose purpose)
    : engine_(mix_seed(mix_seed(mix_seed(seed) ^ trial) ^ static_cast<uint64_t>(purpose))) {}

double RandomStream::unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

double RandomStream::uniform(double low, double high) { return low + (high - low) * unit(); }

double RandomStream::normal(double mean, double sigma) {
  const double u1 = 1.0 - unit();  // in (0, 1], so the log is finite
  const double u2 = unit();
  return mean + sigma * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace handover
