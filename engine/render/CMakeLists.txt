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
target_link_libraries(minav_engine PRIVATE PkgConfig::OSMESA)
option(MINAV_WITH_EGL "Offer the EGL surfaceless backend (needs libegl-dev)" ON)
if(MINAV_WITH_EGL AND TARGET PkgConfig::EGL)
  target_link_libraries(minav_engine PRIVATE PkgConfig::EGL)
  target_compile_definitions(minav_engine PRIVATE MINAV_HAVE_EGL=1)
endif()
