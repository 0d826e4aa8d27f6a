# libFuzzer targets, one per input parser (HANDOVER_BUILD_FUZZERS; scripts/fuzz.sh runs them).
# The libraries are instrumented by the hardening preset's flags (-fsanitize=fuzzer-no-link,...);
# only the targets link libFuzzer's main.
add_custom_target(fuzzers)
function(handover_fuzzer name)
  add_executable(${name} ${name}.cpp)
  add_dependencies(fuzzers ${name})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

handover_fuzzer(fuzz_trace handover::core)
handover_fuzzer(fuzz_task handover::core)
handover_fuzzer(fuzz_model handover::pha)
handover_fuzzer(fuzz_formula handover::stl)
handover_fuzzer(fuzz_property_suite handover::properties)
handover_fuzzer(fuzz_plant_config handover::plants)
handover_fuzzer(fuzz_import_mapping handover::plants)
handover_fuzzer(fuzz_campaign handover::properties)
target_compile_definitions(fuzz_campaign PRIVATE HANDOVER_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs")
