# sweeps/family-50.yaml with the paper's navigation values (navigation.preset: paper, lambda 1.0)
# in place of minav's defaults. Generate the worlds first:
#   /usr/bin/python3 tools/worldgen/family.py family-50 --out runs/families/family-50
#   build/bin/minav sweep sweeps/family-50-paper.yaml
name: family-50-paper
description: The 50 generated worlds of family-50 at 640 x 480 with the paper's navigation values.
scenarios: [../scenarios/room*.yaml]
task_timeout_s: 3600
set: {navigation.preset: paper}
pass: {min_success_rate: 0.95}
