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

# A run with faults and sensor effects (lost frames, an occlusion over a noisy, blurred camera,
# latency, a kidnap, a slippery patch) twice: every output the same, byte for byte. A short path
# at 160 x 120.
add_test(NAME scenario.deterministic_faults
  COMMAND ${CMAKE_COMMAND} -DMINAV=$<TARGET_FILE:minav>
    -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/room.yaml
    -DWORK_DIR=${PROJECT_BINARY_DIR}/runs/deterministic_faults
    "-DARGS=--set|camera.width=160|--set|camera.height=120|--set|teach.waypoints=[[1, 1.5], [4, 1.5]]|--set|camera.noise_sigma=4|--set|camera.motion_blur=true|--set|camera.latency_s=0.1|--set|repeat.faults=[{type: frame_drop, start_s: 2, duration_s: 6, probability: 0.3}, {type: occlusion, start_s: 9, duration_s: 3, fraction: 0.3}, {type: kidnap, start_s: 14, dy_m: 0.05, dyaw_deg: 2}, {type: slip, region: [[3, 1], [3.5, 2]], friction: 0.2}]|--no-plots|--quiet"
    "-DFILES=repeat.tum|repeat_odom.tum|teach.tum|events.csv|navigation.csv|drift.csv|metrics.json|keyimages/key_0001.png"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_twice.cmake)
set_tests_properties(scenario.deterministic_faults PROPERTIES LABELS scenario TIMEOUT 600)
