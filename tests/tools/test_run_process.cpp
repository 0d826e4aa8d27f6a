#include <gtest/gtest.h>

#include <stdexcept>

#include "tools/run_process.hpp"

namespace handover::cli {
namespace {

TEST(RunProcess, CapturesStderrAndTheExitCode) {
  const ProcessResult result = run_process({"/bin/sh", "-c", "echo oops >&2; exit 3"});
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_EQ(result.error_output, "oops\n");
}

TEST(RunProcess, PassesArgumentsVerbatimWithoutAShell) {
  const std::string tricky = "a b; $(rm -rf x) `y` 'z\"";
  const ProcessResult result = run_process({"/bin/sh", "-c", "printf %s \"$1\" >&2", "sh", tricky});
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_EQ(result.error_output, tricky);
}

TEST(RunProcess, ReportsASignalAs128PlusItsNumber) {
  const ProcessResult killed = run_process({"/bin/sh", "-c", "kill -9 $$"});
  EXPECT_EQ(killed.exit_code, 128 + 9);
  EXPECT_EQ(killed.signal, 9);
  EXPECT_EQ(run_process({"/bin/sh", "-c", "exit 137"}).signal, 0);  // an exit status, no signal
}

TEST(RunProcess, ThrowsWhenTheProgramCannotBeStarted) {
  EXPECT_THROW(run_process({"/nonexistent/program"}), std::runtime_error);
}

}  // namespace
}  // namespace handover::cli
