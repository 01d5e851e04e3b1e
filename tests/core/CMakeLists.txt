minav_add_test(core_test SOURCES log_test.cpp LIBS minav_core)
