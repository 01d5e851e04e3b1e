minav_add_test(engine_render_test SOURCES renderer_test.cpp chunks_test.cpp textures_test.cpp LIBS minav_engine opencv_imgproc
  opencv_imgcodecs)
