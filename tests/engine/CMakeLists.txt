minav_add_test(engine_io_test SOURCES io/tum_test.cpp LIBS minav_engine)
add_subdirectory(render)
add_subdirectory(world)
