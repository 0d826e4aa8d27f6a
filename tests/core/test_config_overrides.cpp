#include <gtest/gtest.h>

#include "core/config.hpp"
#include "core/config_overrides.hpp"
#include "support/input_error.hpp"

namespace handover {
namespace {

using testing::input_error_message;

const std::string kText =
    "mass_kg: 2.5\nname: x\ngains: [1, 2, 3]\nnoise: {a: 0.5, b: 4}\nlast: -3\n";

TEST(ConfigOverrides, SetOrScaleNumbersBeforeTheyAreRead) {
  const ConfigMap map = ConfigMap::load_text(
      override_numbers(kText, "o.yaml",
                       {{"mass_kg", 1.5, true}, {"gains", 7.25, false}, {"noise", 2.0, true}}),
      "o.yaml");
  EXPECT_DOUBLE_EQ(map.number("mass_kg"), 3.75);
  EXPECT_EQ(map.vector3("gains"), Eigen::Vector3d(7.25, 7.25, 7.25));  // every element of a list
  EXPECT_DOUBLE_EQ(map.map("noise").number("a"), 1.0);                 // every number of a mapping
  EXPECT_DOUBLE_EQ(map.map("noise").number("b"), 8.0);
  EXPECT_EQ(map.text("name"), "x");
  EXPECT_EQ(map.number("last"), -3.0);
  // Exact, not rounded through a short decimal; and the lines stay where they were.
  const std::string changed = override_numbers(kText, "o.yaml", {{"mass_kg", 0.1 + 0.2, false}});
  EXPECT_EQ(ConfigMap::load_text(changed, "o.yaml").number("mass_kg"), 0.1 + 0.2);
  EXPECT_EQ(input_error_message([&] {
              ConfigMap::load_text(changed, "o.yaml").number("last", {0.0, 1.0});
            }),
            "o.yaml:5: field 'last': value -3 outside the allowed range [0, 1]");
}

TEST(ConfigOverrides, AFieldWithoutNumbersIsAnErrorListingTheNumbers) {
  EXPECT_EQ(number_fields(kText, "o.yaml"),
            (std::vector<std::string>{"mass_kg", "gains", "noise.a", "noise.b", "last"}));
  for (const std::string field : {"name", "massy_kg", "noise.c", "mass_kg.x"})
    EXPECT_EQ(input_error_message([&] {
                override_numbers(kText, "o.yaml", {{field, 1.0, true}});
              }),
              "o.yaml: field '" + field +
                  "': no number here to scale; the numbers of this file: "
                  "mass_kg, gains, noise.a, noise.b, last");
}

}  // namespace
}  // namespace handover
