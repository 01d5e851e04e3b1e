minav_add_test(navigation_localization_test
  SOURCES initial_localization_test.cpp key_image_switching_test.cpp
  LIBS minav_navigation)
