#pragma once
// Shared by the fuzz targets: a parser may reject its input with one of the errors that name
// what is wrong (InputError, FormulaError, std::invalid_argument); anything else escaping it
// (another exception, a crash, a sanitizer report) is a bug the fuzzer should stop on.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/error.hpp"

namespace handover::fuzz {

inline std::string as_text(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

template <typename Parse>
void parse_rejecting_politely(Parse&& parse) {
  try {
    parse();
  } catch (const InputError&) {
  } catch (const std::invalid_argument&) {
  }
}

}  // namespace handover::fuzz
