# The plants library; each subfolder adds its sources with target_sources.
find_package(orocos_kdl REQUIRED)

add_library(handover_plants)
add_library(handover::plants ALIAS handover_plants)
target_link_libraries(handover_plants PUBLIC handover::core ${orocos_kdl_LIBRARIES})
target_include_directories(handover_plants PUBLIC ${PROJECT_SOURCE_DIR} ${orocos_kdl_INCLUDE_DIRS})

add_subdirectory(arm)
