# Runs one scenario twice into two folders and requires identical output bytes: repeat.tum,
# teach.tum and events.csv, or the files of FILES; metrics.json among them is compared without
# its wall-clock fields.
#   -DMINAV=<exe> -DSCENARIO=<yaml> -DWORK_DIR=<dir> -DARGS=<;- or |-separated extra arguments>
#   [-DFILES=<|-separated file names>]
string(REPLACE "|" ";" ARGS "${ARGS}")
file(REMOVE_RECURSE ${WORK_DIR})
foreach(_run a b)
  execute_process(COMMAND ${MINAV} run ${SCENARIO} ${ARGS} --out ${WORK_DIR}/${_run}
    RESULT_VARIABLE code ERROR_VARIABLE err)
  # 0 (passed) and 1 (failed its thresholds) are both complete runs; determinism is the point.
  if(NOT (code EQUAL 0 OR code EQUAL 1))
    message(FATAL_ERROR "run ${_run} exited ${code}:\n${err}")
  endif()
endforeach()
if(DEFINED FILES)
  string(REPLACE "|" ";" _files "${FILES}")
else()
  set(_files repeat.tum teach.tum events.csv)
endif()
# metrics.json without the lines of wall-clock and CPU time (profile, real-time factors).
set(_timing "\"(wall_time_s|cpu_time_s|real_time_factor|teach|mapping|repeat|total|setup|physics|render|mapping_wait|navigation|mapping_thread|outside_phases)\": (-?[0-9][0-9.e+-]*|null),?")
foreach(_file ${_files})
  if(_file STREQUAL "metrics.json")
    foreach(_run a b)
      file(STRINGS ${WORK_DIR}/${_run}/metrics.json _lines)
      list(FILTER _lines EXCLUDE REGEX "${_timing}")
      string(SHA256 hash_${_run} "${_lines}")
    endforeach()
  else()
    file(SHA256 ${WORK_DIR}/a/${_file} hash_a)
    file(SHA256 ${WORK_DIR}/b/${_file} hash_b)
  endif()
  if(NOT hash_a STREQUAL hash_b)
    message(FATAL_ERROR "${_file} differs between two runs of the same scenario")
  endif()
  file(SIZE ${WORK_DIR}/a/${_file} size)
  message(STATUS "${_file}: ${size} bytes, identical")
endforeach()
