cmake_minimum_required(VERSION 3.22)
project(handover VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(HANDOVER_BUILD_TESTS "Build the unit and property tests" ON)
option(HANDOVER_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(HANDOVER_BUILD_FUZZERS "Build the libFuzzer targets in tests/fuzz (clang only)" OFF)
option(HANDOVER_WITH_LIBBARRETT
  "Build the real WAM driver and handover-wam against Barrett's libbarrett (GPL-3.0)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
option(HANDOVER_WARNINGS_AS_ERRORS "Fail the build on a compiler warning (CI turns it on)" OFF)
if(HANDOVER_WARNINGS_AS_ERRORS)
  add_compile_options(-Werror)
endif()
include(GNUInstallDirs)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)

# The Bullet contact plant (Debian: libbullet-dev libbullet-extras-dev); without it the other
# plants build and `--plant bullet` says how to get it.
find_package(Bullet QUIET)
option(HANDOVER_WITH_BULLET "Build the Bullet contact plant (ON when Bullet is found)" ${BULLET_FOUND})
if(HANDOVER_WITH_BULLET AND NOT BULLET_FOUND)
  message(FATAL_ERROR "HANDOVER_WITH_BULLET is ON but Bullet was not found (Debian: apt-get "
                      "install libbullet-dev libbullet-extras-dev); or configure with -DHANDOVER_WITH_BULLET=OFF")
endif()
message(STATUS "Bullet contact plant: ${HANDOVER_WITH_BULLET}")

# MPI spreads a campaign over processes and machines (mpirun -np N handover campaign ...; see
# docs/mpi.md). Debian: libopenmpi-dev openmpi-bin. Only MPI's C API is used.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI COMPONENTS CXX QUIET)
option(HANDOVER_WITH_MPI "Distribute campaigns over MPI ranks (ON when MPI is found)" ${MPI_CXX_FOUND})
if(HANDOVER_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "HANDOVER_WITH_MPI is ON but no MPI for C++ was found (Debian: apt-get "
                      "install libopenmpi-dev openmpi-bin); or configure with -DHANDOVER_WITH_MPI=OFF")
elseif(HANDOVER_WITH_MPI)
  message(STATUS "MPI campaigns: ON (MPI ${MPI_CXX_VERSION}, mpirun ${MPIEXEC_EXECUTABLE})")
else()
  message(STATUS "MPI campaigns: OFF, 'handover campaign' runs in one process (install "
                 "libopenmpi-dev openmpi-bin and configure with -DHANDOVER_WITH_MPI=ON to distribute)")
endif()

# Shipped configs are found here unless the user points elsewhere.
set(HANDOVER_CONFIG_DIR "${CMAKE_SOURCE_DIR}/configs")

# One library per folder, each depending only on the layers below it (docs/architecture.md;
# scripts/check_layers.py enforces it): core ← pha, stl, campaign ← robot ← plants ←
# simulation ← properties ← tools.
add_subdirectory(core)
add_subdirectory(pha)
add_subdirectory(stl)
add_subdirectory(campaign)
add_subdirectory(robot)
add_subdirectory(plants)
add_subdirectory(simulation)
add_subdirectory(properties)
add_subdirectory(tools)

include(cmake/install.cmake)

if(HANDOVER_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(rapidcheck REQUIRED)
  add_subdirectory(tests)
endif()

if(HANDOVER_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(HANDOVER_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HANDOVER_BUILD_FUZZERS needs clang++ (libFuzzer): use the hardening "
                        "preset (scripts/fuzz.sh) or configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_subdirectory(tests/fuzz)
endif()
