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
  // The parts of a draw, for a search that steers them (campaign/rare_event.hpp): the gate of
  // `probability:` (the value with this probability, else the nominal), and the draw itself, a
  // continuous one (uniform, normal) or one of choices() values.
  std::optional<double> gate_probability() const { return probability_; }
  bool continuous() const { return kind_ == Kind::uniform || kind_ == Kind::normal; }
  size_t choices() const { return kind_ == Kind::choice ? values_.size() : 0; }
  // The value draw() gives when the gate let the draw through (`drawn`; no gate always does)
  // and the draw is `input`: for a uniform a standard normal z through u = Φ(z), for a normal z
  // itself, for a choice the index of the value; a constant ignores it. With the gate open with
  // gate_probability() and a standard normal z (a uniformly chosen index), it has draw()'s
  // distribution.
  double value_at(bool drawn, double input) const;
  std::optional<double> nominal() const { return nominal_; }
  // The interval draws fall in (for shrinking's bounds).
  double lower() const;
  double upper() const;

 private:
  enum class Kind { constant, uniform, normal, choice };
  double value(double gate, double u, double g) const;  // gate, u in [0, 1); g standard normal

  Kind kind_ = Kind::constant;
  std::vector<double> values_;  // constant: {v}; uniform: {a, b}; normal: {μ, σ}; choice: all
  std::optional<double> probability_;
  std::optional<double> nominal_;
  Range range_;
};

}  // namespace handover
