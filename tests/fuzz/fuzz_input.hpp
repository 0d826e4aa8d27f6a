#pragma once
// Shared by the fuzz targets: a parser may reject its input with one of the errors that say
// where the input is wrong (an InputError naming a file, a FormulaError with its position, a
// std::invalid_argument whose message names the input); a rejection that does not say where,
// another exception, a crash or a sanitizer report is a bug the fuzzer should stop on.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "core/error.hpp"

namespace handover::fuzz {

inline std::string as_text(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

inline void require_location(bool says_where, const char* message) {
  if (says_where) return;
  std::fprintf(stderr, "a rejection that does not say where the input is wrong: %s\n", message);
  std::abort();
}

// `input` is the name the fuzzed text is parsed under.
template <typename Parse>
void parse_rejecting_politely(const std::string& input, Parse&& parse) {
  try {
    parse();
  } catch (const InputError& error) {
    require_location(!error.file().empty(), error.what());
  } catch (const std::invalid_argument& error) {
    require_location(std::string(error.what()).find(input) != std::string::npos, error.what());
  }
}

}  // namespace handover::fuzz
