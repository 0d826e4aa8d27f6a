# `cmake --install` puts the libraries, their headers, the handover program, the shipped configs
# and plot scripts, and a package config into the prefix, so that another CMake project can
# find_package(handover) and link handover::pha, handover::plants, ... (docs/architecture.md).
include(CMakePackageConfigHelpers)

set(handover_layers core pha stl campaign robot plants simulation properties)
foreach(layer IN LISTS handover_layers)
  set_target_properties(handover_${layer} PROPERTIES EXPORT_NAME ${layer})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${layer}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/handover/${layer}
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
list(TRANSFORM handover_layers PREPEND handover_ OUTPUT_VARIABLE handover_libraries)
install(TARGETS ${handover_libraries} EXPORT handoverTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS handover RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/handover/configs)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tools/plot/ DESTINATION ${CMAKE_INSTALL_DATADIR}/handover/plot
        FILES_MATCHING PATTERN "*.py")

set(handover_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/handover)
install(EXPORT handoverTargets NAMESPACE handover:: DESTINATION ${handover_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/handoverConfig.cmake.in
  ${PROJECT_BINARY_DIR}/handoverConfig.cmake INSTALL_DESTINATION ${handover_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/handoverConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/handoverConfig.cmake ${PROJECT_BINARY_DIR}/handoverConfigVersion.cmake
        DESTINATION ${handover_cmake_dir})
