# A run into the folder of an earlier run replaces it: one that ends early (its teach times out,
# so it neither maps nor repeats) leaves none of the earlier run's key images, navigation or
# drift files beside its own metrics.json.
#   -DMINAV=<exe> -DOUT=<run folder>
set(small scenarios/room.yaml --set camera.width=160 --set camera.height=120
  "--set" "teach.waypoints=[[1, 1.5], [3, 1.5]]" --no-plots --quiet --out ${OUT})
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND ${MINAV} run ${small} RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT (code EQUAL 0 OR code EQUAL 1))
  message(FATAL_ERROR "the first run exited ${code}:\n${err}")
endif()
foreach(f keyimages/map.yaml keyimages/key_0000.png navigation.csv drift.csv localization.csv)
  if(NOT EXISTS "${OUT}/${f}")
    message(FATAL_ERROR "the first run wrote no ${f}")
  endif()
endforeach()
execute_process(COMMAND ${MINAV} run ${small} --set teach.timeout_s=0.5
  RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 1)
  message(FATAL_ERROR "the timed-out teach exited ${code}, expected 1:\n${err}")
endif()
file(READ "${OUT}/metrics.json" metrics)
if(NOT metrics MATCHES "\"end_reason\": \"teach timeout\"")
  message(FATAL_ERROR "metrics.json is not the second run's:\n${metrics}")
endif()
foreach(f keyimages/map.yaml keyimages/key_0000.png navigation.csv drift.csv localization.csv)
  if(EXISTS "${OUT}/${f}")
    message(FATAL_ERROR "${f} of the earlier run is still there")
  endif()
endforeach()
