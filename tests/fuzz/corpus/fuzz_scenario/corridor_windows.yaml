# The windowed corridor (paper Fig. 9, right): taught with the windows at their normal
# brightness, repeated with the outdoor behind them 2.5 times brighter (worlds/corridor_windows:
# 31 m along +x, y in [-1.2, 1.2], windows on the left wall).
name: corridor_windows
description: Windowed corridor, brighter outdoor at repeat (paper Fig. 9).
world: ../worlds/corridor_windows/corridor_windows.glb
seed: 5
camera: {width: 640, height: 480, hfov_deg: 60, height_m: 0.45, forward_m: 0.15, pitch_deg: 0}
teach:
  waypoints: [[1.0, 0.0], [29.5, 0.0]]
  speed_mps: 0.3
  camera_rate_hz: 15
  lighting: 1.0
  emissive_scale: 1.0
repeat:
  start: {x: 1.0, y: 0.05, yaw_deg: -1.0}
  speed_mps: 0.08
  turn_speed_mps: 0.05
  camera_rate_hz: 5
  lighting: 1.0
  emissive_scale: 2.5
  timeout_s: 650
  lost_timeout_s: 10
pass: {max_lateral_drift_m: 0.07, rms_lateral_drift_m: 0.05, reach_end: true, end_tolerance_m: 0.3}
