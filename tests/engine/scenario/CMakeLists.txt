# Tests of engine/scenario/: scenario files, drift scoring, teach driver, run outputs, plots.
minav_add_test(engine_scenario_test
  SOURCES scenario_load_test.cpp drift_test.cpp teach_driver_test.cpp run_outputs_test.cpp
    plot_run_test.cpp run_plan_test.cpp runner_test.cpp exposure_test.cpp
  LIBS minav_engine nlohmann_json::nlohmann_json)
