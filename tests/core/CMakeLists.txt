minav_add_test(core_test SOURCES log_test.cpp LIBS minav_core)
minav_add_test(core_camera_test SOURCES camera_intrinsics_test.cpp LIBS minav_core)
