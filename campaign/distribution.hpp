#pragma once
// A campaign parameter's distribution, read from YAML:
//   2.05                                  a constant
//   {uniform: [0.55, 2.05]}               uniform on the interval
//   {normal: [mean, sigma]}               Gaussian
//   {choice: [0.55, 1.175, 2.05]}         one of the values, equally likely
//   {probability: 0.2, value: <any of the above>}   that value with this probability, else nominal
// with an optional `nominal:` (the fault-free value that shrinking moves toward).
#include <optional>
#include <vector>

#include "core/config.hpp"
#include "core/random.hpp"

namespace handover {

class Distribution {
 public:
  // `key` of `map` holds the distribution; `fallback_nominal` applies when none is given.
  static Distribution read(const ConfigMap& map, const std::string& key,
                           std::optional<double> fallback_nominal, Range range);

  double draw(RandomStream& stream) const;
  std::optional<double> nominal() const { return nominal_; }
  // The interval draws fall in (for shrinking's bounds).
  double lower() const;
  double upper() const;

 private:
  enum class Kind { constant, uniform, normal, choice };
  Kind kind_ = Kind::constant;
  std::vector<double> values_;  // constant: {v}; uniform: {a, b}; normal: {μ, σ}; choice: all
  std::optional<double> probability_;
  std::optional<double> nominal_;
  Range range_;
};

}  // namespace handover
