# minav_core: what every layer shares (error types, the log sink). Depends on nothing.
add_library(minav_core
  camera_intrinsics.cpp
  error.cpp
  log.cpp)
add_library(minav::core ALIAS minav_core)
set_target_properties(minav_core PROPERTIES EXPORT_NAME core)
target_include_directories(minav_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/minav>)
target_compile_features(minav_core PUBLIC cxx_std_20)
minav_target(minav_core)
