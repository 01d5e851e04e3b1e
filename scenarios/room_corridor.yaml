# From a room into a corridor (paper Fig. 7-8): a path of about 19.5 m with three right-angle
# turns (right out of the room, left into the corridor, left at its end).
#
# PLACEHOLDER GEOMETRY: assumes the room of room.yaml (centred on the origin) with a door in its
# -y wall near x = 3, and a corridor along +x whose centre line is y = -4.5, with a side branch
# going +y at x = 11. Fix the waypoints to the final worlds/room_corridor/room_corridor.glb.
name: room_corridor
description: Room then corridor, about 20 m with right-angle turns (paper Fig. 8).
world: ../worlds/room_corridor/room_corridor.glb
seed: 3
camera: {width: 640, height: 480, hfov_deg: 60, height_m: 0.45, forward_m: 0.15, pitch_deg: 0}
teach:
  waypoints: [[-1.5, 0.0], [3.0, 0.0], [3.0, -4.5], [11.0, -4.5], [11.0, -2.0]]
  speed_mps: 0.3
  camera_rate_hz: 15
  lighting: 1.0
repeat:
  start: {x: -1.5, y: 0.04, yaw_deg: 1.0}
  speed_mps: 0.08
  turn_speed_mps: 0.05
  camera_rate_hz: 5
  lighting: 1.0
  timeout_s: 900
  lost_timeout_s: 15
navigation: {bins: 8, levels: 3, epsilon: 0.15, lambda: 1.0, h1: 0.7, h2: 0.3}
pass: {max_lateral_drift_m: 0.07, rms_lateral_drift_m: 0.05, reach_end: true, end_tolerance_m: 0.3}
