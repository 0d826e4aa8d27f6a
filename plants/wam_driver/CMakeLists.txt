# The real WAM2 through Barrett's libbarrett. What needs no libbarrett (readings to trace
# samples, the recorder the 500 Hz loop fills, hand commands due, the task handoff, the
# driver's config) is part of handover_plants, built and tested everywhere. The libbarrett
# adapter (barrett_arm, wam_driver_plant) and its program, handover-wam (tools/wam/), are built only with
# -DHANDOVER_WITH_LIBBARRETT=ON: libbarrett is GPL-3.0, so handover-wam is GPL-3.0
# (README.md); nothing else links it.
target_sources(handover_plants PRIVATE
  plan_handoff.cpp
  wam_driver_config.cpp
  wam_recording.cpp
)

if(NOT HANDOVER_WITH_LIBBARRETT)
  message(STATUS "WAM driver (plants/wam_driver, libbarrett, GPL-3.0): off; enable with -DHANDOVER_WITH_LIBBARRETT=ON")
  return()
endif()

find_package(Barrett CONFIG QUIET)
if(NOT Barrett_FOUND)
  message(FATAL_ERROR "HANDOVER_WITH_LIBBARRETT is ON but libbarrett was not found (no "
    "barrett-config.cmake). Install libbarrett 3 (https://git.barrett.com/software/libbarrett; "
    "docs/hardware.md) and point -DBarrett_DIR at the directory holding barrett-config.cmake, "
    "or configure with -DHANDOVER_WITH_LIBBARRETT=OFF.")
endif()
message(STATUS "WAM driver: on, libbarrett from ${Barrett_DIR}; handover-wam is GPL-3.0")

# libbarrett 3's headers are C++14 only (dynamic exception specifications): the one file that
# includes them is its own library, compiled as C++14 (barrett_arm.hpp).
add_library(handover_barrett_arm barrett_arm.cpp)
set_target_properties(handover_barrett_arm PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS ON)
target_include_directories(handover_barrett_arm PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(handover_barrett_arm SYSTEM PRIVATE ${BARRETT_INCLUDE_DIRS})
target_link_directories(handover_barrett_arm PUBLIC ${BARRETT_LIBRARY_DIRS})
target_compile_options(handover_barrett_arm PRIVATE ${BARRETT_DEFINITIONS})
target_link_libraries(handover_barrett_arm PUBLIC ${BARRETT_LIBRARIES})

# The driver plant over the adapter; its program is tools/wam/ (handover-wam).
add_library(handover_wam_driver wam_driver_plant.cpp)
add_library(handover::wam_driver ALIAS handover_wam_driver)
target_link_libraries(handover_wam_driver PUBLIC handover_barrett_arm handover::plants)
