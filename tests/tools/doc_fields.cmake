# docs/scenarios.md's field table is what `minav validate --fields` prints.
#   -DMINAV=<exe> -DDOC=<docs/scenarios.md>
execute_process(COMMAND ${MINAV} validate --fields RESULT_VARIABLE code OUTPUT_VARIABLE table)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "minav validate --fields exited ${code}")
endif()
file(READ ${DOC} doc)
string(FIND "${doc}" "${table}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "${DOC} does not hold the table of `minav validate --fields`; regenerate "
    "it:\n${table}")
endif()
