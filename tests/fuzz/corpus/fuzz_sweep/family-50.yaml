# The generated world family family-50: 50 worlds at 640 x 480 (seeds 1000-1049; the first 8
# are family-ci's), covering the shapes x widths x radii x texture richness x palettes x lights
# x walkers x mesh formats (glb, OBJ Y/Z up, metres/millimetres). The worlds are not committed;
# generate them first (about 1.5 min on two cores), then run the sweep:
#   /usr/bin/python3 tools/worldgen/family.py family-50 --out runs/families/family-50
#   build/bin/minav sweep sweeps/family-50.yaml
# `/usr/bin/python3 tools/worldgen/family.py family-50 --list` prints what each world is.
name: family-50
description: The 50 generated worlds of family-50 (tools/worldgen/family.py) at 640 x 480.
scenarios: [../scenarios/room*.yaml]
task_timeout_s: 3600
pass: {min_success_rate: 0.95}
