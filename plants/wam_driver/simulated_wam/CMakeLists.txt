# The simulated libbarrett: its headers (barrett/, C++14 like libbarrett 3's) for the adapter,
# and their definitions over the simulated WAM (C++20, the project's two-arm plant). The
# adapter links it privately: nothing of the project's C++20 interface reaches its C++14 build.
add_library(handover_simulated_libbarrett barrett_api.cpp simulated_wam.cpp)
target_include_directories(handover_simulated_libbarrett PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(handover_simulated_libbarrett PUBLIC Eigen3::Eigen PRIVATE handover::plants)
