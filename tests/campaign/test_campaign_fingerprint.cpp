#include <gtest/gtest.h>

#include <filesystem>

#include "campaign/campaign_fingerprint.hpp"
#include "core/error.hpp"
#include "support/temp_dir.hpp"

namespace handover {
namespace {

const std::string kCampaign = "name: c\nseed: 3\ntrials: 10\nmodel: m.yaml\n";

class CampaignFingerprint : public ::testing::Test {
 protected:
  CampaignFingerprint() {
    model_ = directory_.write("m.yaml", "sigma: 0.006\nmass: 2.05\n");
    baseline_ = campaign_fingerprint({"c", 3, kCampaign, {{"model", {model_}}}, {"requirements"}});
  }
  testing::TempDir directory_;
  std::string model_, baseline_;
};

TEST_F(CampaignFingerprint, NamesTheCampaignAndItsSeed) {
  EXPECT_EQ(baseline_.rfind("c/3/", 0), 0u) << baseline_;
}

TEST_F(CampaignFingerprint, IgnoresCommentsLayoutKeyOrderAndJudgingKeys) {
  const std::string reordered =
      "# the same campaign\ntrials:   10\nmodel: m.yaml\nseed: 3\nname: c\n"
      "requirements: {task.safe: {at_least: 0.9}}\n";
  EXPECT_EQ(campaign_fingerprint({"c", 3, reordered, {{"model", {model_}}}, {"requirements"}}),
            baseline_);
}

// The same file named by another relative path (a copied campaign file) is the same campaign.
TEST_F(CampaignFingerprint, DependsOnTheNamedFilesContentNotTheirPaths) {
  std::filesystem::create_directory(directory_.file("elsewhere"));
  const std::string copy =
      directory_.write("elsewhere/model.yaml", "mass: 2.05\nsigma: 0.006 # as m\n");
  const std::string moved = "name: c\nseed: 3\ntrials: 10\nmodel: elsewhere/model.yaml\n";
  EXPECT_EQ(campaign_fingerprint({"c", 3, moved, {{"model", {copy}}}, {"requirements"}}),
            baseline_);
}

// Resuming after the model changed would mix trials of two models in one estimate.
TEST_F(CampaignFingerprint, ChangesWhenANamedFileChanges) {
  directory_.write("m.yaml", "sigma: 0.0015\nmass: 2.05\n");
  EXPECT_NE(campaign_fingerprint({"c", 3, kCampaign, {{"model", {model_}}}, {"requirements"}}),
            baseline_);
}

TEST_F(CampaignFingerprint, ChangesWithWhatTheTrialsDo) {
  const std::string more = "name: c\nseed: 3\ntrials: 11\nmodel: m.yaml\n";
  EXPECT_NE(campaign_fingerprint({"c", 3, more, {{"model", {model_}}}, {"requirements"}}),
            baseline_);
  EXPECT_NE(campaign_fingerprint({"c", 4, kCampaign, {{"model", {model_}}}, {"requirements"}}),
            baseline_);
}

TEST_F(CampaignFingerprint, NamesAnUnreadableFile) {
  try {
    campaign_fingerprint({"c", 3, kCampaign, {{"model", {directory_.file("gone.yaml")}}}, {}});
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("gone.yaml"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace handover
