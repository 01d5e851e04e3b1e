minav_add_test(navigation_mi_test SOURCES mutual_information_test.cpp arena_test.cpp zoom_warp_test.cpp
  LIBS minav_navigation
  opencv_imgcodecs)
