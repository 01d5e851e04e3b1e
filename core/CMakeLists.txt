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

# minav_image_io: image files. PNG and JPEG through libpng and libjpeg; other formats through
# OpenCV's imgcodecs, loaded at run time on first need (linking it would load its hundred-odd
# libraries at every start of minav).
add_library(minav_image_io image_file.cpp)
add_library(minav::image_io ALIAS minav_image_io)
set_target_properties(minav_image_io PROPERTIES EXPORT_NAME image_io)
target_link_libraries(minav_image_io PUBLIC minav_core opencv_core
  PRIVATE PNG::PNG JPEG::JPEG ${CMAKE_DL_LIBS})
target_compile_definitions(minav_image_io PRIVATE
  MINAV_IMGCODECS_SONAME="$<TARGET_SONAME_FILE_NAME:opencv_imgcodecs>")
minav_target(minav_image_io)
