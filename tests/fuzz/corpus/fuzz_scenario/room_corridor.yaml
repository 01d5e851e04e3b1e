# From a room into a corridor (paper Fig. 7-8): about 19.6 m with two left turns, out of the
# room through its opening and along the corridor (worlds/room_corridor: room x in [0, 6],
# y in [0, 6]; corridor x in [-8, 8], y in [6, 8.2]).
name: room_corridor
description: Room then corridor, about 20 m with right-angle turns (paper Fig. 8).
world: ../worlds/room_corridor/room_corridor.glb
seed: 3
camera: {width: 640, height: 480, hfov_deg: 60, height_m: 0.45, forward_m: 0.15, pitch_deg: 0}
teach:
  # Corners are quarter circles of 1 m radius (7 points each), as a person drives them.
  waypoints: [[1.0, 3.0], [4.0, 3.0], [4.259, 3.034], [4.5, 3.134], [4.707, 3.293], [4.866, 3.5], [4.966, 3.741], [5.0, 4.0], [5.0, 6.1], [4.966, 6.359], [4.866, 6.6], [4.707, 6.807], [4.5, 6.966], [4.259, 7.066], [4.0, 7.1], [-6.5, 7.1]]
  speed_mps: 0.3
  camera_rate_hz: 15
  lighting: 1.0
repeat:
  start: {x: 1.0, y: 3.04, yaw_deg: 1.0}
  speed_mps: 0.08
  turn_speed_mps: 0.05
  camera_rate_hz: 5
  lighting: 1.0
  timeout_s: 900
  lost_timeout_s: 15
pass: {max_lateral_drift_m: 0.07, rms_lateral_drift_m: 0.05, reach_end: true, end_tolerance_m: 0.3}
