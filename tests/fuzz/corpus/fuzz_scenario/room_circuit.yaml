# A closed circuit around the room's central table (table x in [2.6, 5], y in [2.5, 3.5]): four
# left turns, the path ends where it starts, heading as it started (worlds/room, 8 m x 6 m).
name: room_circuit
description: A closed circuit around the table of the room; the path ends where it starts.
world: ../worlds/room/room.glb
seed: 6
camera: {width: 640, height: 480, hfov_deg: 60, height_m: 0.45, forward_m: 0.15, pitch_deg: 0}
teach:
  # Corners are quarter circles of 1 m radius (7 points each), as a person drives them.
  waypoints: [[2.0, 1.5], [5.5, 1.5], [5.759, 1.534], [6.0, 1.634], [6.207, 1.793], [6.366, 2.0], [6.466, 2.241], [6.5, 2.5], [6.5, 3.5], [6.466, 3.759], [6.366, 4.0], [6.207, 4.207], [6.0, 4.366], [5.759, 4.466], [5.5, 4.5], [2.0, 4.5], [1.741, 4.466], [1.5, 4.366], [1.293, 4.207], [1.134, 4.0], [1.034, 3.759], [1.0, 3.5], [1.0, 2.5], [1.034, 2.241], [1.134, 2.0], [1.293, 1.793], [1.5, 1.634], [1.741, 1.534], [2.0, 1.5]]
  speed_mps: 0.3
  camera_rate_hz: 15
  lighting: 1.0
repeat:
  start: {x: 2.0, y: 1.55, yaw_deg: 2.0}   # 5 cm left of the taught start, 2 deg off
  speed_mps: 0.08
  turn_speed_mps: 0.05
  camera_rate_hz: 5
  lighting: 1.0
  timeout_s: 600
  lost_timeout_s: 10
pass: {max_lateral_drift_m: 0.07, rms_lateral_drift_m: 0.05, reach_end: true, end_tolerance_m: 0.3}
