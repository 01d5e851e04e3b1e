# minav_navigation: image -> (v, omega). Depends on OpenCV and Eigen only, never on engine/.
add_library(minav_navigation
  navigator.cpp)
add_library(minav::navigation ALIAS minav_navigation)
set_target_properties(minav_navigation PROPERTIES EXPORT_NAME navigation)
target_include_directories(minav_navigation PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/minav>)
find_package(Threads REQUIRED)
target_link_libraries(minav_navigation PUBLIC minav_core Eigen3::Eigen opencv_core opencv_imgproc
  Threads::Threads PRIVATE minav_image_io)
minav_target(minav_navigation)

# Each topic folder adds its sources with target_sources(minav_navigation PRIVATE ...).
add_subdirectory(mi)
add_subdirectory(registration)
add_subdirectory(memory)
add_subdirectory(localization)
add_subdirectory(control)

# The navigator ties memory, localization and control together.
