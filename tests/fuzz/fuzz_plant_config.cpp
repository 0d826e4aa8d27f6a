// Fuzzes the endpoint plant's config reader (plants/endpoint/endpoint_plant.hpp).
#include "core/config.hpp"
#include "fuzz_input.hpp"
#include "plants/endpoint/endpoint_plant.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  handover::fuzz::parse_rejecting_politely("fuzz.yaml", [&] {
    handover::EndpointPlantConfig::read(
        handover::ConfigMap::load_text(handover::fuzz::as_text(data, size), "fuzz.yaml"));
  });
  return 0;
}
