#include <gtest/gtest.h>

#include "campaign/distribution.hpp"

namespace handover {
namespace {

Distribution read(const std::string& yaml, std::optional<double> nominal = std::nullopt) {
  return Distribution::read(ConfigMap::load_text("p: " + yaml + "\n", "d.yaml"), "p", nominal,
                            {-10, 10});
}

TEST(Distribution, DrawsFollowTheirKind) {
  RandomStream stream(3, 0, RandomPurpose::campaign_parameters);
  const Distribution constant = read("2.5"), uniform = read("{uniform: [1, 2]}"),
                     choice = read("{choice: [0.5, 1.5]}");
  int halves = 0;
  for (int i = 0; i < 4000; ++i) {
    EXPECT_EQ(constant.draw(stream), 2.5);
    const double u = uniform.draw(stream);
    EXPECT_GE(u, 1.0);
    EXPECT_LT(u, 2.0);
    const double c = choice.draw(stream);
    EXPECT_TRUE(c == 0.5 || c == 1.5);
    halves += c == 0.5;
  }
  EXPECT_NEAR(halves / 4000.0, 0.5, 0.04);  // 5 standard errors
}

// value_at maps a standard normal input through Φ, and a choice's index to its value.
TEST(Distribution, ValueAtIsTheQuantileOfItsStandardNormalInput) {
  const double median = 0.0, upper_quartile = 0.6744897501960817;  // Φ⁻¹(0.5), Φ⁻¹(0.75)
  EXPECT_DOUBLE_EQ(read("{uniform: [1, 3]}").value_at(true, median), 2.0);
  EXPECT_DOUBLE_EQ(read("{uniform: [1, 3]}").value_at(true, upper_quartile), 2.5);
  EXPECT_DOUBLE_EQ(read("{normal: [1, 2]}").value_at(true, upper_quartile),
                   1.0 + 2.0 * upper_quartile);
  const Distribution choice = read("{choice: [4, 5, 6, 7]}");
  EXPECT_EQ(choice.choices(), 4u);
  EXPECT_FALSE(choice.continuous());
  for (int i = 0; i < 4; ++i) EXPECT_EQ(choice.value_at(true, i), 4.0 + i);
  // The gate: the value when drawn, else the nominal.
  const Distribution fault = read("{probability: 0.25, value: {uniform: [1, 2]}, nominal: 0}");
  EXPECT_EQ(fault.gate_probability(), 0.25);
  EXPECT_TRUE(fault.continuous());
  EXPECT_EQ(fault.value_at(false, median), 0.0);
  EXPECT_EQ(fault.value_at(true, median), 1.5);
  EXPECT_FALSE(read("2.5").gate_probability() || read("2.5").continuous() ||
               read("2.5").choices() > 0);
  EXPECT_EQ(read("2.5").value_at(true, 1.0), 2.5);
}

TEST(Distribution, ProbabilityGivesTheNominalOtherwise) {
  RandomStream stream(4, 1, RandomPurpose::campaign_parameters);
  const Distribution fault = read("{probability: 0.2, value: {uniform: [1, 2]}, nominal: 0}");
  int faults = 0;
  for (int i = 0; i < 5000; ++i) {
    const double v = fault.draw(stream);
    EXPECT_TRUE(v == 0.0 || (v >= 1.0 && v < 2.0));
    faults += v != 0.0;
  }
  EXPECT_NEAR(faults / 5000.0, 0.2, 0.03);
  EXPECT_EQ(*fault.nominal(), 0.0);
  EXPECT_EQ(fault.lower(), 0.0);
  EXPECT_EQ(fault.upper(), 2.0);
}

TEST(Distribution, RejectsBadSpecifications) {
  EXPECT_THROW(read("{uniform: [2, 1]}"), InputError);
  EXPECT_THROW(read("{uniform: [1, 2], normal: [0, 1]}"), InputError);
  EXPECT_THROW(read("{probability: 0.5, value: 1}"), InputError);  // no nominal
  EXPECT_THROW(read("{uniform: [1, 20]}"), InputError);            // outside the range
  EXPECT_THROW(read("{triangle: [1, 2]}"), InputError);
}

}  // namespace
}  // namespace handover
