// AtomicFile: a file appears under its name only when complete, and a failed write (a full
// disk, simulated with a file-size limit) is an error that leaves nothing behind.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <string>

#include "core/atomic_file.hpp"
#include "core/text_file.hpp"
#include "support/input_error.hpp"
#include "support/temp_dir.hpp"

namespace handover {
namespace {

using testing::input_error_message;
using testing::TempDir;

TEST(AtomicFile, AppearsOnlyOnCommit) {
  const TempDir directory;
  const std::string path = directory.file("out.csv");
  {
    AtomicFile file(path);
    file.stream() << "a,b\n1,2\n";
    EXPECT_FALSE(std::filesystem::exists(path));
    file.commit();
  }
  EXPECT_EQ(read_text_file(path), "a,b\n1,2\n");
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
}

TEST(AtomicFile, AbandonedFileLeavesNothing) {
  const TempDir directory;
  const std::string path = directory.file("out.csv");
  { AtomicFile(path).stream() << "half a result"; }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
}

// RLIMIT_FSIZE makes writes past 4 KiB fail with EFBIG, as ENOSPC would on a full disk.
TEST(AtomicFile, FailedWriteIsAnErrorAndLeavesNothing) {
  const TempDir directory;
  const std::string path = directory.file("out.csv");
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto saved_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 4096;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string message = input_error_message([&] {
    AtomicFile file(path);
    for (int line = 0; line < 10000; ++line) file.stream() << line << ",0.125,0.25\n";
    file.commit();
  });
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, saved_handler);
  EXPECT_EQ(message, path + ": write failed (disk full or I/O error)");
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
}

TEST(AtomicFile, MissingDirectoryIsNamed) {
  const TempDir directory;
  const std::string path = directory.file("no_such_dir/out.csv");
  EXPECT_EQ(input_error_message([&] { check_writable(path); }),
            path + ": cannot open file for writing: directory '" + directory.file("no_such_dir") +
                "' does not exist");
}

}  // namespace
}  // namespace handover
