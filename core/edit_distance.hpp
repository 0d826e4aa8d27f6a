#pragma once
// For "did you mean": how many single-letter edits turn one word into another.
#include <cstddef>
#include <string>
#include <vector>

namespace handover {

// Insertions, deletions, substitutions and adjacent swaps (optimal string alignment).
size_t edit_distance(const std::string& a, const std::string& b);

// The known name nearest to `word` if it is near enough to be a typo of it (fewer edits than
// about a third of its letters), else empty; words under four letters get none, as every short
// name is a few edits from any other.
std::string nearest(const std::string& word, const std::vector<std::string>& known);

}  // namespace handover
