#include "core/atomic_file.hpp"

#include <cstdio>
#include <filesystem>

#include "core/error.hpp"

namespace handover {

namespace {

// Why a file cannot be created at `path`, in the words a user needs to fix it.
std::string why_not_writable(const std::filesystem::path& path) {
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored))
    return "is a directory; expected the name of a file to write";
  const std::filesystem::path parent = path.has_parent_path() ? path.parent_path() : ".";
  if (!std::filesystem::exists(parent, ignored))
    return "cannot open file for writing: directory '" + parent.string() + "' does not exist";
  if (!std::filesystem::is_directory(parent, ignored))
    return "cannot open file for writing: '" + parent.string() + "' is not a directory";
  return "cannot open file for writing (permission denied?)";
}

}  // namespace

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), temporary_path_(path_ + ".partial") {
  // Checked first: a directory named like the output would get a .partial file beside it.
  if (std::error_code ignored; std::filesystem::is_directory(path_, ignored))
    throw InputError(path_, 0, "", why_not_writable(path_));
  stream_.open(temporary_path_, std::ios::out | std::ios::trunc);
  if (!stream_) throw InputError(path_, 0, "", why_not_writable(path_));
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  stream_.close();
  std::error_code ignored;
  std::filesystem::remove(temporary_path_, ignored);
}

void check_writable(const std::string& path) { AtomicFile probe(path); }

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
