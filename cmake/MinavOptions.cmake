# Compiler warnings and sanitizers, applied to every minav target through minav_project_options.
add_library(minav_project_options INTERFACE)
target_compile_options(minav_project_options INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor>)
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

# minav_target(<target>) gives a target the project's options and repo-rooted includes.
function(minav_target target)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:minav_project_options>)
endfunction()
