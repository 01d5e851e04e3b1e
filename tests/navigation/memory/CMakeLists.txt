minav_add_test(navigation_memory_test
  SOURCES key_image_selection_test.cpp map_io_test.cpp
  LIBS minav_navigation opencv_imgcodecs)
