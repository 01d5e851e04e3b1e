minav_add_test(core_test SOURCES log_test.cpp error_test.cpp LIBS minav_core)
minav_add_test(core_camera_test SOURCES camera_intrinsics_test.cpp LIBS minav_core)
# Checked against OpenCV's imgcodecs, which only the tests link.
if(MINAV_BUILD_SIMULATOR)
  minav_add_test(core_image_file_test SOURCES image_file_test.cpp
    LIBS minav_image_io opencv_imgcodecs assimp::assimp)
endif()
