# The real WAM2 through Barrett's libbarrett. What needs no libbarrett (readings to trace
# samples, the recorder and the tick the 500 Hz loop runs, hand commands due, the task handoff,
# the driver's config, the simulated WAM's config) is part of handover_plants.
target_sources(handover_plants PRIVATE
  plan_handoff.cpp
  wam_driver_config.cpp
  wam_recording.cpp
  wam_tick.cpp
  simulated_wam/simulated_wam_config.cpp
)

# The libbarrett adapter, barrett_arm.cpp, is built in every configuration, against one of two
# libbarretts: with -DHANDOVER_WITH_LIBBARRETT=ON Barrett's own (GPL-3.0, so handover-wam is
# GPL-3.0: README.md), else the simulated WAM's (simulated_wam/: the subset of libbarrett's API
# the adapter uses, over the two-arm plant), which is what CI builds and tests.
if(HANDOVER_WITH_LIBBARRETT)
  find_package(Barrett CONFIG QUIET)
  if(NOT Barrett_FOUND)
    message(FATAL_ERROR "HANDOVER_WITH_LIBBARRETT is ON but libbarrett was not found (no "
      "barrett-config.cmake). Install libbarrett 3 (https://git.barrett.com/software/libbarrett; "
      "docs/hardware.md) and point -DBarrett_DIR at the directory holding barrett-config.cmake, "
      "or configure with -DHANDOVER_WITH_LIBBARRETT=OFF.")
  endif()
  message(STATUS "WAM driver: against libbarrett from ${Barrett_DIR}; handover-wam is GPL-3.0")
else()
  message(STATUS "WAM driver: against the simulated WAM (plants/wam_driver/simulated_wam); "
    "-DHANDOVER_WITH_LIBBARRETT=ON builds it against Barrett's libbarrett (GPL-3.0)")
  add_subdirectory(simulated_wam)
endif()

# libbarrett 3's headers are C++14 only (dynamic exception specifications): the one file that
# includes them is its own library, compiled as C++14 (barrett_arm.hpp).
add_library(handover_barrett_arm barrett_arm.cpp)
set_target_properties(handover_barrett_arm PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS ON)
target_include_directories(handover_barrett_arm PUBLIC ${PROJECT_SOURCE_DIR})
if(HANDOVER_WITH_LIBBARRETT)
  target_include_directories(handover_barrett_arm SYSTEM PRIVATE ${BARRETT_INCLUDE_DIRS})
  target_link_directories(handover_barrett_arm PUBLIC ${BARRETT_LIBRARY_DIRS})
  target_compile_options(handover_barrett_arm PRIVATE ${BARRETT_DEFINITIONS})
  target_link_libraries(handover_barrett_arm PUBLIC ${BARRETT_LIBRARIES})
else()
  target_link_libraries(handover_barrett_arm PRIVATE handover_simulated_libbarrett)
endif()

# The driver plant over the adapter; its program is tools/wam/ (handover-wam).
add_library(handover_wam_driver wam_driver_plant.cpp)
add_library(handover::wam_driver ALIAS handover_wam_driver)
target_link_libraries(handover_wam_driver PUBLIC handover_barrett_arm handover::plants)
