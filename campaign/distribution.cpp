#include "campaign/distribution.hpp"

#include <algorithm>
#include <cmath>

namespace handover {
namespace {

void check_in_range(const ConfigMap& map, const std::string& key, double value, Range range) {
  if (value < range.min || value > range.max)
    throw map.error(key, "value " + std::to_string(value) + " outside the allowed range [" +
                             std::to_string(range.min) + ", " + std::to_string(range.max) + "]");
}

}  // namespace

Distribution Distribution::read(const ConfigMap& map, const std::string& key,
                                std::optional<double> fallback_nominal, Range range) {
  Distribution d;
  d.range_ = range;
  d.nominal_ = fallback_nominal;
  if (!map.is_map(key)) {
    d.values_ = {map.number(key, range)};
    return d;
  }
  ConfigMap spec = map.map(key);
  if (spec.has("nominal")) d.nominal_ = spec.number("nominal", range);
  if (spec.has("probability")) {
    d.probability_ = spec.number("probability", kProbability);
    if (!d.nominal_)
      throw spec.error("probability", "a probability needs a nominal value for the other case");
    Distribution inner = read(spec, "value", d.nominal_, range);
    inner.probability_ = d.probability_;
    inner.nominal_ = d.nominal_;
    spec.reject_unknown_keys();
    return inner;
  }
  int kinds = 0;
  for (const char* name : {"uniform", "normal", "choice"}) kinds += spec.has(name) ? 1 : 0;
  if (kinds != 1)
    throw map.error(key,
                    "give exactly one of uniform: [a, b], normal: [mean, sigma], choice: [...]");
  if (spec.has("uniform")) {
    d.kind_ = Kind::uniform;
    d.values_ = spec.numbers("uniform", 2, range);
    if (!(d.values_[0] <= d.values_[1]))
      throw spec.error("uniform", "expected [low, high] with low <= high");
  } else if (spec.has("normal")) {
    d.kind_ = Kind::normal;
    d.values_ = spec.numbers("normal", 2);
    check_in_range(spec, "normal", d.values_[0], range);
    if (!(d.values_[1] >= 0.0)) throw spec.error("normal", "sigma must be >= 0");
  } else {
    d.kind_ = Kind::choice;
    d.values_ = spec.numbers("choice", 0, range);
    if (d.values_.empty()) throw spec.error("choice", "expected at least one value");
  }
  spec.reject_unknown_keys();
  return d;
}

double Distribution::draw(RandomStream& stream) const {
  // Every draw takes the same number of numbers from the stream, so one parameter's kind never
  // shifts another's values.
  const double gate = stream.uniform(0.0, 1.0);
  const double u = stream.uniform(0.0, 1.0);
  const double g = stream.normal(0.0, 1.0);
  return value(gate, u, g);
}

double Distribution::value_at(bool drawn, double input) const {
  if (kind_ == Kind::choice) return value(drawn ? 0.0 : 1.0, (input + 0.5) / values_.size(), 0.0);
  // Φ(z) reaches 1 for z above about 8.3 in doubles; a uniform draw never does.
  const double u = std::min(0.5 * std::erfc(-input / std::sqrt(2.0)), std::nextafter(1.0, 0.0));
  return value(drawn ? 0.0 : 1.0, u, input);
}

double Distribution::value(double gate, double u, double g) const {
  if (probability_ && gate >= *probability_) return *nominal_;
  switch (kind_) {
    case Kind::constant:
      return values_[0];
    case Kind::uniform:
      return values_[0] + u * (values_[1] - values_[0]);
    case Kind::normal:
      return std::clamp(values_[0] + values_[1] * g, range_.min, range_.max);
    case Kind::choice:
      return values_[std::min(values_.size() - 1, static_cast<size_t>(u * values_.size()))];
  }
  return values_[0];
}

double Distribution::lower() const {
  double low =
      kind_ == Kind::normal ? range_.min : *std::min_element(values_.begin(), values_.end());
  if (nominal_) low = std::min(low, *nominal_);
  return std::max(low, range_.min);
}

double Distribution::upper() const {
  double high =
      kind_ == Kind::normal ? range_.max : *std::max_element(values_.begin(), values_.end());
  if (nominal_) high = std::max(high, *nominal_);
  return std::min(high, range_.max);
}

}  // namespace handover
