# The minav CLI: where engine/ and navigation/ meet.
add_executable(minav
  main.cpp
  json_output.cpp
  register_command.cpp
  image_sequence.cpp
  map_command.cpp
  localize_command.cpp)
target_include_directories(minav PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(minav PRIVATE minav_engine minav_navigation CLI11::CLI11
  nlohmann_json::nlohmann_json opencv_imgcodecs)
minav_target(minav)
