# sweeps/family-50.yaml with the auto-exposure camera (camera.exposure: auto) in teach and repeat.
# Generate the worlds first:
#   /usr/bin/python3 tools/worldgen/family.py family-50 --out runs/families/family-50
#   build/bin/minav sweep sweeps/family-50-auto-exposure.yaml
name: family-50-auto-exposure
description: The 50 generated worlds of family-50 at 640 x 480 with the auto-exposure camera.
scenarios: [../scenarios/room*.yaml]
task_timeout_s: 3600
set: {camera.exposure: auto}
pass: {min_success_rate: 0.95}
