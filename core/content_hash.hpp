#pragma once
// A 64-bit FNV-1a hash: the same value for the same bytes on every platform and build (unlike
// std::hash), for fingerprints that are stored and compared across runs.
#include <cstdint>
#include <string_view>

namespace handover {

uint64_t content_hash(std::string_view bytes);

}  // namespace handover
