# Tests of engine/physics/: the drive chain without Bullet, then the simulated robot.
minav_add_test(engine_physics_drive_model_test SOURCES drive_model_test.cpp LIBS minav_engine)
minav_add_test(engine_physics_world_test SOURCES physics_world_test.cpp LIBS minav_engine)
minav_add_test(engine_physics_robot_motion_test SOURCES robot_motion_test.cpp LIBS minav_engine)
minav_add_test(engine_physics_placement_test SOURCES placement_test.cpp LIBS minav_engine)
# The Gauss-Seidel sweeps of the physics solver, against Bullet's (Bullet's headers: an internal
# test).
minav_add_test(engine_physics_gauss_seidel_lcp_test SOURCES gauss_seidel_lcp_test.cpp
  LIBS minav_engine minav_bullet)
