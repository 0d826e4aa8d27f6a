#pragma once
// An output file that appears under its name only when complete: written to a temporary file
// beside it and renamed on commit(), so an interrupted run never leaves a file that looks whole.
#include <fstream>
#include <string>

namespace handover {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();  // removes the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return stream_; }
  // Flushes, checks every write succeeded (a full disk shows here) and renames into place.
  void commit();

 private:
  std::string path_;
  std::string temporary_path_;
  std::ofstream stream_;
  bool committed_ = false;
};

// Throws the InputError AtomicFile(path) would, leaving nothing behind: a command checks its
// outputs before its work, so a bad -o fails at once and never after a long run.
void check_writable(const std::string& path);

}  // namespace handover
