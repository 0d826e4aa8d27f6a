#pragma once
// For "did you mean": how many single-letter edits turn one word into another.
#include <cstddef>
#include <string>

namespace handover {

// Insertions, deletions, substitutions and adjacent swaps (optimal string alignment).
size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace handover
