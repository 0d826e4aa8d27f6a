#include "core/atomic_file.hpp"

#include <cstdio>
#include <filesystem>

#include "core/error.hpp"

namespace handover {

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), temporary_path_(path_ + ".partial") {
  stream_.open(temporary_path_, std::ios::out | std::ios::trunc);
  if (!stream_) throw InputError(path_, 0, "", "cannot open file for writing");
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  stream_.close();
  std::error_code ignored;
  std::filesystem::remove(temporary_path_, ignored);
}

void AtomicFile::commit() {
  stream_.flush();
  stream_.close();
  if (stream_.fail()) throw InputError(path_, 0, "", "write failed (disk full or I/O error)");
  std::error_code error;
  std::filesystem::rename(temporary_path_, path_, error);
  if (error) throw InputError(path_, 0, "", "cannot rename into place: " + error.message());
  committed_ = true;
}

}  // namespace handover
