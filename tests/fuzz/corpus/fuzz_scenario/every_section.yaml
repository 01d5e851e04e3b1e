#set camera.width=320
#set repeat.start_offset.lateral_m=0.05
#set repeat.walkers.0.speed_mps=0.5
#set lights=[{type: point, position: [1, 0, 2.5]}]
name: every-section
description: every section of a scenario, with --set overrides
world: {file: ../worlds/room/room.obj, up_axis: z, scale: 0.001, two_sided: true}
seed: 18446744073709551615
camera:
  width: 160
  height: 120
  hfov_deg: 60
  exposure: {mode: auto, value: 1.5, target_gray: 110, time_constant_s: 0.5, min: 0.1, max: 8}
teach:
  waypoints: [[0, 0], [3, 0], [3, 2.5]]
  speed_mps: 0.3
  corner_speed_mps: 0.1
  timeout_s: 300
repeat:
  start: {x: 0.1, y: -0.05, yaw_deg: 2}
  start_offset: {forward_m: 0.1, lateral_m: 0, yaw_deg: -3}
  command_delay_frames: 1
  walkers: [{waypoints: [[1, 1]], loop: false, radius_m: 0.3, height_m: 1.7}]
  faults:
    - {type: blackout, start_s: 5, duration_s: 2}
    - {type: blackout, start_s: 10, duration_s: 0.5, frozen: true}
navigation:
  preset: paper
  zoom_in_switching: true
  mapping: {min_normalized_mi: 0.4, max_shift_deg: 4}
physics: {dt_s: 0.002}
lights:
  - {type: spot, position: [1, 1, 2.5], direction: [0, 0, -1], intensity: 2, spot_angle_deg: 30}
pass: {max_lateral_drift_m: 0.1, rms_lateral_drift_m: 0.05, reach_end: false, max_collisions: 2}
