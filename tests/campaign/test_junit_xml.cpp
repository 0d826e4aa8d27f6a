#include <gtest/gtest.h>

#include "campaign/campaign_junit.hpp"
#include "campaign/junit_xml.hpp"

namespace handover {
namespace {

TEST(JUnitXml, EscapesWhatXmlReserves) {
  EXPECT_EQ(escape_xml_text("p < 1 && q > 0"), "p &lt; 1 &amp;&amp; q &gt; 0");
  EXPECT_EQ(escape_xml_text("say \"it's\"\nnext line"), "say \"it's\"\nnext line");
  EXPECT_EQ(escape_xml_attribute("say \"it's\"\nnext\tline"),
            "say &quot;it&apos;s&quot;&#10;next&#9;line");
  EXPECT_EQ(escape_xml_attribute("a >= 0.9 & b < 1"), "a &gt;= 0.9 &amp; b &lt; 1");
  // XML 1.0 cannot hold a control character, not even as a reference.
  EXPECT_EQ(escape_xml_text(std::string("bell\x07!")), "bell\xEF\xBF\xBD!");
  EXPECT_EQ(escape_xml_text("°C, ≥"), "°C, ≥");  // UTF-8 passes through
}

TEST(JUnitXml, CountsCasesFailuresAndErrors) {
  JUnitTestSuite suite;
  suite.name = "default";
  suite.time_s = 1.5;
  suite.properties = {{"confidence", "0.95"}};
  auto add = [&](std::string name, JUnitTestCase::Result result, std::string message,
                 std::string type, std::string text) {
    JUnitTestCase c;
    c.name = std::move(name);
    c.classname = "default";
    c.result = result;
    c.message = std::move(message);
    c.type = std::move(type);
    c.text = std::move(text);
    suite.cases.push_back(c);
  };
  add("ok >= 0.5", JUnitTestCase::Result::passed, "", "", "fine");
  add("bad", JUnitTestCase::Result::failure, "violated: \"quoted\"", "violated",
      "trial 3 < trial 4");
  add("trial 7", JUnitTestCase::Result::error, "threw", "trial_threw", "");
  EXPECT_EQ(junit_xml(suite),
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<testsuites name=\"default\" tests=\"3\" failures=\"1\" errors=\"1\" time=\"1.500\">\n"
            "  <testsuite name=\"default\" tests=\"3\" failures=\"1\" errors=\"1\" skipped=\"0\" "
            "time=\"1.500\">\n"
            "    <properties>\n"
            "      <property name=\"confidence\" value=\"0.95\"/>\n"
            "    </properties>\n"
            "    <testcase name=\"ok &gt;= 0.5\" classname=\"default\" time=\"0.000\">\n"
            "      <system-out>fine</system-out>\n"
            "    </testcase>\n"
            "    <testcase name=\"bad\" classname=\"default\" time=\"0.000\">\n"
            "      <failure message=\"violated: &quot;quoted&quot;\" type=\"violated\">"
            "trial 3 &lt; trial 4</failure>\n"
            "    </testcase>\n"
            "    <testcase name=\"trial 7\" classname=\"default\" time=\"0.000\">\n"
            "      <error message=\"threw\" type=\"trial_threw\"></error>\n"
            "    </testcase>\n"
            "  </testsuite>\n"
            "</testsuites>\n");
}

// A summary of 200 trials with these (property, successes) counts.
CampaignSummary summary_of(const std::vector<std::pair<std::string, uint64_t>>& counts) {
  CampaignSummary summary;
  summary.fingerprint = "synthetic";
  summary.plan = {200, "200 trials"};
  summary.trials = 200;
  for (const auto& [property, successes] : counts) {
    PropertyEstimate e;
    e.property = property;
    e.successes = successes;
    e.trials = 200;
    e.estimate = static_cast<double>(successes) / 200.0;
    e.interval = clopper_pearson_interval(successes, 200, 0.95);
    summary.properties.push_back(e);
  }
  return summary;
}

// One case per requirement: a met one passes, a violated and an undecided one fail, each with
// the counterexample of its own property.
TEST(CampaignJUnit, OneCasePerRequirement) {
  CampaignSummary summary = summary_of({{"a", 200}, {"b", 150}});
  summary.requirements = {judge_requirement({"a", 0.9}, 200, 200, 200, 0.95),
                          judge_requirement({"b", 0.9}, 150, 200, 200, 0.95),
                          judge_requirement({"a", 0.999}, 200, 200, 200, 0.95)};
  const JUnitTestSuite suite = campaign_junit("camp", summary, [](const std::string& property) {
    return property == "b" ? "Worst counterexample: trial 4 fails b" : "";
  });
  ASSERT_EQ(suite.cases.size(), 3u);
  EXPECT_EQ(suite.cases[0].name, "a >= 0.9");
  EXPECT_EQ(suite.cases[0].classname, "camp");
  EXPECT_EQ(suite.cases[0].result, JUnitTestCase::Result::passed);
  EXPECT_EQ(suite.cases[1].result, JUnitTestCase::Result::failure);
  EXPECT_EQ(suite.cases[1].type, "violated");
  EXPECT_EQ(suite.cases[1].message, summary.requirements[1].explanation(0.95));
  EXPECT_NE(suite.cases[1].text.find("150 of 200 trials held it (estimate 0.7500, 95% interval"),
            std::string::npos)
      << suite.cases[1].text;
  EXPECT_NE(suite.cases[1].text.find("Worst counterexample: trial 4 fails b"), std::string::npos);
  EXPECT_EQ(suite.cases[2].result, JUnitTestCase::Result::failure);
  EXPECT_EQ(suite.cases[2].type, "undecided");
  EXPECT_NE(suite.cases[2].text.find("No trial failed it."), std::string::npos);
}

// Without requirements: a case per property, failing when a trial failed it; indicators pass.
TEST(CampaignJUnit, OneCasePerPropertyWithoutRequirements) {
  CampaignSummary summary = summary_of({{"a", 200}, {"b", 150}, {"outcome.dropped", 20}});
  summary.errors = {{7, "the integrator gave up", "handover campaign c.yaml --trial 7"}};
  const JUnitTestSuite suite =
      campaign_junit("camp", summary, [](const std::string&) { return std::string(); });
  ASSERT_EQ(suite.cases.size(), 4u);
  EXPECT_EQ(suite.cases[0].result, JUnitTestCase::Result::passed);
  EXPECT_EQ(suite.cases[1].result, JUnitTestCase::Result::failure);
  EXPECT_EQ(suite.cases[1].message, "failed in 50 of 200 trials");
  EXPECT_EQ(suite.cases[2].name, "outcome.dropped");
  EXPECT_EQ(suite.cases[2].result, JUnitTestCase::Result::passed);
  EXPECT_EQ(suite.cases[3].name, "trial 7");
  EXPECT_EQ(suite.cases[3].result, JUnitTestCase::Result::error);
  EXPECT_NE(suite.cases[3].text.find("Reproduce: handover campaign c.yaml --trial 7"),
            std::string::npos);
}

}  // namespace
}  // namespace handover
