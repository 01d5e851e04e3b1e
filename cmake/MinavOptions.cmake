# Compiler warnings and sanitizers, applied to every minav target through minav_project_options.
add_library(minav_project_options INTERFACE)
# -Wshadow=local is GCC's; clang (MINAV_FUZZ) has -Wshadow, which also covers it.
target_compile_options(minav_project_options INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wnon-virtual-dtor>
  $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local> $<$<CXX_COMPILER_ID:Clang>:-Wshadow>)
if(MINAV_WERROR)
  target_compile_options(minav_project_options INTERFACE -Werror)
endif()
if(MINAV_SANITIZE)
  target_compile_options(minav_project_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
    # GCC 12 reports false maybe-uninitialized warnings inside libstdc++ (std::regex,
    # std::function) once the sanitizers instrument it.
    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  target_link_options(minav_project_options INTERFACE -fsanitize=address,undefined)
endif()
# Fuzzing (tests/fuzz): every minav target gets libFuzzer's coverage instrumentation and the
# sanitizers; the fuzz targets themselves link libFuzzer (-fsanitize=fuzzer, tests/fuzz).
if(MINAV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MINAV_FUZZ needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
                        "-DCMAKE_CXX_COMPILER=clang++-14, as ./dev fuzz configures it")
  endif()
  target_compile_options(minav_project_options INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  # The conventional macro of fuzzing builds: the PNG reader then ignores damaged checksums.
  target_compile_definitions(minav_project_options INTERFACE
    FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
  target_link_options(minav_project_options INTERFACE -fsanitize=address,undefined)
endif()

# minav_target(<target>) gives a target the project's options and repo-rooted includes.
function(minav_target target)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:minav_project_options>)
endfunction()
