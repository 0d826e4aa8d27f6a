#pragma once
// Reading a whole input file as text, with one clear InputError for each way that can fail.
#include <string>

namespace handover {

// The file's contents; throws InputError naming the file when it is missing, a directory,
// unreadable or fails while reading.
std::string read_text_file(const std::string& path);

}  // namespace handover
