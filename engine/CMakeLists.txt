# minav_engine: the simulator (physics, rendering, worlds, scenarios). Never includes navigation/.
add_library(minav_engine
  io/tum.cpp)
add_library(minav::engine ALIAS minav_engine)
set_target_properties(minav_engine PROPERTIES EXPORT_NAME engine)
target_include_directories(minav_engine PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(minav_engine PUBLIC minav_core Eigen3::Eigen opencv_core
  PRIVATE opencv_imgproc minav_image_io)
minav_target(minav_engine)

# Each topic folder adds its sources (and its private dependencies) to minav_engine.
add_subdirectory(physics)
add_subdirectory(render)
add_subdirectory(world)
add_subdirectory(scenario)
add_subdirectory(sweep)
