# Runs a minav subcommand and checks its exit code and output.
#   -DMINAV=<exe> -DARGS=<|-separated arguments> -DEXPECT_CODE=<n> -DEXPECT_STDOUT=<regex>
#   -DEXPECT_STDERR=<regex> [-DSUBCOMMAND=validate] [-DEXPECT_ABSENT=<path that must not exist>]
string(REPLACE "|" ";" ARGS "${ARGS}")
if(NOT DEFINED SUBCOMMAND)
  set(SUBCOMMAND validate)
endif()
if(DEFINED EXPECT_ABSENT)
  file(REMOVE_RECURSE "${EXPECT_ABSENT}")
endif()
execute_process(COMMAND ${MINAV} ${SUBCOMMAND} ${ARGS}
  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL EXPECT_CODE)
  message(FATAL_ERROR "exit code ${code}, expected ${EXPECT_CODE}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(DEFINED EXPECT_STDOUT AND NOT out MATCHES "${EXPECT_STDOUT}")
  message(FATAL_ERROR "stdout does not match '${EXPECT_STDOUT}':\n${out}")
endif()
if(DEFINED EXPECT_STDERR AND NOT err MATCHES "${EXPECT_STDERR}")
  message(FATAL_ERROR "stderr does not match '${EXPECT_STDERR}':\n${err}")
endif()
if(DEFINED EXPECT_ABSENT AND EXISTS "${EXPECT_ABSENT}")
  message(FATAL_ERROR "'${EXPECT_ABSENT}' was written although the input was refused")
endif()
