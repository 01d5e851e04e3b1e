minav_add_test(engine_sweep_test SOURCES sweep_spec_test.cpp sweep_report_test.cpp
  LIBS minav_engine nlohmann_json::nlohmann_json)
