# Runs one scenario twice into two folders and requires identical repeat.tum bytes.
#   -DMINAV=<exe> -DSCENARIO=<yaml> -DWORK_DIR=<dir> -DARGS=<;-separated extra arguments>
file(REMOVE_RECURSE ${WORK_DIR})
foreach(_run a b)
  execute_process(COMMAND ${MINAV} run ${SCENARIO} ${ARGS} --out ${WORK_DIR}/${_run}
    RESULT_VARIABLE code ERROR_VARIABLE err)
  # 0 (passed) and 1 (failed its thresholds) are both complete runs; determinism is the point.
  if(NOT (code EQUAL 0 OR code EQUAL 1))
    message(FATAL_ERROR "run ${_run} exited ${code}:\n${err}")
  endif()
endforeach()
foreach(_file repeat.tum teach.tum events.csv)
  file(SHA256 ${WORK_DIR}/a/${_file} hash_a)
  file(SHA256 ${WORK_DIR}/b/${_file} hash_b)
  if(NOT hash_a STREQUAL hash_b)
    message(FATAL_ERROR "${_file} differs between two runs of the same scenario")
  endif()
  file(SIZE ${WORK_DIR}/a/${_file} size)
  message(STATUS "${_file}: ${size} bytes, identical")
endforeach()
