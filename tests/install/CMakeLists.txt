# Installs minav into a scratch prefix, then builds and runs a tiny project that uses
# find_package(minav) and links minav::navigation, as a robot's own software would.
add_test(NAME install.consumer
  COMMAND ${CMAKE_COMMAND}
    -DMINAV_BUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DSANITIZE=${MINAV_SANITIZE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install.consumer PROPERTIES LABELS install TIMEOUT 600)
