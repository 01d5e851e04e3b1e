# The generated world family family-ci: 8 worlds at 320 x 240, one of each shape (straight,
# L left, L right, S, U, room loop, room onto a corridor, junction), with varied widths, radii,
# textures, lights, walkers and mesh formats (glb, OBJ Y/Z up, metres/millimetres). The worlds
# are not committed; generate them first (about 15 s), then run the sweep:
#   /usr/bin/python3 tools/worldgen/family.py family-ci --out runs/families/family-ci
#   build/bin/minav sweep sweeps/family-ci.yaml
# `/usr/bin/python3 tools/worldgen/family.py family-ci --list` prints what each world is.
name: family-ci
description: The 8 generated worlds of family-ci (tools/worldgen/family.py) at 320 x 240.
scenarios: [../scenarios/room*.yaml]
task_timeout_s: 1800
pass: {min_success_rate: 0.95}
