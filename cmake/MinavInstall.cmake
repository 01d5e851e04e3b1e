# Installs the libraries, their headers and a CMake package so that another project can
# find_package(minav) and link minav::navigation without the simulator. The engine is not
# exported: it exists to drive the CLI, and its dependencies (Bullet, OSMesa) are no concern of a
# robot's own software.
include(CMakePackageConfigHelpers)

set(MINAV_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/minav)
set(_minav_install_targets minav_core minav_image_io minav_navigation)

install(TARGETS ${_minav_install_targets} EXPORT minavTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/minav)

# Headers keep their repo-rooted paths: #include "navigation/mi/mutual_information.hpp".
foreach(_dir core navigation)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${_dir} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/minav
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
if(MINAV_BUILD_SIMULATOR)
  install(TARGETS minav RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

install(EXPORT minavTargets NAMESPACE minav:: DESTINATION ${MINAV_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/minavConfig.cmake.in
  ${PROJECT_BINARY_DIR}/minavConfig.cmake INSTALL_DESTINATION ${MINAV_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/minavConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/minavConfig.cmake ${PROJECT_BINARY_DIR}/minavConfigVersion.cmake
  DESTINATION ${MINAV_INSTALL_CMAKEDIR})
