name: every-key
description: every key of a sweep file
scenarios: [../scenarios/room.yaml, "../scenarios/room_*.yaml"]
seeds: [1, 2, 18446744073709551615]
set: {camera.width: 160, camera.height: 120, lights: [{type: point, position: [1, 0, 2]}]}
grid:
  repeat.start_offset.lateral_m: [-0.05, 0.05]
  repeat.start: [{x: 0, y: 0, yaw_deg: 1}, taught]
pass: {min_success_rate: 0.5}
task_timeout_s: 600
slurm:
  partition: batch
  time_limit: "00:30:00"
  cpus_per_task: 2
  max_parallel: 4
  extra_args: [--mem=2G]
