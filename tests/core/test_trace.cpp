#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "core/text_file.hpp"
#include "core/trace.hpp"
#include "support/temp_dir.hpp"

namespace handover {
namespace {

const std::string kHeader =
    "time,pos_x,pos_y,pos_z,vel_x,vel_y,vel_z,xd1_x,xd1_y,xd1_z,xd2_x,xd2_y,xd2_z,command,mode\n";

Trace awkward_trace() {
  Trace trace;
  for (int i = 0; i < 5; ++i) {
    TraceSample s;
    s.time_s = 0.1 * i;
    s.position_m = {1.0 / 3.0 + i, -std::nextafter(0.2, 1.0), 1e-300};
    s.velocity_m_per_s = {std::sqrt(2.0), -0.0, 123456789.123456789};
    s.setpoint1_m = {0.5, 0.1 * i, 0.4};
    s.setpoint2_m = {0.51, 0.0, 0.4};
    if (i == 2) s.command = HandCommand::WAM2_CLOSE;
    if (i != 4) s.mode = i < 3 ? GraspMode::empty : GraspMode::both;
    trace.samples.push_back(s);
  }
  trace.add_extra_column("force_N", {1.5, 2.5, 3.5, 4.5, std::acos(-1.0)});
  return trace;
}

TEST(Trace, RoundTripsExactly) {
  testing::TempDir dir;
  const Trace original = awkward_trace();
  write_trace(original, dir.file("a.csv"));
  const Trace again = read_trace(dir.file("a.csv"));
  ASSERT_EQ(again.samples.size(), original.samples.size());
  for (size_t i = 0; i < original.samples.size(); ++i) {
    const TraceSample &a = original.samples[i], &b = again.samples[i];
    EXPECT_EQ(a.time_s, b.time_s);
    EXPECT_EQ(a.position_m, b.position_m);
    EXPECT_EQ(a.velocity_m_per_s, b.velocity_m_per_s);
    EXPECT_EQ(a.setpoint1_m, b.setpoint1_m);
    EXPECT_EQ(a.setpoint2_m, b.setpoint2_m);
    EXPECT_EQ(a.command, b.command);
    EXPECT_EQ(a.mode, b.mode);
  }
  EXPECT_EQ(again.extra_columns, original.extra_columns);
  EXPECT_EQ(again.extra_values, original.extra_values);
  // Writing what was read gives the same bytes.
  write_trace(again, dir.file("b.csv"));
  EXPECT_EQ(read_text_file(dir.file("a.csv")), read_text_file(dir.file("b.csv")));
}

std::string error_for(const std::string& text) {
  testing::TempDir dir;
  const std::string path = dir.write("bad.csv", text);
  try {
    read_trace(path);
  } catch (const InputError& e) {
    std::string message = e.what();
    return message.substr(message.find("bad.csv"));
  }
  return "no error";
}

const std::string kRow0 = "0,0,0,0,0,0,0,0,0,0,0,0,0,,empty\n";

TEST(Trace, RejectsEachKindOfBadFile) {
  EXPECT_EQ(error_for(""), "bad.csv: file is empty");
  EXPECT_EQ(error_for("time,pos_x,pos_y,pos_z,vel_x,vel_y,vel_z,xd1_x,xd1_y,xd1_z,xd2_x,xd2_y,"
                      "xd2_z,mode\n0,0,0,0,0,0,0,0,0,0,0,0,0,empty\n"),
            "bad.csv:1: field 'command': header must start with the standard columns; expected "
            "'command' as column 14");
  EXPECT_EQ(error_for(kHeader + kRow0 + "0.1,nan,0,0,0,0,0,0,0,0,0,0,0,,empty\n"),
            "bad.csv:3: field 'pos_x': expected a finite number, found 'nan'");
  EXPECT_EQ(error_for(kHeader + kRow0 + "0.1,abc,0,0,0,0,0,0,0,0,0,0,0,,empty\n"),
            "bad.csv:3: field 'pos_x': expected a number, found 'abc'");
  EXPECT_EQ(error_for(kHeader + kRow0 + kRow0),
            "bad.csv:3: field 'time': times must increase strictly; 0 follows 0");
  EXPECT_EQ(error_for(kHeader + kRow0 + "0.1,0,0,0,0,0,0,0,0,0,0,0,0,WAM3-OPEN,empty\n"),
            "bad.csv:3: field 'command': unknown command 'WAM3-OPEN'; expected blank or one of "
            "WAM1-OPEN, WAM1-CLOSE, WAM2-OPEN, WAM2-CLOSE");
  EXPECT_EQ(error_for(kHeader + kRow0 + "0.1,0,0,0,0,0,0,0,0,0,0,0,0,,full\n"),
            "bad.csv:3: field 'mode': unknown mode 'full'; expected blank or one of empty, WAM2, "
            "both");
  EXPECT_EQ(error_for(kHeader + kRow0 + "0.1,0,0,0,0,0,0,0,0\n"),
            "bad.csv:3: expected 15 fields, found 9 (truncated or malformed line)");
}

// Issue 25, finding 3: a trace carries what it was made with as leading `# key: value` lines,
// which survive a round trip, leave the data lines' numbers as in the file, and are skipped
// by plain CSV readers.
TEST(Trace, MetadataLinesRoundTripAndKeepLineNumbers) {
  testing::TempDir dir;
  Trace original = awkward_trace();
  original.set_metadata("scenario", "stuck");
  original.set_metadata("object_mass_kg", "0.55");
  original.set_metadata("scenario", "transfer");  // replaced in place
  write_trace(original, dir.file("a.csv"));
  const std::string text = read_text_file(dir.file("a.csv"));
  EXPECT_EQ(text.substr(0, text.find("time,")), "# scenario: transfer\n# object_mass_kg: 0.55\n");
  const Trace again = read_trace(dir.file("a.csv"));
  EXPECT_EQ(again.metadata, original.metadata);
  ASSERT_NE(again.metadata_value("object_mass_kg"), nullptr);
  EXPECT_EQ(*again.metadata_value("object_mass_kg"), "0.55");
  EXPECT_EQ(again.metadata_value("seed"), nullptr);
  EXPECT_EQ(again.samples.size(), original.samples.size());

  // A plain comment is skipped; errors count the comment lines.
  EXPECT_EQ(error_for("# made by hand\n# plant: endpoint\n" + kHeader + kRow0 +
                      "0.1,abc,0,0,0,0,0,0,0,0,0,0,0,,empty\n"),
            "bad.csv:5: field 'pos_x': expected a number, found 'abc'");
}

TEST(Trace, ContentHashTellsFilesApart) {
  testing::TempDir dir;
  const std::string a = dir.write("a.yaml", "mass: 1\n"), b = dir.write("b.yaml", "mass: 2\n");
  EXPECT_EQ(file_content_hash(a).size(), 16u);
  EXPECT_EQ(file_content_hash(a), file_content_hash(dir.write("c.yaml", "mass: 1\n")));
  EXPECT_NE(file_content_hash(a), file_content_hash(b));
  EXPECT_EQ(file_content_hash(dir.file("missing.yaml")), "");
}

TEST(Trace, BlankModeMeansUnknown) {
  testing::TempDir dir;
  const std::string path = dir.write("hw.csv", kHeader + "0,0,0,0,0,0,0,0,0,0,0,0,0,,\n");
  const Trace trace = read_trace(path);
  EXPECT_FALSE(trace.samples[0].mode.has_value());
  EXPECT_FALSE(trace.has_true_mode());
}

TEST(Trace, FailedWriteLeavesNoFile) {
  testing::TempDir dir;
  EXPECT_THROW(write_trace(awkward_trace(), dir.file("missing_dir/out.csv")), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("missing_dir/out.csv")));
}

TEST(Trace, ParsesTextAsReadTraceReadsTheFile) {
  const testing::TempDir dir;
  const std::string path = dir.file("trace.csv");
  write_trace(awkward_trace(), path);
  const Trace from_text = parse_trace(read_text_file(path), "trace.csv");
  const Trace from_file = read_trace(path);
  ASSERT_EQ(from_text.samples.size(), from_file.samples.size());
  EXPECT_EQ(from_text.extra_values, from_file.extra_values);
  EXPECT_EQ(from_text.samples.back().position_m, from_file.samples.back().position_m);
  try {
    parse_trace(kHeader + kRow0 + "0.1,x,0,0,0,0,0,0,0,0,0,0,0,,empty\n", "text.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "text.csv");
    EXPECT_EQ(e.line(), 3);
  }
}

TEST(Trace, NamesADirectoryOrAMissingFileGivenAsTheTrace) {
  const testing::TempDir dir;
  auto message = [](const std::string& path) -> std::string {
    try {
      read_trace(path);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(message(dir.file("")).find("is a directory"), std::string::npos);
  EXPECT_NE(message(dir.file("missing.csv")).find("no such file"), std::string::npos);
}

}  // namespace
}  // namespace handover
