# Navigation inside a room with dimmed lights at repeat (paper Fig. 6): the path of room.yaml,
# taught at full lighting and repeated with every light at 40 %.
name: room_dimmed
description: Teach at lighting 1.0, repeat at 0.4 (paper Fig. 6).
world: ../worlds/room/room.glb
seed: 2
camera: {width: 640, height: 480, hfov_deg: 60, height_m: 0.45, forward_m: 0.15, pitch_deg: 0}
teach:
  # Corners are quarter circles of 1 m radius (7 points each), as a person drives them.
  waypoints: [[1.0, 1.5], [5.5, 1.5], [5.759, 1.534], [6.0, 1.634], [6.207, 1.793], [6.366, 2.0], [6.466, 2.241], [6.5, 2.5], [6.5, 3.5], [6.466, 3.759], [6.366, 4.0], [6.207, 4.207], [6.0, 4.366], [5.759, 4.466], [5.5, 4.5], [2.0, 4.5]]
  speed_mps: 0.3
  camera_rate_hz: 15
  lighting: 1.0
repeat:
  start: {x: 1.0, y: 1.45, yaw_deg: -1.5}   # 5 cm right of the taught start
  speed_mps: 0.08
  turn_speed_mps: 0.05
  camera_rate_hz: 5
  lighting: 0.4
  timeout_s: 400
  lost_timeout_s: 10
pass: {max_lateral_drift_m: 0.07, rms_lateral_drift_m: 0.05, reach_end: true, end_tolerance_m: 0.3}
