#pragma once
// A whole text file read at once; a file that cannot be read is an InputError naming it.
#include <string>

namespace handover {

std::string read_text_file(const std::string& path);

}  // namespace handover
