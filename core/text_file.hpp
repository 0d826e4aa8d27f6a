#pragma once
// Reading a whole input file as text, with one clear InputError for each way that can fail, and
// finding the files a config names relative to itself.
#include <string>

namespace handover {

// The file's contents; throws InputError naming the file when it is missing, a directory,
// unreadable or fails while reading.
std::string read_text_file(const std::string& path);

// `relative` as named inside the file `file`: relative to that file's folder, unless absolute.
std::string path_beside(const std::string& file, const std::string& relative);

}  // namespace handover
