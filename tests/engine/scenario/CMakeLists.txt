# Tests of engine/scenario/: scenario files, drift scoring, teach driver, run outputs, plots.
minav_add_test(engine_scenario_test
  SOURCES scenario_load_test.cpp drift_test.cpp teach_driver_test.cpp run_outputs_test.cpp
    plot_run_test.cpp run_plan_test.cpp runner_test.cpp exposure_test.cpp faults_test.cpp
    placement_checks_test.cpp fault_fields_test.cpp
  LIBS minav_engine minav_image_io nlohmann_json::nlohmann_json)
