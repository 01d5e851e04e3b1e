# Tests of the minav CLI (exit codes, JSON output).
minav_add_test(tools_drive_command_test SOURCES drive_command_test.cpp
  LIBS minav_engine nlohmann_json::nlohmann_json)
target_compile_definitions(tools_drive_command_test PRIVATE MINAV_EXE="$<TARGET_FILE:minav>")
add_dependencies(tools_drive_command_test minav)
