// Fuzzes the PHA model reader (pha/model.hpp) and the discretisation every accepted model
// goes through next: a model read() accepts must discretise without crashing.
#include "core/config.hpp"
#include "fuzz_input.hpp"
#include "pha/discretisation.hpp"
#include "pha/model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  handover::fuzz::parse_rejecting_politely("fuzz.yaml", [&] {
    const handover::PhaModel model = handover::PhaModel::read(
        handover::ConfigMap::load_text(handover::fuzz::as_text(data, size), "fuzz.yaml"));
    handover::discretise(model);
  });
  return 0;
}
