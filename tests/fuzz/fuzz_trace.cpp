// Fuzzes the trace CSV reader (core/trace.hpp).
#include "core/trace.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  handover::fuzz::parse_rejecting_politely(
      "fuzz.csv", [&] { handover::parse_trace(handover::fuzz::as_text(data, size), "fuzz.csv"); });
  return 0;
}
