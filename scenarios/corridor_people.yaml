# A corridor with people walking past the robot (paper Fig. 9, left): one comes towards the robot
# on its left, one overtakes it on its right.
#
# PLACEHOLDER GEOMETRY: assumes a straight corridor along +x, about 2 m wide, centred on y = 0,
# free from x = -0.5 to x = 13. Fix the waypoints of the robot and the walkers to the final
# worlds/corridor/corridor.glb.
name: corridor_people
description: Corridor with two walkers passing the robot during the repeat (paper Fig. 9).
world: ../worlds/corridor/corridor.glb
seed: 4
camera: {width: 640, height: 480, hfov_deg: 60, height_m: 0.45, forward_m: 0.15, pitch_deg: 0}
teach:
  waypoints: [[0.0, 0.0], [12.0, 0.0]]
  speed_mps: 0.3
  camera_rate_hz: 15
  lighting: 1.0
repeat:
  start: {x: 0.0, y: -0.05, yaw_deg: 1.5}
  speed_mps: 0.08
  turn_speed_mps: 0.05
  camera_rate_hz: 5
  lighting: 1.0
  timeout_s: 400
  lost_timeout_s: 10
  walkers:
    - {waypoints: [[12.5, 0.65], [-0.5, 0.65]], speed_mps: 1.0, loop: false, start_time_s: 20}
    - {waypoints: [[-0.5, -0.65], [12.5, -0.65]], speed_mps: 0.8, loop: false, start_time_s: 60}
navigation: {bins: 8, levels: 3, epsilon: 0.15, lambda: 1.0, h1: 0.7, h2: 0.3}
pass: {max_lateral_drift_m: 0.07, rms_lateral_drift_m: 0.05, reach_end: true, end_tolerance_m: 0.3}
