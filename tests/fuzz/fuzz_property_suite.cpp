// Fuzzes the property suite reader (properties/property_suite.hpp).
#include "fuzz_input.hpp"
#include "properties/property_suite.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  handover::fuzz::parse_rejecting_politely("fuzz.yaml", [&] {
    handover::PropertySuite::load_text(handover::fuzz::as_text(data, size), "fuzz.yaml");
  });
  return 0;
}
