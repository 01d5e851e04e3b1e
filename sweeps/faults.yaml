# The shipped scenarios at 320 x 240 under each fault of repeat.faults at three strengths
# (docs/faults.md). Every shipped scenario starts on a straight heading +x, so the same faults
# mean the same in each: the kidnaps carry the robot forward along its first straight, and the
# wet strip (slip) lies across the floor at x 1.8-2.6 m, wherever the path crosses it.
#   build/bin/minav sweep sweeps/faults.yaml
name: faults
description: The shipped scenarios at 320 x 240 x seven fault types x three strengths.
scenarios: [../scenarios/*.yaml]
set: {camera.width: 320, camera.height: 240}
grid:
  repeat.faults:
    - [{type: blackout, start_s: 30, duration_s: 2}]
    - [{type: blackout, start_s: 30, duration_s: 5}]
    - [{type: blackout, start_s: 30, duration_s: 10}]
    - [{type: frame_drop, start_s: 0, duration_s: 10000, probability: 0.2}]
    - [{type: frame_drop, start_s: 0, duration_s: 10000, probability: 0.5}]
    - [{type: frame_drop, start_s: 0, duration_s: 10000, probability: 0.8}]
    - [{type: occlusion, start_s: 30, duration_s: 10, fraction: 0.2}]
    - [{type: occlusion, start_s: 30, duration_s: 10, fraction: 0.4}]
    - [{type: occlusion, start_s: 30, duration_s: 10, fraction: 0.6}]
    - [{type: lights_off, start_s: 30, duration_s: 10, lighting: 0.5}]
    - [{type: lights_off, start_s: 30, duration_s: 10, lighting: 0.2}]
    - [{type: lights_off, start_s: 30, duration_s: 10, lighting: 0.0}]
    - [{type: kidnap, start_s: 10, dx_m: 0.5, dy_m: 0.0, dyaw_deg: 0.0}]
    - [{type: kidnap, start_s: 10, dx_m: 1.0, dy_m: 0.0, dyaw_deg: 0.0}]
    - [{type: kidnap, start_s: 10, dx_m: 2.0, dy_m: 0.0, dyaw_deg: 0.0}]
    - [{type: slip, region: [[1.8, -10.0], [2.6, 10.0]], friction: 0.5}]
    - [{type: slip, region: [[1.8, -10.0], [2.6, 10.0]], friction: 0.2}]
    - [{type: slip, region: [[1.8, -10.0], [2.6, 10.0]], friction: 0.05}]
    - [{type: wheel_torque, start_s: 20, duration_s: 20, wheel: left, fraction: 0.6}]
    - [{type: wheel_torque, start_s: 20, duration_s: 20, wheel: left, fraction: 0.3}]
    - [{type: wheel_torque, start_s: 20, duration_s: 20, wheel: left, fraction: 0.1}]
task_timeout_s: 3600
