# A corridor with people walking past the robot (paper Fig. 9, left): one comes towards the robot
# on its left, one overtakes it on its right (worlds/corridor: 30 m along +x, y in [-1.1, 1.1]).
name: corridor_people
description: Corridor with two walkers passing the robot during the repeat (paper Fig. 9).
world: ../worlds/corridor/corridor.glb
seed: 4
camera: {width: 640, height: 480, hfov_deg: 60, height_m: 0.45, forward_m: 0.15, pitch_deg: 0}
teach:
  waypoints: [[1.0, 0.0], [29.0, 0.0]]
  speed_mps: 0.3
  camera_rate_hz: 15
  lighting: 1.0
repeat:
  start: {x: 1.0, y: -0.05, yaw_deg: 1.5}
  speed_mps: 0.08
  turn_speed_mps: 0.05
  camera_rate_hz: 5
  lighting: 1.0
  timeout_s: 600
  lost_timeout_s: 10
  walkers:
    - {waypoints: [[29.5, 0.65], [0.5, 0.65]], speed_mps: 1.0, loop: false, start_time_s: 60}
    - {waypoints: [[0.5, -0.65], [29.5, -0.65]], speed_mps: 0.8, loop: false, start_time_s: 100}
pass: {max_lateral_drift_m: 0.07, rms_lateral_drift_m: 0.05, reach_end: true, end_tolerance_m: 0.3}
