# sweeps/family-50.yaml repeated faster: 0.2 m/s on straights, 0.125 m/s in turns (the paper's
# ratio of 0.05 to 0.08), the camera and the navigator at 10 Hz. Generate the worlds first:
#   /usr/bin/python3 tools/worldgen/family.py family-50 --out runs/families/family-50
#   build/bin/minav sweep sweeps/family-50-fast.yaml
name: family-50-fast
description: The 50 generated worlds of family-50 at 640 x 480, repeated at 0.2 m/s and 10 Hz.
scenarios: [../scenarios/room*.yaml]
task_timeout_s: 3600
set: {repeat.speed_mps: 0.2, repeat.turn_speed_mps: 0.125, repeat.camera_rate_hz: 10}
pass: {min_success_rate: 0.9}
