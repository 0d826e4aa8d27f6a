#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "campaign/trial_log.hpp"
#include "core/error.hpp"
#include "core/text_file.hpp"
#include "support/temp_dir.hpp"

namespace handover {
namespace {

TrialRecord make_record(uint64_t index, bool held) {
  TrialRecord record;
  record.index = index;
  record.outcome.verdicts = {{"grasp_held", held}, {"no_drop", true}};
  record.outcome.details = {{"mass_kg", 0.5 + index}};
  record.duration_s = 0.25;
  return record;
}

TEST(TrialLog, RecordsRoundTripSortedByIndex) {
  testing::TempDir directory;
  const std::string path = directory.file("trials.jsonl");
  {
    TrialLogWriter writer(path);
    writer.append(make_record(2, false));
    writer.append(make_record(0, true));
  }
  std::vector<TrialRecord> records = recover_trial_log(path);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].index, 0u);
  EXPECT_EQ(records[1].index, 2u);
  EXPECT_FALSE(records[1].outcome.verdicts.at("grasp_held"));
  EXPECT_EQ(records[1].outcome.details, nlohmann::json({{"mass_kg", 2.5}}));
  EXPECT_EQ(records[1].duration_s, 0.25);
}

TEST(TrialLog, DropsAndCutsALastLineLeftHalfWritten) {
  testing::TempDir directory;
  const std::string whole = to_json(make_record(0, true)).dump() + "\n";
  const std::string half = to_json(make_record(1, true)).dump().substr(0, 20);
  const std::string path = directory.write("trials.jsonl", whole + half);
  EXPECT_EQ(recover_trial_log(path).size(), 1u);
  EXPECT_EQ(read_text_file(path), whole);
  TrialLogWriter(path).append(make_record(1, true));
  EXPECT_EQ(recover_trial_log(path).size(), 2u);
}

TEST(TrialLog, MalformedOrDuplicateLinesNameTheLine) {
  testing::TempDir directory;
  const std::string good = to_json(make_record(0, true)).dump() + "\n";
  try {
    recover_trial_log(directory.write("bad.jsonl", good + "{\"index\": 1}\n" + good));
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.line(), 2);
  }
  try {
    recover_trial_log(directory.write("twice.jsonl", good + good));
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.line(), 2);
    EXPECT_EQ(error.field(), "index");
  }
}

// The streaming reader hands records over in file order, cuts a half-written last line as the
// whole-file reader does, and names a bad line.
TEST(TrialLog, StreamsRecordsInFileOrder) {
  testing::TempDir directory;
  const std::string whole =
      to_json(make_record(3, true)).dump() + "\n" + to_json(make_record(1, false)).dump() + "\n";
  const std::string path =
      directory.write("trials.jsonl", whole + to_json(make_record(2, true)).dump().substr(0, 9));
  std::vector<uint64_t> order;
  read_trial_log(path, [&](TrialRecord record) { order.push_back(record.index); });
  EXPECT_EQ(order, (std::vector<uint64_t>{3, 1}));
  EXPECT_EQ(read_text_file(path), whole);
  const std::string bad = directory.write("bad.jsonl", whole + "[1]\n");
  try {
    read_trial_log(bad, [](TrialRecord) {});
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.line(), 3);
    EXPECT_EQ(error.file(), bad);
  }
}

// outcome.<name> verdicts say which way a trial ended: a false one is not a failure.
TEST(TrialLog, OnlyRequirementsFailATrial) {
  TrialOutcome delivered;
  delivered.verdicts = {
      {"outcome.delivered", true}, {"outcome.dropped", false}, {"task.safe", true}};
  EXPECT_FALSE(any_requirement_failed(delivered));
  TrialOutcome unsafe = delivered;
  unsafe.verdicts["task.safe"] = false;
  EXPECT_TRUE(any_requirement_failed(unsafe));
  EXPECT_TRUE(is_indicator("outcome.unsafe"));
  EXPECT_FALSE(is_indicator("physics.transferred"));
  EXPECT_FALSE(is_indicator("task.outcome.x"));
}

}  // namespace
}  // namespace handover
