# Tests of the minav CLI (exit codes, JSON output).
minav_add_test(tools_drive_command_test SOURCES drive_command_test.cpp
  LIBS minav_engine nlohmann_json::nlohmann_json)
target_compile_definitions(tools_drive_command_test PRIVATE MINAV_EXE="$<TARGET_FILE:minav>")
add_dependencies(tools_drive_command_test minav)

# minav validate: resolved scenario on stdout, exit 2 with file:line:column or --set on bad input.
function(minav_validate_test name code)
  cmake_parse_arguments(ARG "" "STDOUT;STDERR" "ARGS" ${ARGN})
  list(JOIN ARG_ARGS "|" args)  # ';' would split the add_test command
  set(defs -DMINAV=$<TARGET_FILE:minav> "-DARGS=${args}" -DEXPECT_CODE=${code})
  if(ARG_STDOUT)
    list(APPEND defs "-DEXPECT_STDOUT=${ARG_STDOUT}")
  endif()
  if(ARG_STDERR)
    list(APPEND defs "-DEXPECT_STDERR=${ARG_STDERR}")
  endif()
  add_test(NAME cli.validate.${name}
    COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/validate_cli.cmake
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.validate.${name} PROPERTIES LABELS unit)
endfunction()
minav_validate_test(resolved 0 ARGS scenarios/room.yaml --set camera.width=160
  STDOUT "width: 160\n.*dt_s: 0.004166666666666667")
minav_validate_test(unknown_key 2 ARGS tests/tools/data/typo.yaml
  STDERR "tests/tools/data/typo.yaml:6:3: unknown key 'sped_mps' in repeat \\(expected one of: start, speed_mps")
minav_validate_test(bad_set 2 ARGS scenarios/room.yaml --set repeat.speed_mps=fast
  STDERR "--set repeat.speed_mps: expected a number, got 'fast'")
minav_validate_test(missing_world 2 ARGS tests/tools/data/missing_world.yaml --check-files
  STDERR "scenario 'missing_world': world file .*tests/tools/data/nowhere.glb does not exist")
minav_validate_test(fields 0 ARGS --fields STDOUT "\\| `repeat.lost_timeout_s` \\| number")
