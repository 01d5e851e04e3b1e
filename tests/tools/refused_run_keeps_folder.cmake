# A run refused for bad input that is only found once the world is loaded or the teach has run
# (a world file no importer reads, a teach with one camera frame) exits 2 and leaves the files of
# an earlier run in the same folder as they were.
#   -DMINAV=<exe> -DOUT=<run folder> -DNOT_A_WORLD=<a file that is not a mesh>
set(small scenarios/room.yaml --set camera.width=160 --set camera.height=120
  "--set" "teach.waypoints=[[1, 1.5], [3, 1.5]]" --no-plots --quiet --out ${OUT})
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND ${MINAV} run ${small} RESULT_VARIABLE code ERROR_VARIABLE err)
if(NOT (code EQUAL 0 OR code EQUAL 1))
  message(FATAL_ERROR "the first run exited ${code}:\n${err}")
endif()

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
if(NOT before MATCHES "teach.tum" OR NOT before MATCHES "scenario.resolved.yaml")
  message(FATAL_ERROR "the first run wrote no teach.tum or scenario.resolved.yaml:\n${before}")
endif()

foreach(bad "--set|world=${NOT_A_WORLD}"
            "--set|teach.waypoints=[[1, 1.5], [1.05, 1.5]]|--set|teach.camera_rate_hz=0.2")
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
