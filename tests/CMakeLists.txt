include(GoogleTest)

# minav_add_test(<name> SOURCES ... [LIBS ...] [LABELS ...]): one GoogleTest executable whose
# tests ctest lists one by one. Labels: unit (default), scenario, install.
function(minav_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    MINAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MINAV_BINARY_DIR="${PROJECT_BINARY_DIR}")
  minav_target(${name})
  set(labels ${ARG_LABELS})
  if(NOT labels)
    set(labels unit)
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "${labels}"
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
endfunction()

add_subdirectory(core)
add_subdirectory(navigation)
if(MINAV_BUILD_SIMULATOR)
  add_subdirectory(engine)
  add_subdirectory(tools)
  add_subdirectory(scenarios)
endif()
add_subdirectory(install)
