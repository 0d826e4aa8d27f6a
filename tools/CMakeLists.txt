add_executable(handover
  main.cpp
  command_check.cpp
  command_estimate.cpp
  command_fig14.cpp
  command_simulate.cpp
  config_paths.cpp
)
target_link_libraries(handover PRIVATE handover::properties handover::plants handover::pha
  CLI11::CLI11)
