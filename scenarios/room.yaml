# Navigation inside a room (paper Sect. III, Fig. 5): a straight stretch and a left curve.
#
# PLACEHOLDER GEOMETRY: the waypoints assume a room of about 8 m x 6 m centred on the origin
# (x in [-4, 4], y in [-3, 3]) with free floor along the path. Fix them to the final
# worlds/room/room.glb, then set the thresholds from the measured drift.
name: room
description: Teach and repeat inside a room, same lighting (paper Fig. 5).
world: ../worlds/room/room.glb
seed: 1
camera: {width: 640, height: 480, hfov_deg: 60, height_m: 0.45, forward_m: 0.15, pitch_deg: 0}
teach:
  waypoints: [[-2.5, -1.5], [1.0, -1.5], [2.2, -0.9], [2.6, 0.3], [2.2, 1.5]]
  speed_mps: 0.3
  camera_rate_hz: 15
  lighting: 1.0
repeat:
  start: {x: -2.5, y: -1.45, yaw_deg: 2.0}   # 5 cm left of the taught start, 2 deg off
  speed_mps: 0.08
  turn_speed_mps: 0.05
  camera_rate_hz: 5
  lighting: 1.0
  timeout_s: 400
  lost_timeout_s: 10
navigation: {bins: 8, levels: 3, epsilon: 0.15, lambda: 1.0, h1: 0.7, h2: 0.3}
pass: {max_lateral_drift_m: 0.07, rms_lateral_drift_m: 0.05, reach_end: true, end_tolerance_m: 0.3}
