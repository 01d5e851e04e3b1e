# Sources of engine/physics/ (target_sources(minav_engine PRIVATE ...)).
# The simulated Pioneer 3-DX in double-precision Bullet; Bullet stays private (pimpl: no public
# header includes a Bullet header).
target_sources(minav_engine PRIVATE
  pioneer_params.cpp
  drive_model.cpp
  odometry.cpp
  pioneer_robot.cpp
  physics_world.cpp
  placement.cpp
  gauss_seidel_lcp.cpp)
target_link_libraries(minav_engine PRIVATE minav_bullet)
