# The CLI is run as a user runs it; run_process.cpp is compiled in to start it without a shell.
handover_test(test_tools
  SOURCES test_command_plot.cpp test_run_process.cpp ${PROJECT_SOURCE_DIR}/tools/run_process.cpp
  LIBRARIES handover::core)
target_compile_definitions(test_tools PRIVATE HANDOVER_CLI="$<TARGET_FILE:handover>")
add_dependencies(test_tools handover)
