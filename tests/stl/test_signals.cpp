#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "stl/signals.hpp"
#include "support/input_error.hpp"

namespace handover {
namespace {

SignalTable small_table() {
  SignalTable table({0.0, 0.5, 1.25});
  table.add_numeric("x", {1.0, 2.0, 3.0});
  table.add_mode("mode", {"empty", "WAM2", "both"}, {0, -1, 2});
  table.add_numeric("y", {-1.0, 0.0, 1.0});
  return table;
}

using testing::input_error_message;

TEST(SignalTable, LooksUpColumnsByName) {
  const SignalTable table = small_table();
  EXPECT_EQ(table.size(), 3u);
  EXPECT_EQ(table.times_s()[2], 1.25);
  EXPECT_EQ(table.numeric("y")[0], -1.0);
  EXPECT_EQ(table.mode("mode").indices[1], -1);
  EXPECT_EQ(table.mode("mode").category("both"), 2);
  EXPECT_EQ(table.mode("mode").category("Both"), -1);
  EXPECT_EQ(table.numeric_index("y"), 1);
  EXPECT_EQ(table.numeric_index("mode"), -1);
  EXPECT_EQ(table.mode_index("mode"), 0);
  EXPECT_EQ(table.signal_names(), "x, mode (mode), y");
  EXPECT_EQ(table.mode("mode").category_names(), "empty, WAM2, both");
}

TEST(SignalTable, UnknownNamesListTheKnownOnes) {
  const SignalTable table = small_table();
  EXPECT_EQ(input_error_message([&] { table.numeric("z"); }),
            "signal table: field 'z': unknown numeric signal; known signals: x, mode (mode), y");
  EXPECT_EQ(input_error_message([&] { table.mode("x"); }),
            "signal table: field 'x': unknown mode signal; known signals: x, mode (mode), y");
}

TEST(SignalTable, RejectsBadTimes) {
  EXPECT_EQ(input_error_message([] { SignalTable({}); }),
            "signal table: field 'time': needs at least one sample");
  EXPECT_EQ(input_error_message([] {
              SignalTable({0.0, 1.0, 1.0});
            }),
            "signal table: field 'time': times must increase strictly; 1 at sample 2 follows 1");
  EXPECT_EQ(input_error_message([] {
              SignalTable({0.0, NAN});
            }),
            "signal table: field 'time': sample 1 is not finite");
}

TEST(SignalTable, RejectsBadColumns) {
  SignalTable table({0.0, 1.0});
  table.add_numeric("x", {1.0, 2.0});
  EXPECT_EQ(input_error_message([&] {
              table.add_numeric("x", {1.0, 2.0});
            }),
            "signal table: field 'x': duplicate signal name");
  EXPECT_EQ(input_error_message([&] {
              table.add_mode("x", {"a"}, {0, 0});
            }),
            "signal table: field 'x': duplicate signal name");
  EXPECT_EQ(input_error_message([&] { table.add_numeric("y", {1.0}); }),
            "signal table: field 'y': has 1 samples but there are 2 times");
  EXPECT_EQ(input_error_message([&] {
              table.add_numeric("y", {1.0, INFINITY});
            }),
            "signal table: field 'y': sample 1 is not finite");
  EXPECT_EQ(input_error_message([&] {
              table.add_numeric("force N", {1.0, 2.0});
            }),
            "signal table: field 'force N': signal names must be identifiers "
            "([A-Za-z_][A-Za-z0-9_]*) so formulas can name them");
  EXPECT_EQ(input_error_message([&] {
              table.add_mode("m", {"a", "b"}, {0, 2});
            }),
            "signal table: field 'm': sample 1 has category index 2; expected -1 (unknown) to 1");
  EXPECT_EQ(input_error_message([&] {
              table.add_mode("m", {"a", "a"}, {0, 1});
            }),
            "signal table: field 'm': duplicate category 'a'");
  EXPECT_EQ(input_error_message([&] {
              table.add_mode("m", {""}, {0, 0});
            }),
            "signal table: field 'm': empty category name");
}

TEST(SignalTable, MadeFromATrace) {
  Trace trace;
  for (int i = 0; i < 3; ++i) {
    TraceSample sample;
    sample.time_s = 0.1 * i;
    sample.position_m = {1.0 * i, 2.0, 3.0};
    sample.setpoint2_m = {0.0, 0.0, -1.0 * i};
    if (i > 0) sample.mode = GraspMode::both;
    if (i == 2) sample.command = HandCommand::WAM2_CLOSE;
    trace.samples.push_back(sample);
  }
  trace.add_extra_column("force_N", {4.0, 5.0, 6.0});
  const SignalTable table = make_signal_table(trace);
  EXPECT_EQ(table.times_s(), (std::vector<double>{0.0, 0.1, 0.2}));
  EXPECT_EQ(table.numeric("pos_x"), (std::vector<double>{0.0, 1.0, 2.0}));
  EXPECT_EQ(table.numeric("xd2_z"), (std::vector<double>{0.0, -1.0, -2.0}));
  EXPECT_EQ(table.numeric("force_N")[2], 6.0);
  EXPECT_EQ(table.mode("mode").indices, (std::vector<int>{-1, 2, 2}));
  EXPECT_EQ(table.mode("mode").category_names(), "empty, WAM2, both");
  EXPECT_EQ(table.mode("command").indices, (std::vector<int>{-1, -1, 3}));
  EXPECT_EQ(table.mode("command").category("WAM2-CLOSE"), 3);
}

}  // namespace
}  // namespace handover
