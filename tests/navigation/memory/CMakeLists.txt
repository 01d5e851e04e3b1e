minav_add_test(navigation_memory_test
  SOURCES key_image_selection_test.cpp map_io_test.cpp zoom_heading_test.cpp
    mi_comparator_pair_test.cpp task_thread_test.cpp
  LIBS minav_navigation opencv_imgcodecs)
minav_add_test(navigation_memory_panorama_test SOURCES panorama_mapping_test.cpp LIBS minav_navigation opencv_imgcodecs)
