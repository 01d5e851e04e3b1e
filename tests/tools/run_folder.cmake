# What a run does to the folder of an earlier run:
# - bad input found only once the world is loaded or the teach has run (a world file no importer
#   reads, a start pose in a wall, a teach with one camera frame) exits 2 and leaves the earlier
#   run's files as they were;
# - a run that starts replaces them: one that ends early (its teach times out, so it neither maps
#   nor repeats) leaves none of the earlier run's key images, navigation or drift files beside its
#   own metrics.json;
# - a key image's name taken by a folder is refused before anything runs, and so is a folder
#   named as the write probe, with the reason;
# - a folder that holds no run (no metrics.json, no scenario.resolved.yaml) keeps its own files.
#   -DMINAV=<exe> -DOUT=<run folder> -DNOT_A_WORLD=<a file that is not a mesh>
set(small scenarios/room.yaml --set camera.width=160 --set camera.height=120
  "--set" "teach.waypoints=[[1, 1.5], [3, 1.5]]" --no-plots --quiet --out ${OUT})
set(earlier keyimages/map.yaml keyimages/key_0000.png navigation.csv drift.csv localization.csv
  teach.tum scenario.resolved.yaml)
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND ${MINAV} run ${small} RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT (code EQUAL 0 OR code EQUAL 1))
  message(FATAL_ERROR "the first run exited ${code}:\n${err}")
endif()
foreach(f IN LISTS earlier)
  if(NOT EXISTS "${OUT}/${f}")
    message(FATAL_ERROR "the first run wrote no ${f}")
  endif()
endforeach()

function(digest_folder result)
  file(GLOB_RECURSE files RELATIVE "${OUT}" "${OUT}/*")
  list(SORT files)
  set(text "")
  foreach(f IN LISTS files)
    file(SHA256 "${OUT}/${f}" h)
    string(APPEND text "${f} ${h}\n")
  endforeach()
  set(${result} "${text}" PARENT_SCOPE)
endfunction()
digest_folder(before)
foreach(bad "--set|world=${NOT_A_WORLD}"
            "--set|teach.waypoints=[[1, 1.5], [1.05, 1.5]]|--set|teach.camera_rate_hz=0.2"
            "--set|repeat.start={x: 0.1, y: 1.5, yaw_deg: 0}")
  string(REPLACE "|" ";" extra "${bad}")
  execute_process(COMMAND ${MINAV} run ${small} ${extra} RESULT_VARIABLE code ERROR_VARIABLE err)
  if(NOT code EQUAL 2)
    message(FATAL_ERROR "'${bad}': exit code ${code}, expected 2:\n${err}")
  endif()
  digest_folder(after)
  if(NOT after STREQUAL before)
    message(FATAL_ERROR "'${bad}' changed the earlier run's files:\nbefore:\n${before}\nafter:\n${after}")
  endif()
endforeach()

execute_process(COMMAND ${MINAV} run ${small} --set teach.timeout_s=0.5
  RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 1)
  message(FATAL_ERROR "the timed-out teach exited ${code}, expected 1:\n${err}")
endif()
file(READ "${OUT}/metrics.json" metrics)
if(NOT metrics MATCHES "\"end_reason\": \"teach timeout\"")
  message(FATAL_ERROR "metrics.json is not the timed-out run's:\n${metrics}")
endif()
foreach(f keyimages/map.yaml keyimages/key_0000.png navigation.csv drift.csv localization.csv)
  if(EXISTS "${OUT}/${f}")
    message(FATAL_ERROR "${f} of the earlier run is still there")
  endif()
endforeach()

# A key image's name taken by a folder is refused before anything runs.
file(MAKE_DIRECTORY "${OUT}/keyimages/map.yaml/in_the_way")
execute_process(COMMAND ${MINAV} run ${small} RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 2 OR NOT err MATCHES "keyimages/map.yaml: is a folder")
  message(FATAL_ERROR "a folder named keyimages/map.yaml: exit code ${code}:\n${err}")
endif()
if(NOT EXISTS "${OUT}/metrics.json")
  message(FATAL_ERROR "the refused run removed the earlier run's metrics.json")
endif()

# The write probe's name taken by a folder: the message says why the folder is not writable.
file(REMOVE_RECURSE "${OUT}/keyimages/map.yaml")
file(MAKE_DIRECTORY "${OUT}/.minav-write-probe")
execute_process(COMMAND ${MINAV} run ${small} RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT code EQUAL 2 OR NOT err MATCHES
   "cannot write in the run folder \\(\\.minav-write-probe: Is a directory\\)")
  message(FATAL_ERROR "a folder named .minav-write-probe: exit code ${code}:\n${err}")
endif()
file(REMOVE_RECURSE "${OUT}/.minav-write-probe")

# A folder that holds no run keeps its own files, even with the names of a run's plots.
set(other "${OUT}_other")
file(REMOVE_RECURSE "${other}")
file(WRITE "${other}/trajectory.png" "the user's own")
string(REPLACE "${OUT}" "${other}" small_other "${small}")
execute_process(COMMAND ${MINAV} run ${small_other} RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT (code EQUAL 0 OR code EQUAL 1))
  message(FATAL_ERROR "the run into a folder of other files exited ${code}:\n${err}")
endif()
if(NOT EXISTS "${other}/trajectory.png")
  message(FATAL_ERROR "a run with --no-plots removed a trajectory.png it did not write")
endif()
