# libFuzzer targets of minav's loaders (MINAV_FUZZ=ON, clang only; ./dev fuzz builds and runs
# them). Each links the library whose loader it feeds; docs/fuzzing.md describes them.
if(NOT MINAV_BUILD_SIMULATOR)
  message(FATAL_ERROR "MINAV_FUZZ needs MINAV_BUILD_SIMULATOR=ON (the engine's loaders)")
endif()

add_custom_target(fuzz_targets)

# minav_add_fuzz_target(<name> LIBS ...): tests/fuzz/<name>.cpp as a libFuzzer executable.
function(minav_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE MINAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  minav_target(${name})
  add_dependencies(fuzz_targets ${name})
endfunction()

minav_add_fuzz_target(fuzz_scenario LIBS minav_engine)
minav_add_fuzz_target(fuzz_sweep LIBS minav_engine)
minav_add_fuzz_target(fuzz_map LIBS minav_navigation minav_image_io)
minav_add_fuzz_target(fuzz_png LIBS minav_image_io)
minav_add_fuzz_target(fuzz_jpeg LIBS minav_image_io)
minav_add_fuzz_target(fuzz_world LIBS minav_engine minav_image_io)
