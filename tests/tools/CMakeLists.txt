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
    COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.validate.${name} PROPERTIES LABELS unit)
endfunction()
minav_validate_test(resolved 0 ARGS scenarios/room.yaml --set camera.width=160
  STDOUT "width: 160\n.*dt_s: 0.004166666666666667")
minav_validate_test(unknown_key 2 ARGS tests/tools/data/typo.yaml
  STDERR "tests/tools/data/typo.yaml:6:3: unknown key 'sped_mps' in repeat \\(expected one of: start, start_offset, speed_mps")
minav_validate_test(bad_set 2 ARGS scenarios/room.yaml --set repeat.speed_mps=fast
  STDERR "--set repeat.speed_mps: expected a number, got 'fast'")
minav_validate_test(missing_world 2 ARGS tests/tools/data/missing_world.yaml --check-files
  STDERR "tests/tools/data/missing_world.yaml:2:1: world: .*tests/tools/data/nowhere.glb does not exist \\(expected a mesh file\\)")
minav_validate_test(missing_world_set 2
  ARGS tests/tools/data/missing_world.yaml --check-files --set world=tests/tools/data
  STDERR "--set world: world: .*tests/tools/data is not a regular file \\(expected a mesh file\\)")
minav_validate_test(directory 2 ARGS scenarios
  STDERR "scenarios: is a directory \\(expected a scenario YAML file\\)")
minav_validate_test(fields 0 ARGS --fields STDOUT "\\| `repeat.lost_timeout_s` \\| number")
# A start pose or a kidnap that puts the robot in a wall or off the floor: refused once the world
# is loaded (--check-files), before a run.
minav_validate_test(start_in_wall 2 ARGS scenarios/room.yaml --check-files
  --set "repeat.start={x: 0.1, y: 1.5, yaw_deg: 0}"
  STDERR "--set repeat.start: repeat.start: the repeat starts at \\(x 0.100 m, y 1.500 m, yaw 0.0 deg\\), but its chassis .* overlaps the world's geometry at .* \\(expected a pose on the world's floor with the robot clear of walls and furniture\\)")
minav_validate_test(start_in_wall_unchecked 0 ARGS scenarios/room.yaml
  --set "repeat.start={x: 0.1, y: 1.5, yaw_deg: 0}" STDOUT "start: {x: 0.1, y: 1.5, yaw_deg: 0}")
minav_validate_test(kidnap_into_wall 2 ARGS scenarios/room.yaml --check-files
  --set "repeat.faults=[{type: kidnap, start_s: 10, dy_m: -1.5}]"
  STDERR "--set repeat.faults: repeat.faults.0: the kidnap is expected to put the robot down at \\(x 1.800 m, y 0.0[0-9]+ m, yaw .* deg\\) \\(the taught path at repeat.speed_mps after start_s, moved by dx_m, dy_m and dyaw_deg\\), but its chassis")
minav_validate_test(fault_field_of_another_type 2 ARGS scenarios/room.yaml
  --set "repeat.faults=[{type: blackout, start_s: 1, duration_s: 1, probability: 0.5}]"
  STDERR "--set repeat.faults: repeat.faults.0.probability: a blackout fault has no 'probability' \\(expected its fields: type, start_s, duration_s, frozen\\)")
minav_validate_test(short_path 2 ARGS scenarios/room.yaml
  --set "teach.waypoints=[[1, 1.5], [1.01, 1.5]]"
  STDERR "--set teach.waypoints: teach.waypoints: the path is 0.010 m long \\(expected longer than teach.goal_tolerance_m")

# A teach that records a single camera frame is refused (exit 2) with the scenario fields to change.
add_test(NAME cli.run.refuses_one_teach_frame
  COMMAND ${CMAKE_COMMAND} -DMINAV=$<TARGET_FILE:minav> -DSUBCOMMAND=run
    "-DARGS=scenarios/room.yaml|--set|camera.width=160|--set|camera.height=120|--set|teach.waypoints=[[1, 1.5], [1.05, 1.5]]|--set|teach.camera_rate_hz=0.2|--no-plots|--quiet|--out|${CMAKE_CURRENT_BINARY_DIR}/one_teach_frame"
    -DEXPECT_CODE=2
    "-DEXPECT_STDERR=scenarios/room.yaml: teach: 1 camera frame before the driver reached the end; the mapping needs at least 2"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.run.refuses_one_teach_frame PROPERTIES LABELS unit)

# minav run refuses bad input with exit 2 before it writes anything.
set(_run_out ${CMAKE_CURRENT_BINARY_DIR}/refused_run)
foreach(_case unknown_key missing_world bad_set)
  if(_case STREQUAL unknown_key)
    set(_args tests/tools/data/typo.yaml)
    set(_stderr "tests/tools/data/typo.yaml:6:3: unknown key 'sped_mps' in repeat")
  elseif(_case STREQUAL missing_world)
    set(_args tests/tools/data/missing_world.yaml)
    set(_stderr "missing_world.yaml:2:1: world: .*nowhere.glb does not exist")
  else()
    set(_args scenarios/room.yaml --set camera.width=ten)
    set(_stderr "--set camera.width: expected an integer")
  endif()
  list(APPEND _args --out ${_run_out}/${_case})
  list(JOIN _args "|" _joined)
  add_test(NAME cli.run.refuses_${_case}
    COMMAND ${CMAKE_COMMAND} -DMINAV=$<TARGET_FILE:minav> -DSUBCOMMAND=run "-DARGS=${_joined}"
      -DEXPECT_CODE=2 "-DEXPECT_STDERR=${_stderr}" -DEXPECT_ABSENT=${_run_out}/${_case}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.run.refuses_${_case} PROPERTIES LABELS unit)
endforeach()

# An earlier run's folder: kept as it was by a run refused for bad input found after the world
# loads or the teach runs, replaced by a run that starts (one that ends early leaves none of the
# earlier run's files it does not write).
add_test(NAME cli.run.keeps_or_replaces_an_earlier_run
  COMMAND ${CMAKE_COMMAND} -DMINAV=$<TARGET_FILE:minav> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/earlier_run
    -DNOT_A_WORLD=${PROJECT_SOURCE_DIR}/tests/tools/data/typo.yaml
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_folder.cmake
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.run.keeps_or_replaces_an_earlier_run PROPERTIES LABELS unit)

# minav register: success on an image pair, exit 2 naming the file on unreadable or mismatched input.
set(_reg_data ${PROJECT_SOURCE_DIR}/tests/data)
add_test(NAME cli_register_ok COMMAND ${CMAKE_COMMAND} -DMINAV=$<TARGET_FILE:minav>
  -DA=${_reg_data}/photo_coffee.png -DB=${_reg_data}/photo_coffee.png -DEXPECT=0 -DSELF=ON
  -DEXPECT_CONVERGED=true -P ${CMAKE_CURRENT_SOURCE_DIR}/register_cli.cmake)
# A uniform image: exit 0 (valid input), but no maximum to find, so not converged.
foreach(_pair "uniform_gray_coffee_size;photo_coffee" "photo_coffee;uniform_gray_coffee_size")
  list(GET _pair 0 _a)
  list(GET _pair 1 _b)
  add_test(NAME cli_register_uniform_${_a}_to_${_b} COMMAND ${CMAKE_COMMAND}
    -DMINAV=$<TARGET_FILE:minav> -DA=${_reg_data}/${_a}.png -DB=${_reg_data}/${_b}.png -DEXPECT=0
    -DEXPECT_CONVERGED=false -P ${CMAKE_CURRENT_SOURCE_DIR}/register_cli.cmake)
  set_tests_properties(cli_register_uniform_${_a}_to_${_b} PROPERTIES LABELS unit)
endforeach()
add_test(NAME cli_register_unreadable COMMAND ${CMAKE_COMMAND} -DMINAV=$<TARGET_FILE:minav>
  -DA=${_reg_data}/photo_coffee.png -DB=${_reg_data}/missing.png -DEXPECT=2
  -P ${CMAKE_CURRENT_SOURCE_DIR}/register_cli.cmake)
add_test(NAME cli_register_size_mismatch COMMAND ${CMAKE_COMMAND} -DMINAV=$<TARGET_FILE:minav>
  -DA=${_reg_data}/photo_coffee.png -DB=${_reg_data}/small_coffee_64x48.png -DEXPECT=2
  -P ${CMAKE_CURRENT_SOURCE_DIR}/register_cli.cmake)
set_tests_properties(cli_register_ok cli_register_unreadable cli_register_size_mismatch
  PROPERTIES LABELS unit)
# Out-of-range options of map and register: exit 2, the error names the flag and its range.
set(_flag_out ${CMAKE_CURRENT_BINARY_DIR}/refused_flags)
foreach(_case map_bins map_levels map_every map_nmi register_bins register_levels)
  if(_case STREQUAL map_bins)
    set(_args map ${_reg_data}/photo_coffee.png ${_reg_data}/photo_coffee.png --bins 100)
    set(_stderr "--bins: Value 100 not in range 2 to 64")
  elseif(_case STREQUAL map_levels)
    set(_args map ${_reg_data}/photo_coffee.png ${_reg_data}/photo_coffee.png --levels 12)
    set(_stderr "--levels: Value 12 not in range 1 to 8")
  elseif(_case STREQUAL map_every)
    set(_args map ${_reg_data}/photo_coffee.png ${_reg_data}/photo_coffee.png --every 0)
    set(_stderr "--every: Value 0 not in range 1 to")
  elseif(_case STREQUAL map_nmi)
    set(_args map ${_reg_data}/photo_coffee.png ${_reg_data}/photo_coffee.png --nmi-threshold 1)
    set(_stderr "--nmi-threshold: Value 1 not in \\(0, 1\\)")
  elseif(_case STREQUAL register_bins)
    set(_args register ${_reg_data}/photo_coffee.png ${_reg_data}/photo_coffee.png --bins 65)
    set(_stderr "--bins: Value 65 not in range 2 to 64")
  else()
    set(_args register ${_reg_data}/photo_coffee.png ${_reg_data}/photo_coffee.png --levels 0)
    set(_stderr "--levels: Value 0 not in range 1 to 8")
  endif()
  list(POP_FRONT _args _sub)
  if(_sub STREQUAL map)
    list(APPEND _args --out ${_flag_out}/${_case})
  endif()
  list(JOIN _args "|" _joined)
  string(REGEX REPLACE "^[a-z]+_" "" _flag ${_case})
  add_test(NAME cli.${_sub}.refuses_${_flag}
    COMMAND ${CMAKE_COMMAND} -DMINAV=$<TARGET_FILE:minav> -DSUBCOMMAND=${_sub} "-DARGS=${_joined}"
      -DEXPECT_CODE=2 "-DEXPECT_STDERR=${_stderr}" -DEXPECT_ABSENT=${_flag_out}/${_case}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
  set_tests_properties(cli.${_sub}.refuses_${_flag} PROPERTIES LABELS unit)
endforeach()
# A mistyped command is named, with the commands there are.
add_test(NAME cli.unknown_command
  COMMAND ${CMAKE_COMMAND} -DMINAV=$<TARGET_FILE:minav> -DSUBCOMMAND=rnu "-DARGS=scenarios/room.yaml"
    -DEXPECT_CODE=2
    "-DEXPECT_STDERR=unknown command 'rnu' \\(expected one of: drive, render, register, map, localize, run, validate, sweep\\)"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.unknown_command PROPERTIES LABELS unit)

# An option where --out's value should be is not taken as the path (CLI11 would take it).
add_test(NAME cli.run.refuses_an_option_as_out
  COMMAND ${CMAKE_COMMAND} -DMINAV=$<TARGET_FILE:minav> -DSUBCOMMAND=run
    "-DARGS=scenarios/room.yaml|--out|--quiet" -DEXPECT_CODE=2
    "-DEXPECT_STDERR=--out: expected a path, got the option '--quiet'"
    -DEXPECT_ABSENT=${PROJECT_SOURCE_DIR}/--quiet -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.run.refuses_an_option_as_out PROPERTIES LABELS unit)
minav_add_test(tools_render_command_test SOURCES render_command_test.cpp LIBS opencv_core
  opencv_imgcodecs)
add_dependencies(tools_render_command_test minav)

# minav map / minav localize on a folder of views cut from the navigation test panorama.
minav_add_test(cli_map_localize_test SOURCES map_localize_cli_test.cpp
  LIBS minav_navigation opencv_imgcodecs nlohmann_json::nlohmann_json)
add_dependencies(cli_map_localize_test minav)

# Formats other than PNG and JPEG go through OpenCV's imgcodecs, loaded at run time.
add_test(NAME cli.image_formats.bmp_through_imgcodecs
  COMMAND ${CMAKE_COMMAND} -DMINAV=$<TARGET_FILE:minav>
    -DWORLD=${PROJECT_SOURCE_DIR}/worlds/room/room.glb
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bmp_formats
    -P ${CMAKE_CURRENT_SOURCE_DIR}/fallback_codecs.cmake)
set_tests_properties(cli.image_formats.bmp_through_imgcodecs PROPERTIES LABELS unit)
add_test(NAME cli.startup.no_renderer_library
  COMMAND ${CMAKE_COMMAND} -DMINAV=$<TARGET_FILE:minav> -DOBJDUMP=${CMAKE_OBJDUMP}
    -DWORLD=${PROJECT_SOURCE_DIR}/worlds/room/room.glb
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/startup_libraries
    -P ${CMAKE_CURRENT_SOURCE_DIR}/startup_libraries.cmake)
set_tests_properties(cli.startup.no_renderer_library PROPERTIES LABELS unit)

# minav sweep: bad input refused with exit 2 before anything is written or run.
set(_sweep_out ${CMAKE_CURRENT_BINARY_DIR}/refused_sweeps)
foreach(_case typo bad_axis no_file)
  if(_case STREQUAL typo)
    set(_args tests/tools/data/sweep_typo.yaml)
    set(_stderr "tests/tools/data/sweep_typo.yaml:5:1: unknown key 'pas' in the top level \\(expected one of: name, description, scenarios")
  elseif(_case STREQUAL bad_axis)
    set(_args tests/tools/data/sweep_bad_axis.yaml)
    set(_stderr "sweep_bad_axis.yaml:5:32: '0' is not an item of repeat.walkers \\(it has 0 items\\) \\(in the sweep's task .*room.yaml, repeat.lighting=0.6, repeat.walkers.0.speed_mps=0.5\\)")
  else()
    set(_args tests/tools/data/no_such_sweep.yaml)
    set(_stderr "tests/tools/data/no_such_sweep.yaml: no such file \\(expected a sweep YAML file\\)")
  endif()
  list(APPEND _args --out ${_sweep_out}/${_case})
  list(JOIN _args "|" _joined)
  add_test(NAME cli.sweep.refuses_${_case}
    COMMAND ${CMAKE_COMMAND} -DMINAV=$<TARGET_FILE:minav> -DSUBCOMMAND=sweep "-DARGS=${_joined}"
      -DEXPECT_CODE=2 "-DEXPECT_STDERR=${_stderr}" -DEXPECT_ABSENT=${_sweep_out}/${_case}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.sweep.refuses_${_case} PROPERTIES LABELS unit)
endforeach()
add_test(NAME cli.sweep.task_of_no_folder
  COMMAND ${CMAKE_COMMAND} -DMINAV=$<TARGET_FILE:minav> -DSUBCOMMAND=sweep
    "-DARGS=task|${_sweep_out}/none|0" -DEXPECT_CODE=2
    "-DEXPECT_STDERR=none/sweep.json: no such file \\(expected the manifest of a sweep folder"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
set_tests_properties(cli.sweep.task_of_no_folder PROPERTIES LABELS unit)

# minav sweep end to end on this machine: determinism across --jobs and task order, the report
# against metrics.json, --resume, crashed / hung / refused tasks, Ctrl-C.
add_test(NAME cli.sweep.local
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_local.sh $<TARGET_FILE:minav> ${PROJECT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/sweep_local)
set_tests_properties(cli.sweep.local PROPERTIES LABELS sweep TIMEOUT 600)

# The report page in headless Chromium: it loads without errors and shows its tables.
add_test(NAME cli.sweep.report_page
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_page.sh $<TARGET_FILE:minav> ${PROJECT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/sweep_page)
set_tests_properties(cli.sweep.report_page PROPERTIES LABELS sweep TIMEOUT 300)

# minav sweep --backend slurm on a private single-node cluster started by the test itself; its
# merged result equals the local backend's.
add_test(NAME cli.sweep.slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_slurm.sh $<TARGET_FILE:minav> ${PROJECT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/sweep_slurm)
set_tests_properties(cli.sweep.slurm PROPERTIES LABELS "sweep;slurm" TIMEOUT 600)

# World files Z up or in millimetres, declared in the scenario: the same world, the same run.
minav_add_test(tools_world_import_test SOURCES world_import_test.cpp
  LIBS minav_engine minav_image_io opencv_core)
target_compile_definitions(tools_world_import_test PRIVATE MINAV_EXE="$<TARGET_FILE:minav>")
add_dependencies(tools_world_import_test minav)

# The generated world family: reproducible from its seeds, every world loads as declared.
add_test(NAME worldgen.family_ci
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/family_generate.sh $<TARGET_FILE:minav>
    ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/family_generate)
set_tests_properties(worldgen.family_ci PROPERTIES LABELS worldgen TIMEOUT 600)

# The generated family with the default navigation: its sweep's rule holds, and a camera black
# for 5 s on a straight and at a turn of three worlds ends in no collision.
add_test(NAME worldgen.family_ci_runs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/family_ci_runs.sh $<TARGET_FILE:minav>
    ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/family_ci_runs)
set_tests_properties(worldgen.family_ci_runs PROPERTIES LABELS worldgen TIMEOUT 1200)

# The field reference in docs/ is the loader's own table.
add_test(NAME docs.scenario_fields
  COMMAND ${CMAKE_COMMAND} -DMINAV=$<TARGET_FILE:minav> -DDOC=${PROJECT_SOURCE_DIR}/docs/scenarios.md
    -P ${CMAKE_CURRENT_SOURCE_DIR}/doc_fields.cmake)
set_tests_properties(docs.scenario_fields PROPERTIES LABELS unit)

# Every YAML example in README.md and docs/*.md loads (scenarios with validate --check-files,
# sweep files with sweep --dry-run; blocks marked <!-- fragment --> are skipped).
add_test(NAME docs.doc_examples
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/doc_examples.sh $<TARGET_FILE:minav> ${PROJECT_SOURCE_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/doc_examples)
set_tests_properties(docs.doc_examples PROPERTIES LABELS unit)

# The README's scenario example, run as printed (640 x 480), passes its thresholds.
add_test(NAME scenario.readme_example
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/doc_examples.sh --run $<TARGET_FILE:minav>
    ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/readme_example)
set_tests_properties(scenario.readme_example PROPERTIES LABELS scenario TIMEOUT 600)
