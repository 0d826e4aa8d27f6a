#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/error.hpp"
#include "properties/property_suite.hpp"
#include "support/input_error.hpp"

namespace handover {
namespace {

const std::vector<std::string> kModes = {"empty", "WAM2", "both"};

// x dips below zero at t = 3 s only; the true mode is known at every sample.
SignalTable small_table() {
  SignalTable table({0.0, 1.0, 2.0, 3.0, 4.0});
  table.add_numeric("x", {1.0, 2.0, 3.0, -1.0, 5.0});
  table.add_mode("mode", kModes, {0, 0, 1, 1, 2});
  return table;
}

std::string suite_text(const std::string& properties) {
  return "name: test\ndescription: a suite for tests\nproperties:\n" + properties;
}

using testing::input_error_message;

std::string shipped_suite(const std::string& name) {
  return (std::filesystem::path(HANDOVER_TEST_DATA_DIR) / "../../../configs/suites" / name)
      .lexically_normal()
      .string();
}

TEST(PropertySuite, LoadsTheShippedSuites) {
  for (const char* name : {"estimator.yaml", "controller.yaml"}) {
    const PropertySuite suite = PropertySuite::load_file(shipped_suite(name));
    EXPECT_FALSE(suite.properties.empty()) << name;
    for (const Property& property : suite.properties) {
      EXPECT_FALSE(property.description.empty()) << property.name;
      EXPECT_GT(property.line, 0) << property.name;
    }
  }
}

TEST(PropertySuite, LoadsNamesFormulasAndNeeds) {
  const PropertySuite suite =
      PropertySuite::load_text(suite_text("  - name: positive\n"
                                          "    formula: always[0,2] x > 0\n"
                                          "    description: x stays positive\n"
                                          "    needs: [true_mode, estimates]\n"),
                               "suite.yaml");
  EXPECT_EQ(suite.name, "test");
  EXPECT_EQ(suite.description, "a suite for tests");
  ASSERT_EQ(suite.properties.size(), 1u);
  EXPECT_EQ(suite.properties[0].name, "positive");
  EXPECT_EQ(suite.properties[0].formula.text, "always[0,2] x > 0");
  EXPECT_EQ(suite.properties[0].line, 5);
  EXPECT_EQ(suite.properties[0].needs,
            (std::vector<PropertyNeed>{PropertyNeed::true_mode, PropertyNeed::estimates}));
}

TEST(PropertySuite, BadFormulaNamesFileLineAndPosition) {
  const std::string message = input_error_message([] {
    PropertySuite::load_text(suite_text("  - name: ok\n    formula: x > 0\n"
                                        "  - name: broken\n    formula: always[0,1] (x >)\n"),
                             "suite.yaml");
  });
  EXPECT_EQ(message.rfind("suite.yaml:7: field 'properties[1].formula': at position 17 of "
                          "'always[0,1] (x >)': ",
                          0),
            0u)
      << message;
}

TEST(PropertySuite, RejectsUnknownKeysNeedsAndDuplicateNames) {
  EXPECT_EQ(input_error_message([] {
              PropertySuite::load_text(suite_text("  - name: a\n    formula: x > 0\n"
                                                  "    needz: [true_mode]\n"),
                                       "suite.yaml");
            }).rfind("suite.yaml:6:", 0),
            0u);
  EXPECT_EQ(input_error_message([] {
              PropertySuite::load_text(suite_text("  - name: a\n    formula: x > 0\n"
                                                  "    needs: [hardware]\n"),
                                       "suite.yaml");
            }),
            "suite.yaml:6: field 'properties[0].needs': unknown need 'hardware'; expected "
            "true_mode, estimates");
  EXPECT_EQ(input_error_message([] {
              PropertySuite::load_text(suite_text("  - name: a\n    formula: x > 0\n"
                                                  "  - name: a\n    formula: x > 1\n"),
                                       "suite.yaml");
            }),
            "suite.yaml:6: field 'properties[1].name': duplicate property name 'a'");
}

TEST(PropertySuite, UnknownSignalIsAnErrorListingTheKnownOnes) {
  const PropertySuite suite = PropertySuite::load_text(
      suite_text("  - name: speed\n    formula: always[0,1] speed > 0\n"), "suite.yaml");
  const std::string message = input_error_message([&] { check_suite(suite, small_table()); });
  EXPECT_EQ(message.rfind("suite.yaml:5: field 'properties[0].formula': at position 13 of "
                          "'always[0,1] speed > 0': unknown signal 'speed'",
                          0),
            0u)
      << message;
  EXPECT_NE(message.find("x, mode (mode)"), std::string::npos) << message;
}

TEST(PropertySuite, VerdictsMatchTheConstruction) {
  const PropertySuite suite = PropertySuite::load_text(
      suite_text("  - {name: dips, formula: 'always[0,10] x > 0'}\n"
                 "  - {name: before_dip, formula: 'always[0,2] x > 0'}\n"
                 "  - {name: recovers, formula: 'eventually[0,10] x > 4'}\n"
                 "  - {name: grasped, formula: 'eventually[0,2] (mode == WAM2)'}\n"
                 "  - {name: never_both, formula: 'always[0,10] (mode != both)'}\n"),
      "suite.yaml");
  const SuiteSummary summary = check_suite(suite, small_table());
  ASSERT_EQ(summary.results.size(), 5u);
  const PropertyResult& dips = summary.results[0];
  EXPECT_EQ(dips.verdict, Verdict::fails);
  EXPECT_EQ(dips.robustness_at_start, -1.0);
  EXPECT_EQ(dips.first_violation_time_s, 3.0);
  const PropertyResult& before_dip = summary.results[1];
  EXPECT_EQ(before_dip.verdict, Verdict::holds);
  EXPECT_EQ(before_dip.robustness_at_start, 1.0);
  EXPECT_FALSE(before_dip.first_violation_time_s);
  EXPECT_EQ(summary.results[2].verdict, Verdict::holds);
  EXPECT_EQ(summary.results[2].robustness_at_start, 1.0);
  EXPECT_EQ(summary.results[3].verdict, Verdict::holds);
  EXPECT_EQ(summary.results[4].verdict, Verdict::fails);
  EXPECT_EQ(summary.results[4].first_violation_time_s, 4.0);
  EXPECT_TRUE(summary.any_failed());
  EXPECT_EQ(summary.count(Verdict::holds), 3);
  const std::string report = summary.BriefReport();
  EXPECT_NE(report.find("dips"), std::string::npos) << report;
  EXPECT_NE(report.find("3 hold, 2 fail, 0 not applicable."), std::string::npos) << report;
  const nlohmann::json json = to_json(summary);
  EXPECT_EQ(json["properties"][0]["verdict"], "fails");
  EXPECT_EQ(json["properties"][0]["first_violation_time_s"], 3.0);
  EXPECT_EQ(json["properties"][3]["robustness_at_start"], "+inf");
}

// Issue 25, finding 2: with an est.csv given, a NEES property was "not applicable (... no
// est.csv was given)". The reason now says which estimates were used and what they lack.
TEST(PropertySuite, ANotApplicableReasonNamesTheEstimatesUsed) {
  const PropertySuite suite = PropertySuite::load_text(
      suite_text("  - {name: nees, formula: 'always[0,1] nees_average <= 7.75'}\n"
                 "  - {name: map, formula: 'always[0,1] (map_mode == both)'}\n"),
      "suite.yaml");
  SignalTable table({0.0, 1.0});
  table.add_numeric("true_x", {0.0, 0.0});
  table.add_mode("map_mode", kModes, {2, 2});
  const SuiteSummary summary = check_suite(suite, table, "the est.csv 'e.csv'");
  EXPECT_EQ(summary.results[0].verdict, Verdict::not_applicable);
  EXPECT_EQ(summary.results[0].reason_not_applicable,
            "signal 'nees_average' is not in the estimates used (the est.csv 'e.csv'); it needs "
            "the estimate's covariance, which an est.csv does not carry (the trace's online "
            "estimate does: check without est.csv)");
  EXPECT_EQ(summary.results[1].verdict, Verdict::holds);
  EXPECT_EQ(summary.results[0].reason_not_applicable.find("no est.csv was given"),
            std::string::npos);
}

TEST(PropertySuite, MissingSignalsAndNeedsMakeAPropertyNotApplicable) {
  const PropertySuite suite = PropertySuite::load_text(
      suite_text("  - {name: map, formula: 'always[0,10] (map_mode == both)'}\n"
                 "  - {name: mass, formula: 'always[0,10] captured_mass >= 0.99'}\n"
                 "  - {name: true_mode, formula: 'always[0,10] (mode != both)'}\n"
                 "  - {name: declared, formula: 'x > 0', needs: [true_mode]}\n"
                 "  - {name: plain, formula: 'x > 0'}\n"
                 "  - {name: wants_estimates, formula: 'x > 0', needs: [estimates]}\n"),
      "suite.yaml");
  // A hardware trace: the true mode is unknown at every sample.
  SignalTable table({0.0, 1.0, 2.0});
  table.add_numeric("x", {1.0, 2.0, 3.0});
  table.add_mode("mode", kModes, {-1, -1, -1});
  const SuiteSummary summary = check_suite(suite, table);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(summary.results[i].verdict, Verdict::not_applicable) << summary.results[i].name;
    EXPECT_FALSE(summary.results[i].robustness_at_start);
  }
  EXPECT_EQ(summary.results[0].reason_not_applicable,
            "signal 'map_mode' comes from estimates; the run has none (no est.csv was given and "
            "the trace carries no online estimate)");
  EXPECT_EQ(summary.results[2].reason_not_applicable, "signal 'mode' is unknown at every sample");
  EXPECT_EQ(summary.results[3].reason_not_applicable,
            "needs the true mode at every sample; the trace does not have it");
  EXPECT_EQ(summary.results[4].verdict, Verdict::holds);
  EXPECT_EQ(summary.results[5].reason_not_applicable,
            "needs estimates; the run has none (no est.csv was given and the trace carries no "
            "online estimate)");
  EXPECT_FALSE(summary.any_failed());           // not applicable is no failure ...
  EXPECT_EQ(summary.count(Verdict::holds), 1);  // ... and no pass

  SignalTable partly_known({0.0, 1.0});
  partly_known.add_numeric("x", {1.0, 2.0});
  partly_known.add_mode("mode", kModes, {0, -1});
  EXPECT_EQ(check_suite(suite, partly_known).results[3].verdict, Verdict::not_applicable);
}

}  // namespace
}  // namespace handover
