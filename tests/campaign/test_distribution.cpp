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
