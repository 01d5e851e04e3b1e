# Every shipped scenario, run end to end (teach, map, repeat, score) and required to pass its
# own thresholds: `ctest -L scenario`, at a reduced resolution (320 x 240; the camera keeps its
# 60 degree field of view), the paper's rates and the full paths.
#
# Every shipped scenario runs in the suite. The determinism test below drives the whole loop on
# the room scenario twice.
set(MINAV_SCENARIO_CI_ARGS --set camera.width=320 --set camera.height=240 --no-plots --quiet)
file(GLOB _scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.yaml)
foreach(_file ${_scenarios})
  get_filename_component(_name ${_file} NAME_WE)
  add_test(NAME scenario.${_name}
    COMMAND $<TARGET_FILE:minav> run ${_file} ${MINAV_SCENARIO_CI_ARGS}
      --out ${PROJECT_BINARY_DIR}/runs/${_name})
  set_tests_properties(scenario.${_name} PROPERTIES LABELS scenario TIMEOUT 1800)
endforeach()

# The same scenario run twice gives the same repeat trajectory, byte for byte.
add_test(NAME scenario.deterministic_repeat
  COMMAND ${CMAKE_COMMAND} -DMINAV=$<TARGET_FILE:minav>
    -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/room.yaml
    -DWORK_DIR=${PROJECT_BINARY_DIR}/runs/deterministic
    "-DARGS=${MINAV_SCENARIO_CI_ARGS}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_twice.cmake)
set_tests_properties(scenario.deterministic_repeat PROPERTIES LABELS scenario TIMEOUT 1800)
