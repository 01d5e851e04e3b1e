# Sources of engine/render/: OpenGL 3.3 core off-screen rendering (OSMesa, optionally EGL).
target_sources(minav_engine PRIVATE
  camera.cpp
  camera_effects.cpp
  chunks.cpp
  gl_context.cpp
  image_stats.cpp
  renderer.cpp
  shaders.cpp
  textures.cpp)
# OSMesa is loaded at run time (dlopen, gl_context.cpp), on first need: linked, the library and its
# LLVM loaded before main() in every command, rendering or not (0.05 s of a 0.08 s start). Only its
# headers here, and its soname, read off the library.
target_include_directories(minav_engine PRIVATE ${OSMESA_INCLUDE_DIRS})
find_library(MINAV_OSMESA_LIBRARY NAMES OSMesa HINTS ${OSMESA_LIBRARY_DIRS} REQUIRED)
execute_process(COMMAND ${CMAKE_OBJDUMP} -p ${MINAV_OSMESA_LIBRARY}
  OUTPUT_VARIABLE _minav_osmesa_dump ERROR_QUIET)
if(_minav_osmesa_dump MATCHES "SONAME +([^ \n]+)")
  set(MINAV_OSMESA_SONAME "${CMAKE_MATCH_1}")
else()
  set(MINAV_OSMESA_SONAME "${MINAV_OSMESA_LIBRARY}")
endif()
message(STATUS "OSMesa, loaded at run time: ${MINAV_OSMESA_SONAME}")
target_compile_definitions(minav_engine PRIVATE MINAV_OSMESA_SONAME="${MINAV_OSMESA_SONAME}")
target_link_libraries(minav_engine PRIVATE ${CMAKE_DL_LIBS})
option(MINAV_WITH_EGL "Offer the EGL surfaceless backend (needs libegl-dev)" ON)
if(MINAV_WITH_EGL AND TARGET PkgConfig::EGL)
  target_link_libraries(minav_engine PRIVATE PkgConfig::EGL)
  target_compile_definitions(minav_engine PRIVATE MINAV_HAVE_EGL=1)
endif()
