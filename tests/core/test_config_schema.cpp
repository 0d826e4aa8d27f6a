#include <gtest/gtest.h>

#include <optional>

#include "core/config_schema.hpp"
#include "support/input_error.hpp"

namespace handover {
namespace {

using testing::input_error_message;

// A small config of every kind of field, with the defaults its initialisers give.
struct Spring {
  double stiffness_N_per_m = 100.0;
  double damping_N_s_per_m = 2.0;
};

struct Example {
  enum class Method { fast, exact };
  double period_s = 0.1;
  int steps = 3;
  bool verbose = false;
  std::string label = "a";
  Eigen::Vector3d offset_m = Eigen::Vector3d(1.0, 2.0, 3.0);
  Method method = Method::exact;
  Spring spring;
  std::optional<double> limit_N;
  std::map<std::string, Spring> named;
};

const ConfigSchema<Example>& example_schema() {
  static const ConfigSchema<Spring> spring{
      field("stiffness_N_per_m", &Spring::stiffness_N_per_m, kPositive),
      field("damping_N_s_per_m", &Spring::damping_N_s_per_m, Presence::kOptional, kNonNegative),
  };
  using E = Example;
  static const ConfigSchema<E> schema{
      {
          field("period_s", &E::period_s, {1e-3, 1.0}),
          field("steps", &E::steps, Presence::kOptional, {1, 10}),
          field("verbose", &E::verbose, Presence::kOptional),
          field("label", &E::label, Presence::kOptional),
          field("offset_m", &E::offset_m, Presence::kOptional),
          choice("method", &E::method, {{"fast", E::Method::fast}, {"exact", E::Method::exact}},
                 Presence::kOptional),
          section("spring", &E::spring, spring, Presence::kOptional),
          field("limit_N", &E::limit_N, Presence::kOptional, kPositive),
          named_entries("named", &E::named, spring, Presence::kOptional),
      },
      [](const ConfigMap& map, const E& e) {
        if (e.steps * e.period_s > 1.0) throw map.error("steps", "steps × period_s exceeds 1 s");
      }};
  return schema;
}

Example read(const std::string& text) {
  return example_schema().read(ConfigMap::load_text(text, "e.yaml"));
}

TEST(ConfigSchema, FieldsLeftOutKeepTheStructsInitialisers) {
  const Example e = read("period_s: 0.2\n");
  EXPECT_EQ(e.period_s, 0.2);
  EXPECT_EQ(e.steps, 3);
  EXPECT_FALSE(e.verbose);
  EXPECT_EQ(e.label, "a");
  EXPECT_EQ(e.offset_m, Eigen::Vector3d(1.0, 2.0, 3.0));
  EXPECT_EQ(e.method, Example::Method::exact);
  EXPECT_EQ(e.spring.stiffness_N_per_m, 100.0);
  EXPECT_FALSE(e.limit_N.has_value());
  EXPECT_TRUE(e.named.empty());
}

TEST(ConfigSchema, ReadsEveryKindOfField) {
  const Example e = read(
      "period_s: 0.05\nsteps: 7\nverbose: true\nlabel: b\noffset_m: [0, 0, -1]\nmethod: fast\n"
      "spring: {stiffness_N_per_m: 5}\nlimit_N: 9\nnamed: {left: {stiffness_N_per_m: 4, "
      "damping_N_s_per_m: 1}}\n");
  EXPECT_EQ(e.steps, 7);
  EXPECT_TRUE(e.verbose);
  EXPECT_EQ(e.label, "b");
  EXPECT_EQ(e.offset_m, Eigen::Vector3d(0.0, 0.0, -1.0));
  EXPECT_EQ(e.method, Example::Method::fast);
  EXPECT_EQ(e.spring.stiffness_N_per_m, 5.0);
  EXPECT_EQ(e.spring.damping_N_s_per_m, 2.0);  // the section's own field left out
  EXPECT_EQ(e.limit_N, 9.0);
  ASSERT_EQ(e.named.count("left"), 1u);
  EXPECT_EQ(e.named.at("left").damping_N_s_per_m, 1.0);
}

TEST(ConfigSchema, ErrorsNameFileLineAndField) {
  EXPECT_EQ(input_error_message([] { read("steps: 2\n"); }),
            "e.yaml:1: field 'period_s': missing required field");
  EXPECT_EQ(input_error_message([] { read("period_s: 0.1\nsteps: 2.5\n"); }),
            "e.yaml:2: field 'steps': expected a whole number");
  EXPECT_EQ(input_error_message([] { read("period_s: 0.1\nspring:\n  stiffness_N_per_m: 0\n"); }),
            "e.yaml:3: field 'spring.stiffness_N_per_m': value 0 outside the allowed range (0, "
            "inf)");
  EXPECT_EQ(input_error_message([] { read("period_s: 0.1\nmethod: slow\n"); }),
            "e.yaml:2: field 'method': unknown method 'slow'; expected fast, exact");
  EXPECT_EQ(input_error_message([] { read("period_s: 0.1\nlabl: c\n"); }),
            "e.yaml:2: field 'labl': unknown key; did you mean 'label'?");
  EXPECT_EQ(
      input_error_message([] { read("period_s: 0.1\nspring: {stiffness_N_per_m: 1, x: 2}\n"); }),
      "e.yaml:2: field 'spring.x': unknown key");
  EXPECT_EQ(input_error_message([] { read("period_s: 0.5\nsteps: 3\n"); }),
            "e.yaml:2: field 'steps': steps × period_s exceeds 1 s");
}

TEST(ConfigSchema, UnitsComeFromTheKeysSuffix) {
  EXPECT_EQ(unit_of_key("closing_time_s"), "s");
  EXPECT_EQ(unit_of_key("stiffness_N_per_m"), "N/m");
  EXPECT_EQ(unit_of_key("q3_damping_N_m_s_per_rad"), "N·m·s/rad");
  EXPECT_EQ(unit_of_key("process_acceleration_density_m2_per_s3"), "m²/s³");
  EXPECT_EQ(unit_of_key("process_force_density_N2_s"), "N²·s");
  EXPECT_EQ(unit_of_key("encoder_counts_per_rad"), "counts/rad");
  EXPECT_EQ(unit_of_key("map_error_percent"), "%");
  EXPECT_EQ(unit_of_key("mass_scale"), "");
  EXPECT_EQ(unit_of_key("solver_iterations"), "");
  EXPECT_EQ(unit_of_key("s"), "");  // a key that is only a symbol
}

TEST(ConfigSchema, TheReferenceShowsEveryKeyWithItsDefault) {
  EXPECT_EQ(markdown_table(example_schema().fields()),
            "| key | type | unit | allowed | default |\n"
            "|---|---|---|---|---|\n"
            "| `period_s` | number | s | [0.001, 1] | required |\n"
            "| `steps` | whole number |  | [1, 10] | 3 |\n"
            "| `verbose` | true/false |  |  | false |\n"
            "| `label` | text |  |  | a |\n"
            "| `offset_m` | list of 3 numbers | m |  | [1, 2, 3] |\n"
            "| `method` | name |  | fast, exact | exact |\n"
            "| `spring` | mapping |  |  |  |\n"
            "| `spring.stiffness_N_per_m` | number | N/m | (0, inf) | required |\n"
            "| `spring.damping_N_s_per_m` | number | N·s/m | [0, inf) | 2 |\n"
            "| `limit_N` | number | N | (0, inf) | none |\n"
            "| `named` | {name: mapping} |  |  |  |\n"
            "| `named.<name>.stiffness_N_per_m` | number | N/m | (0, inf) | required |\n"
            "| `named.<name>.damping_N_s_per_m` | number | N·s/m | [0, inf) | 2 |\n");
}

}  // namespace
}  // namespace handover
