// handover plot, run as a user runs it: the figures have their pixel sizes and draw their series
// (colours read back from the PNG), and bad inputs give one clear message, a non-zero exit and
// no PNG.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "support/temp_dir.hpp"
#include "tools/run_process.hpp"

namespace handover::cli {
namespace {

namespace fs = std::filesystem;

const std::string kData = HANDOVER_TEST_DATA_DIR;
const std::string kConfigs = HANDOVER_CONFIG_DIR;
// Colours the figures draw in (matplotlib's tab10 and the probability areas' blends).
const std::string kBlue = "1f77b4", kGreen = "2ca02c", kRed = "d62728", kOrange = "ff7f0e";
const std::string kBothFill = "ff9232", kWam2Fill = "418bbf";

struct PixelSize {
  uint32_t width = 0, height = 0;
  bool operator==(const PixelSize&) const = default;
};

void PrintTo(const PixelSize& size, std::ostream* out) { *out << size.width << "x" << size.height; }

// Width and height from the PNG's IHDR chunk, which always comes first.
std::optional<PixelSize> png_size(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::array<unsigned char, 24> header{};
  if (!file.read(reinterpret_cast<char*>(header.data()), header.size())) return std::nullopt;
  const std::array<unsigned char, 8> signature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (!std::equal(signature.begin(), signature.end(), header.begin())) return std::nullopt;
  if (std::string(header.begin() + 12, header.begin() + 16) != "IHDR") return std::nullopt;
  auto big_endian = [&](int at) {
    return uint32_t{header[at]} << 24 | uint32_t{header[at + 1]} << 16 |
           uint32_t{header[at + 2]} << 8 | uint32_t{header[at + 3]};
  };
  return PixelSize{big_endian(16), big_endian(20)};
}

// What a figure drew, read back by tests/tools/png_colours.py: the fraction of pixels of each
// colour asked for, of inked pixels (not white or pale), and of inked pixels on the edge.
struct Ink {
  std::vector<double> colours;
  double inked = 0.0;
  double edge_inked = 0.0;  // 0 unless something is cut off by the edge of the picture
};

// Sets an environment variable for one test (the CLI's children inherit it).
class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const std::string& value) : name_(name) {
    ::setenv(name, value.c_str(), 1);
  }
  ~ScopedEnvironment() { ::unsetenv(name_); }

 private:
  const char* name_;
};

class PlotCommand : public ::testing::Test {
 protected:
  ProcessResult plot(std::vector<std::string> arguments) { return cli("plot", arguments); }
  ProcessResult compare(std::vector<std::string> arguments) { return cli("compare", arguments); }
  ProcessResult plot_frames(std::vector<std::string> arguments) {
    return cli("plot-frames", arguments);
  }
  ProcessResult cli(const std::string& command, std::vector<std::string> arguments) {
    arguments.insert(arguments.begin(), {HANDOVER_CLI, command});
    return run_process(arguments);
  }
  // The command failed with a message containing each of `parts`, and wrote no PNG.
  void expect_failure(const ProcessResult& result, const std::vector<std::string>& parts) {
    EXPECT_EQ(result.exit_code, 1);
    EXPECT_EQ(result.error_output.rfind("handover: error: ", 0), 0u) << result.error_output;
    for (const std::string& part : parts)
      EXPECT_NE(result.error_output.find(part), std::string::npos)
          << "'" << part << "' not in: " << result.error_output;
    EXPECT_FALSE(fs::exists(output_)) << "a PNG was written despite the error";
  }
  // The test trace's header without `column`, and one short data row.
  std::string write_trace_without(const std::string& column) {
    std::ifstream in(kData + "/trace.csv");
    std::string header;
    std::getline(in, header);
    header.erase(header.find(column + ","), column.size() + 1);
    return directory_.write("no_" + column + ".csv", header + "\n0,1,2,3\n");
  }

  // A frames file of two frames 0.1 s apart, the second under WAM1-CLOSE: a pad of each hand,
  // the object, and each arm's chain.
  std::string write_frames() {
    const std::string box =
        R"("half_extents_m": [0.03, 0.03, 0.05], "orientation_wxyz": [1, 0, 0, 0])";
    auto frame = [&](double time_s, const std::string& command) {
      return R"({"time_s": )" + std::to_string(time_s) + R"(, "mode": "empty", "command": )" +
             command + R"(, "boxes": [{"kind": "object", "position_m": [0.3, -0.25, 0.2], )" + box +
             R"(}, {"kind": "pad", "hand": "wam1", "position_m": [0.3, -0.3, 0.2], )" + box +
             R"(}, {"kind": "pad", "hand": "wam2", "position_m": [0.5, 0, 0.4], )" + box +
             R"(}], "arms": {"wam1": [[0, 0, 0], [0, 0, 0.5], [0.3, -0.25, 0.2]], )" +
             R"("wam2": [[0.8, 0, 0], [0.8, 0, 0.5], [0.5, 0, 0.4]]}})";
    };
    return directory_.write("frames.json", R"({"format": "handover-bullet-frames", "version": 1, )"
                                           R"("frames": [)" +
                                               frame(0.0, "null") + ", " +
                                               frame(0.1, R"("WAM1-CLOSE")") + "]}");
  }

  // The ink of the PNG at output_; colours as RRGGBB.
  Ink ink(const std::vector<std::string>& colours = {}) {
    const std::string listing = directory_.file("ink.txt");
    std::vector<std::string> argv = {HANDOVER_PYTHON, "-B", HANDOVER_PNG_COLOURS, output_, listing};
    argv.insert(argv.end(), colours.begin(), colours.end());
    const ProcessResult result = run_process(argv);
    EXPECT_EQ(result.exit_code, 0) << result.error_output;
    std::ifstream in(listing);
    Ink out;
    for (double value; in >> value;) out.colours.push_back(value);
    if (out.colours.size() != colours.size() + 2) {
      ADD_FAILURE() << "png_colours.py listed " << out.colours.size() << " numbers";
      return out;
    }
    out.edge_inked = out.colours.back();
    out.colours.pop_back();
    out.inked = out.colours.back();
    out.colours.pop_back();
    return out;
  }

  testing::TempDir directory_;
  std::string output_ = directory_.file("out.png");
};

TEST_F(PlotCommand, DrawsARunWithItsEstimates) {
  const ProcessResult result = plot({kData + "/trace.csv", kData + "/estimates.csv", "-o", output_,
                                     "--title", "transfer, 2.05 kg"});
  ASSERT_EQ(result.exit_code, 0) << result.error_output;
  EXPECT_EQ(png_size(output_), (PixelSize{1200, 1200}));
  // The mode probabilities' stacked areas (both orange, WAM2 blue) and x_d1's green line.
  const Ink drawn = ink({kBothFill, kWam2Fill, kGreen});
  EXPECT_GT(drawn.colours[0], 0.01);
  EXPECT_GT(drawn.colours[1], 0.01);
  EXPECT_GT(drawn.colours[2], 0.001);
  EXPECT_GT(drawn.inked, 0.1);
}

TEST_F(PlotCommand, DrawsATraceAloneAndAnSvgBesideIt) {
  const ProcessResult result = plot({kData + "/trace.csv", "-o", output_, "--svg"});
  ASSERT_EQ(result.exit_code, 0) << result.error_output;
  EXPECT_EQ(png_size(output_), (PixelSize{1200, 1200}));
  // No estimates, so no probability areas; the set points and the trace are drawn.
  const Ink drawn = ink({kBothFill, kWam2Fill, kGreen});
  EXPECT_LT(drawn.colours[0], 0.0005);
  EXPECT_LT(drawn.colours[1], 0.0005);
  EXPECT_GT(drawn.colours[2], 0.001);
  EXPECT_GT(drawn.inked, 0.02);
  EXPECT_TRUE(fs::exists(directory_.file("out.svg")));
}

TEST_F(PlotCommand, DrawsFig14FromSeveralFiles) {
  const ProcessResult result = plot({kData + "/fig14.json", kData + "/fig14.json", "-o", output_});
  ASSERT_EQ(result.exit_code, 0) << result.error_output;
  EXPECT_EQ(png_size(output_), (PixelSize{1000, 650}));
  const Ink drawn = ink({kBlue, kGreen});  // a colour per file
  EXPECT_GT(drawn.colours[0], 0.0005);
  EXPECT_GT(drawn.colours[1], 0.0005);
  EXPECT_GT(drawn.inked, 0.01);
}

// A campaign's picture is 1.8 in plus 0.3 in per property tall; robustness panels add 0.5 in
// plus 2.1 in per line of four.
TEST_F(PlotCommand, DrawsACampaignWithRobustness) {
  const ProcessResult result = plot({"campaign", kData + "/campaign", "-o", output_});
  ASSERT_EQ(result.exit_code, 0) << result.error_output;
  EXPECT_EQ(png_size(output_), (PixelSize{1200, 500}));
  const Ink drawn = ink({kBlue, kRed});  // the probability bars and the failing robustness
  EXPECT_GT(drawn.colours[0], 0.01);
  EXPECT_GT(drawn.colours[1], 0.002);
  EXPECT_GT(drawn.inked, 0.03);
  EXPECT_EQ(drawn.edge_inked, 0.0);
}

TEST_F(PlotCommand, DrawsACampaignWithoutATrialLog) {
  fs::create_directory(directory_.file("campaign"));
  fs::copy_file(kData + "/campaign/summary.json", directory_.file("campaign/summary.json"));
  const ProcessResult result = plot({"campaign", directory_.file("campaign"), "-o", output_});
  ASSERT_EQ(result.exit_code, 0) << result.error_output;
  EXPECT_EQ(png_size(output_), (PixelSize{1200, 240}));  // no robustness panels
  const Ink drawn = ink({kBlue, kRed});
  EXPECT_GT(drawn.colours[0], 0.003);  // the probability bars, from the summary alone
  EXPECT_LT(drawn.colours[1], 0.0005);
}

// The default campaign as a user plots it (issue 21): 21 properties, 8 of them with robustness,
// 5 requirements (4 met, 1 undecided); matplotlib says nothing (it warns when a layout does
// not fit) and nothing is cut off at the edges.
TEST_F(PlotCommand, DrawsTheDefaultCampaignWithoutAWord) {
  const std::string campaign = directory_.file("default");
  const ProcessResult ran = cli("campaign", {kConfigs + "/campaigns/default.yaml", "-o", campaign});
  ASSERT_EQ(ran.exit_code, 3) << ran.error_output;  // a requirement undecided at 200 trials
  const ProcessResult result = plot({"campaign", campaign, "-o", output_});
  ASSERT_EQ(result.exit_code, 0) << result.error_output;
  EXPECT_EQ(result.error_output, "");
  EXPECT_EQ(png_size(output_), (PixelSize{1200, 1280}));  // 1.8 + 0.3 * 21 + 0.5 + 2.1 * 2 in
  const Ink drawn = ink({kGreen, kOrange, kRed});
  EXPECT_GT(drawn.colours[0], 0.0005);  // the met requirements
  EXPECT_GT(drawn.colours[1], 0.0002);  // the undecided one
  EXPECT_GT(drawn.colours[2], 0.002);   // robustness of failing trials
  EXPECT_EQ(drawn.edge_inked, 0.0);
}

TEST_F(PlotCommand, RejectsAMissingInput) {
  expect_failure(plot({directory_.file("absent.csv"), "-o", output_}),
                 {"absent.csv", "does not exist"});
}

TEST_F(PlotCommand, NamesTheMissingColumnOfATrace) {
  const std::string trace = write_trace_without("pos_y");
  expect_failure(plot({trace, "-o", output_}), {trace, "missing column(s) pos_y"});
}

TEST_F(PlotCommand, NamesTheLineOfAnUnknownCommand) {
  std::ifstream in(kData + "/trace.csv");
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  const size_t comma = row.rfind(',');
  const std::string bad_row =
      row.substr(0, row.rfind(',', comma - 1)) + ",WAM3-OPEN" + row.substr(comma);
  const std::string trace = directory_.write("bad.csv", header + "\n" + bad_row + "\n");
  expect_failure(plot({trace, "-o", output_}), {trace + ":2", "'command'", "WAM3-OPEN"});
}

TEST_F(PlotCommand, NamesAFig14FileThatIsNotJson) {
  const std::string json = directory_.write("fig14.json", "{\"cells\": [");
  expect_failure(plot({json, "-o", output_}), {json, "not valid JSON"});
}

TEST_F(PlotCommand, NamesTheMissingFieldOfAFig14Cell) {
  const std::string json = directory_.write("fig14.json", R"({"cells": [{"scenario": "stuck"}]})");
  expect_failure(plot({json, "-o", output_}), {json, "cells[0]", "interval"});
}

TEST_F(PlotCommand, RejectsACampaignWithoutSummary) {
  fs::create_directory(directory_.file("campaign"));
  expect_failure(plot({"campaign", directory_.file("campaign"), "-o", output_}), {"summary.json"});
}

TEST_F(PlotCommand, NamesTheLineOfAMalformedTrialRecord) {
  fs::create_directory(directory_.file("campaign"));
  fs::copy_file(kData + "/campaign/summary.json", directory_.file("campaign/summary.json"));
  directory_.write("campaign/trials.jsonl", "{\"index\": 0, \"verdicts\": {}}\n{oops\n{}\n");
  expect_failure(plot({"campaign", directory_.file("campaign"), "-o", output_}),
                 {"trials.jsonl:2", "not valid JSON"});
}

TEST_F(PlotCommand, RejectsMixedInputsAndANonPngOutput) {
  expect_failure(plot({kData + "/trace.csv", kData + "/fig14.json", "-o", output_}), {"not both"});
  expect_failure(plot({kData + "/trace.csv", "-o", directory_.file("out.jpg")}), {".png"});
}

TEST_F(PlotCommand, SaysWhenPythonIsMissing) {
  ScopedEnvironment python("HANDOVER_PYTHON", "/nonexistent/python3");
  expect_failure(plot({kData + "/trace.csv", "-o", output_}),
                 {"python3 not found at '/nonexistent/python3'"});
}

TEST_F(PlotCommand, SaysWhenMatplotlibIsMissing) {
  // A matplotlib package earlier on the path that fails to import, as a missing one would.
  fs::create_directory(directory_.file("matplotlib"));
  directory_.write("matplotlib/__init__.py", "raise ImportError('No module named matplotlib')\n");
  ScopedEnvironment path("PYTHONPATH", directory_.file(""));
  expect_failure(plot({kData + "/trace.csv", "-o", output_}),
                 {"matplotlib is not available", "python3-matplotlib"});
}

TEST_F(PlotCommand, SaysWhenThePlottingInterpreterCrashes) {
  // A matplotlib that kills its interpreter, as a crash in a native extension would.
  fs::create_directory(directory_.file("matplotlib"));
  directory_.write("matplotlib/__init__.py",
                   "import os, signal\nos.kill(os.getpid(), signal.SIGSEGV)\n");
  ScopedEnvironment path("PYTHONPATH", directory_.file(""));
  expect_failure(compare({kData + "/trace.csv", kData + "/trace.csv", "--plot", output_}),
                 {"plot_compare.py was killed by signal 11 (Segmentation fault)"});
}

TEST_F(PlotCommand, CompareDrawsBothTracesTheirDifferenceAndTheLag) {
  const ProcessResult result =
      compare({kData + "/trace.csv", kData + "/trace.csv", "--plot", output_});
  ASSERT_EQ(result.exit_code, 0) << result.error_output;
  EXPECT_EQ(png_size(output_), (PixelSize{1400, 900}));
  const Ink drawn = ink({kRed, kBlue});
  EXPECT_GT(drawn.colours[0], 0.0005);
  EXPECT_GT(drawn.colours[1], 0.0002);
  EXPECT_GT(drawn.inked, 0.02);
}

TEST_F(PlotCommand, CompareRejectsANonPngPlotBeforeComparing) {
  const std::string report = directory_.file("report.json");
  output_ = directory_.file("cmp.jpg");
  expect_failure(
      compare({kData + "/trace.csv", kData + "/trace.csv", "-o", report, "--plot", output_}),
      {"cmp.jpg", ".png"});
  EXPECT_FALSE(fs::exists(report));
}

TEST_F(PlotCommand, CompareSaysWhenMatplotlibIsMissingAndLeavesNoScratchFiles) {
  fs::create_directory(directory_.file("matplotlib"));
  directory_.write("matplotlib/__init__.py", "raise ImportError('No module named matplotlib')\n");
  fs::create_directory(directory_.file("tmp"));
  ScopedEnvironment path("PYTHONPATH", directory_.file(""));
  ScopedEnvironment temporary("TMPDIR", directory_.file("tmp"));
  expect_failure(compare({kData + "/trace.csv", kData + "/trace.csv", "--plot", output_}),
                 {"matplotlib is not available"});
  EXPECT_TRUE(fs::is_empty(directory_.file("tmp")));  // the aligned traces are removed
}

// A column per instant, the side view above the top view, each view 3.4 in (340 px) square.
TEST_F(PlotCommand, PlotFramesDrawsBothViewsAtEachInstant) {
  const std::string frames = write_frames();
  ProcessResult result = plot_frames({frames, "-o", output_, "--times", "0,0.1"});
  ASSERT_EQ(result.exit_code, 0) << result.error_output;
  EXPECT_EQ(png_size(output_), (PixelSize{680, 720}));
  EXPECT_GT(ink().inked, 0.02);  // pads, object and arms in both views
  // By default, the end of each command's window: the one frame under WAM1-CLOSE.
  result = plot_frames({frames, "-o", output_});
  ASSERT_EQ(result.exit_code, 0) << result.error_output;
  EXPECT_EQ(png_size(output_), (PixelSize{340, 720}));
}

TEST_F(PlotCommand, PlotFramesNamesWhatIsWrongWithItsInput) {
  expect_failure(plot_frames({directory_.file("absent.json"), "-o", output_}),
                 {"absent.json", "does not exist"});
  const std::string cut = directory_.write("cut.json", "{\"format\": ");
  expect_failure(plot_frames({cut, "-o", output_}), {cut + ":1", "not valid JSON"});
  expect_failure(plot_frames({kData + "/fig14.json", "-o", output_}),
                 {"fig14.json", "not a frames file"});
  expect_failure(plot_frames({write_frames(), "-o", output_, "--times", "0,70"}),
                 {"frames.json", "time 70 s is outside the run (0 to 0.1 s)"});
}

TEST_F(PlotCommand, SimulateWritesFramesOnlyForTheBulletPlant) {
  const std::string trace = directory_.file("run.csv"), frames = directory_.file("frames.json");
  expect_failure(cli("simulate", {"--plant", "endpoint", "-o", trace, "--frames", frames}),
                 {"--frames: only the bullet plant"});
  EXPECT_FALSE(fs::exists(trace));
}

}  // namespace
}  // namespace handover::cli
