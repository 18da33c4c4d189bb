# The CMake package of nspg: `find_package(nspg)` after `cmake --install`, which exports the
# library as nspg::nspg with its include folder (and Eigen, its one public dependency). The
# build tree exports the same target (build/nspgConfig.cmake) for projects built against it.
include(CMakePackageConfigHelpers)
set(NSPG_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/nspg)

install(TARGETS nspg EXPORT nspgTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT nspgTargets NAMESPACE nspg:: DESTINATION ${NSPG_CMAKE_INSTALL_DIR})
export(EXPORT nspgTargets NAMESPACE nspg:: FILE ${CMAKE_BINARY_DIR}/nspgTargets.cmake)

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/nspgConfig.cmake.in
  ${CMAKE_BINARY_DIR}/nspgConfig.cmake INSTALL_DESTINATION ${NSPG_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/nspgConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/nspgConfig.cmake ${CMAKE_BINARY_DIR}/nspgConfigVersion.cmake
  DESTINATION ${NSPG_CMAKE_INSTALL_DIR})
