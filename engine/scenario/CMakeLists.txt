# Sources of engine/scenario/ (target_sources(minav_engine PRIVATE ...)).
# Scenario files (strict YAML), teach driver, drift scoring and the run's output files.
target_sources(minav_engine PRIVATE
  scenario.cpp
  scenario_read.cpp
  scenario_checks.cpp
  scenario_write.cpp
  yaml_document.cpp
  polyline.cpp
  drift.cpp
  frame_stats.cpp
  exposure.cpp
  teach_driver.cpp
  run_outputs.cpp
  run_plan.cpp
  camera_sensor.cpp
  faults.cpp
  placement_checks.cpp
  simulated_world.cpp
  runner.cpp)
target_link_libraries(minav_engine PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
