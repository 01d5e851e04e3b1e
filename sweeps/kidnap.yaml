# room_corridor with the robot carried 1, 2 or 3 m along its path during the repeat, forward (at
# 120 s, on the last corridor, heading -x) or back (at 150 s), with a little sensor noise so that
# the five seeds differ. The odometry does not see the move; the navigator has to notice that its
# images and its odometry disagree and localize again against the whole memory.
#   build/bin/minav sweep sweeps/kidnap.yaml
name: kidnap
description: room_corridor, the robot carried 1-3 m forward or back along its path, 5 seeds.
scenarios: [../scenarios/room_corridor.yaml]
seeds: [1, 2, 3, 4, 5]
set: {camera.noise_sigma: 2.0}
grid:
  repeat.faults:
    - [{type: kidnap, start_s: 120, dx_m: -1.0, dy_m: 0.0, dyaw_deg: 0.0}]
    - [{type: kidnap, start_s: 120, dx_m: -2.0, dy_m: 0.0, dyaw_deg: 0.0}]
    - [{type: kidnap, start_s: 120, dx_m: -3.0, dy_m: 0.0, dyaw_deg: 0.0}]
    - [{type: kidnap, start_s: 150, dx_m: 1.0, dy_m: 0.0, dyaw_deg: 0.0}]
    - [{type: kidnap, start_s: 150, dx_m: 2.0, dy_m: 0.0, dyaw_deg: 0.0}]
    - [{type: kidnap, start_s: 150, dx_m: 3.0, dy_m: 0.0, dyaw_deg: 0.0}]
task_timeout_s: 3600
pass: {min_success_rate: 0.8}
