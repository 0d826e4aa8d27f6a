#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "campaign/campaign_report.hpp"
#include "campaign/html.hpp"
#include "core/error.hpp"

namespace handover {
namespace {

namespace fs = std::filesystem;

std::string write_file(const std::string& name, const std::string& text) {
  const fs::path path = fs::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(Html, EscapesEveryCharacterHtmlReserves) {
  EXPECT_EQ(escape_html("<script>alert('x') & \"y\"</script>"),
            "&lt;script&gt;alert(&#39;x&#39;) &amp; &quot;y&quot;&lt;/script&gt;");
  EXPECT_EQ(escape_html("tab\tand\nnewline"), "tab\tand\nnewline");
  EXPECT_EQ(escape_html(std::string("bell\x07!")), "bell\xEF\xBF\xBD!");
  EXPECT_EQ(escape_html("°C, ≥ −∞"), "°C, ≥ −∞");  // UTF-8 passes through
}

TEST(Html, PercentEncodesUrlPathsButTheirSlashes) {
  EXPECT_EQ(url_path("failures/trial_60.csv"), "failures/trial_60.csv");
  EXPECT_EQ(url_path("../my out/#1?.csv"), "../my%20out/%231%3F.csv");
}

TEST(Html, IntervalChartKeepsItsMarksOnTheAxis) {
  const std::string svg = interval_svg(0.96, 0.9227, 0.9826, 0.9);
  EXPECT_NE(svg.find("class=\"threshold\""), std::string::npos);
  EXPECT_NE(svg.find("aria-label=\"interval 0.9227 to 0.9826\""), std::string::npos);
  // An estimate no trial gave (NaN) draws no dot; values outside [0, 1] are clamped.
  EXPECT_EQ(interval_svg(std::nan(""), 0.0, 1.0).find("circle"), std::string::npos);
  EXPECT_NE(interval_svg(1.5, -1.0, 2.0).find("width=\"192.0\""), std::string::npos);
}

TEST(Html, IntervalChartOfAPercentageSpansItsAxis) {
  // On [0, 10]: 192 px per 10, so 2.5 is at 4 + 48 = 52 and the threshold 5 at the middle.
  const std::string svg = interval_svg(2.5, 1.25, 3.75, 5.0, 10.0);
  EXPECT_NE(svg.find("cx=\"52.0\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("width=\"48.0\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("x1=\"100.0\" y1=\"1\""), std::string::npos) << svg;
}

TEST(CampaignReport, NamesTheFileAndLineOfMalformedJson) {
  const std::string path =
      write_file("handover_report_cut.json", "{\n  \"trials\": 4,\n  \"x\": [1,\n");
  try {
    read_report_json(path);
    FAIL() << "a cut file was read";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), path);
    EXPECT_EQ(error.line(), 4);
    EXPECT_NE(std::string(error.what()).find("not valid JSON"), std::string::npos);
  }
  EXPECT_FALSE(read_report_json(path + ".absent").present());
}

TEST(CampaignReport, EscapesPropertyNamesAndNamesMissingFields) {
  const ReportJson summary{
      "out/summary.json",
      nlohmann::json::parse(R"({"properties": {"a<b>": {"successes": 3, "trials": 4,
        "estimate": 0.75, "interval": {"lower": 0.19, "upper": 0.99}, "confidence": 0.95}}})")};
  const std::string html = properties_section_html(summary);
  EXPECT_NE(html.find("<tr data-property=\"a&lt;b&gt;\">"), std::string::npos);
  EXPECT_NE(html.find("3/4"), std::string::npos);
  EXPECT_EQ(html.find("a<b>"), std::string::npos);

  ReportJson broken = summary;
  broken.value["properties"]["a<b>"].erase("trials");
  try {
    properties_section_html(broken);
    FAIL() << "a property without trials was drawn";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "out/summary.json: field 'properties.a<b>.trials': missing");
  }
}

// A Fig. 14 requirement (fig14.json's, a mean in % of steps): two decimals and a % sign, the
// interval on [0, twice the threshold].
TEST(CampaignReport, RequirementsOnPercentagesAreShownAsPercentages) {
  const ReportJson fig14{"out/fig14.json", nlohmann::json::parse(R"({"requirements": [
      {"property": "map_error_percent[stuck, 2.05 kg]", "at_most": 5.0, "estimate": 2.5,
       "interval": {"lower": 1.25, "upper": 3.75}, "verdict": "met", "trials_to_decide": 0}]})")};
  const std::string html = requirements_section_html(fig14, true);
  EXPECT_NE(html.find("data-requirement=\"map_error_percent[stuck, 2.05 kg]\" "
                      "data-verdict=\"met\""),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("&le; 5 %</td><td class=\"num\">2.50 %</td><td class=\"num\">[1.25, 3.75]"),
            std::string::npos)
      << html;
  EXPECT_NE(html.find("cx=\"52.0\""), std::string::npos) << html;
}

}  // namespace
}  // namespace handover
