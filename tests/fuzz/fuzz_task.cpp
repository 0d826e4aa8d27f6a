// Fuzzes the task reader (core/task.hpp), building every scenario it declares.
#include "core/task.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  handover::fuzz::parse_rejecting_politely("fuzz.yaml", [&] {
    const handover::TaskConfig config =
        handover::TaskConfig::parse(handover::fuzz::as_text(data, size), "fuzz.yaml");
    for (const std::string& scenario : config.scenario_names()) config.task(scenario);
  });
  return 0;
}
