// Fuzzes the column-mapping reader of trace import (plants/replay/trace_import.hpp).
#include "core/config.hpp"
#include "fuzz_input.hpp"
#include "plants/replay/trace_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  handover::fuzz::parse_rejecting_politely("fuzz.yaml", [&] {
    handover::ImportMapping::read(
        handover::ConfigMap::load_text(handover::fuzz::as_text(data, size), "fuzz.yaml"));
  });
  return 0;
}
