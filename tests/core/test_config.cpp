#include <gtest/gtest.h>

#include "core/config.hpp"
#include "support/input_error.hpp"

namespace handover {
namespace {

using testing::input_error_message;

TEST(ConfigMap, ReadsValidatedValues) {
  ConfigMap map = ConfigMap::load_text("mass_kg: 2.5\nname: x\ngains: [1, 2, 3]\n", "t.yaml");
  EXPECT_EQ(map.number("mass_kg", kPositive), 2.5);
  EXPECT_EQ(map.text("name"), "x");
  EXPECT_EQ(map.vector3("gains"), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(map.number_or("absent", 4.0), 4.0);
  EXPECT_NO_THROW(map.reject_unknown_keys());
}

TEST(ConfigMap, ErrorsNameFileLineAndField) {
  ConfigMap map = ConfigMap::load_text("a: 1\nnested:\n  mass_kg: -2\n", "m.yaml");
  EXPECT_EQ(input_error_message([&] { map.map("nested").number("mass_kg", kPositive); }),
            "m.yaml:3: field 'nested.mass_kg': value -2 outside the allowed range (0, inf)");
  EXPECT_EQ(input_error_message([&] { map.number("b"); }),
            "m.yaml:1: field 'b': missing required field");
}

TEST(ConfigMap, RejectsUnknownKeysWithTheirLine) {
  ConfigMap map = ConfigMap::load_text("a: 1\ntypo_key: 2\n", "u.yaml");
  map.number("a");
  EXPECT_EQ(input_error_message([&] { map.reject_unknown_keys(); }),
            "u.yaml:2: field 'typo_key': unknown key");
}

// Issue 25, finding 5: `trails: 40` gave "field 'trials': ..." at another key's line, and never
// named `trails`.
TEST(ConfigMap, AMisspeltKeyIsNamedAtItsLine) {
  ConfigMap map = ConfigMap::load_text("name: c\nseed: 1\ntrails: 40\n", "c.yaml");
  map.text("name");
  EXPECT_EQ(input_error_message([&] {
              map.integer("trials", {1, 100});
            }),
            "c.yaml:3: field 'trials': missing required field; found the unknown key 'trails': did "
            "you mean 'trials'?");
  map.number("seed");
  map.integer_or("trials", 4, {1, 100});
  EXPECT_EQ(input_error_message([&] { map.reject_unknown_keys(); }),
            "c.yaml:3: field 'trails': unknown key; did you mean 'trials'?");
}

TEST(ConfigMap, RejectsNonNumbersAndNaN) {
  ConfigMap map = ConfigMap::load_text("a: abc\nb: .nan\nc: [1, 2]\n", "n.yaml");
  EXPECT_EQ(input_error_message([&] { map.number("a"); }),
            "n.yaml:1: field 'a': expected a number, found 'abc'");
  EXPECT_EQ(input_error_message([&] { map.number("b"); }),
            "n.yaml:2: field 'b': expected a finite number");
  EXPECT_EQ(input_error_message([&] { map.vector3("c"); }),
            "n.yaml:3: field 'c': expected a list of 3 numbers");
}

TEST(ConfigMap, MalformedYamlNamesTheLine) {
  EXPECT_EQ(input_error_message([] {
              ConfigMap::load_text("a: [1, 2\nb: 3\n", "bad.yaml");
            }).substr(0, 11),
            "bad.yaml:2:");
  EXPECT_EQ(input_error_message([] { ConfigMap::load_text("- 1\n- 2\n", "list.yaml"); }),
            "list.yaml: expected a YAML mapping at the top level");
}

// Found by fuzz_model: a list as a mapping key made keys() throw a yaml-cpp conversion error.
TEST(ConfigMap, RejectsAListOrMappingAsKey) {
  ConfigMap map = ConfigMap::load_text("a: 1\nrow: {x: 1, [0, 1]: 2}\n", "k.yaml");
  EXPECT_EQ(input_error_message([&] { map.map("row").keys(); }),
            "k.yaml:2: field 'row': expected a name as key, found a list or mapping");
  ConfigMap root = ConfigMap::load_text("a: 1\n? [0, 1]\n: 2\n", "r.yaml");
  root.number("a");
  EXPECT_EQ(input_error_message([&] { root.reject_unknown_keys(); }),
            "r.yaml:2: expected a name as key, found a list or mapping");
}

}  // namespace
}  // namespace handover
