# The minav CLI: where engine/ and navigation/ meet.
add_executable(minav
  main.cpp
  drive_command.cpp
  image_sequence.cpp
  json_output.cpp
  localize_command.cpp
  map_command.cpp
  plotting.cpp
  register_command.cpp
  render_command.cpp
  run_clients.cpp
  run_command.cpp
  sweep_command.cpp
  sweep_local.cpp
  sweep_slurm.cpp
  sweep_supervisor.cpp
  validate_command.cpp)
target_compile_definitions(minav PRIVATE MINAV_PLOT_DIR="${PROJECT_SOURCE_DIR}/tools/plot")
target_include_directories(minav PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(minav PRIVATE minav_engine minav_navigation CLI11::CLI11
  nlohmann_json::nlohmann_json minav_image_io)
minav_target(minav)
