minav_add_test(engine_world_test SOURCES world_test.cpp LIBS minav_engine opencv_imgproc
  opencv_imgcodecs)
