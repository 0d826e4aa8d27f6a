#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "properties/falsification_validation.hpp"
#include "support/glitch_campaign.hpp"
#include "support/input_error.hpp"

namespace handover {
namespace {

FalsificationReport glitch_report(const HandoverCampaign& campaign) {
  FalsificationReportOptions options;
  options.properties = {"z.z_near_setpoint"};
  options.repetitions = 2;
  options.search.max_evaluations = 6;
  options.search.samples = 3;
  return run_falsification_report(campaign, options);
}

std::string csv_of(const FalsificationReport& report) {
  std::ostringstream out;
  write_validation_csv(report, out);
  return out.str();
}

// The CSV with field `column` of line `line` (1-based, the header being line 1) set to `text`.
std::string with_field(const std::string& csv, int line, size_t column, const std::string& text) {
  std::istringstream in(csv);
  std::string out, row;
  for (int number = 1; std::getline(in, row); ++number) {
    if (number == line) {
      std::vector<std::string> fields;
      std::istringstream cells(row);
      for (std::string cell; std::getline(cells, cell, ',');) fields.push_back(cell);
      fields.at(column) = text;
      row.clear();
      for (size_t i = 0; i < fields.size(); ++i) row += (i ? "," : "") + fields[i];
    }
    out += row + "\n";
  }
  return out;
}

const size_t kFalsifiedColumn = 6, kGlitchColumn = 8;

TEST(FalsificationValidation, EveryFalsifyingRowFailsAgainWithTheSameRobustness) {
  testing::TempDir dir;
  const HandoverCampaign campaign(testing::glitch_campaign(dir, testing::glitch_campaign_text()));
  const FalsificationReport report = glitch_report(campaign);
  const std::string csv = csv_of(report);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "property,optimiser,seed,trial,simulations,first_failure,falsified,robustness,"
            "fault.glitch_magnitude_m,fault.glitch_time_s,object_mass_kg");
  const ValidationSummary summary =
      validate_falsifications(campaign, dir.write("runs.csv", csv), 2);
  ASSERT_EQ(summary.results.size(), 2u);  // glitches of 0.3 m and more always fail
  EXPECT_TRUE(summary.all_fail_again());
  for (size_t i = 0; i < 2; ++i) {
    // Re-simulated from the CSV's text alone: exactly the robustness the search found.
    EXPECT_EQ(summary.results[i].robustness, report.runs[i].found.robustness);
    EXPECT_EQ(summary.results[i].line, static_cast<int>(i) + 2);
  }
  EXPECT_NE(summary.table().find("fails again"), std::string::npos);
}

TEST(FalsificationValidation, ARowThatNoLongerFailsIsReported) {
  testing::TempDir dir;
  const HandoverCampaign campaign(testing::glitch_campaign(dir, testing::glitch_campaign_text()));
  // The second row's glitch made harmless: its trial holds now.
  const std::string csv = with_field(csv_of(glitch_report(campaign)), 3, kGlitchColumn, "0");
  const ValidationSummary summary = validate_falsifications(campaign, dir.write("r.csv", csv), 1);
  ASSERT_EQ(summary.results.size(), 2u);
  EXPECT_TRUE(summary.results[0].fails_again());
  EXPECT_FALSE(summary.results[1].fails_again());
  EXPECT_FALSE(summary.all_fail_again());
  EXPECT_NE(summary.table().find("DOES NOT FAIL AGAIN"), std::string::npos);
}

TEST(FalsificationValidation, RejectsACsvOfAnotherCampaignOrMalformed) {
  testing::TempDir dir;
  const HandoverCampaign campaign(testing::glitch_campaign(dir, testing::glitch_campaign_text()));
  const std::string csv = csv_of(glitch_report(campaign));
  std::string other = csv;
  other.replace(other.find("object_mass_kg"), 14, "object_mass_lb");
  EXPECT_NE(testing::input_error_message([&] {
              validate_falsifications(campaign, dir.write("a.csv", other), 1);
            }).find("object_mass_lb"),
            std::string::npos);
  const std::string path = dir.write("b.csv", with_field(csv, 2, kFalsifiedColumn, "yes"));
  const std::string message =
      testing::input_error_message([&] { validate_falsifications(campaign, path, 1); });
  EXPECT_NE(message.find(path + ":2"), std::string::npos) << message;
  EXPECT_NE(message.find("'yes' is neither 0 nor 1"), std::string::npos) << message;
}

}  // namespace
}  // namespace handover
