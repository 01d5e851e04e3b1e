#!/usr/bin/env bash
# The default job of the Quick start: drives the simulated Pioneer 3-DX along an arc and a
# straight line, and plots its ground-truth trajectory. Usage: tools/demo.sh BUILD_DIR
set -euo pipefail
build=${1:-build}
out=runs/drive
mkdir -p "$out"
"$build/bin/minav" drive --v 0.3 --w 0.3 --seconds 20 --out "$out/arc.tum" | tee "$out/arc.json"
/usr/bin/python3 tools/plot/plot_tum.py "$out/arc.tum" --title "minav drive --v 0.3 --w 0.3 --seconds 20" \
  --out "$out/trajectory.png"
echo "demo: wrote $out/arc.tum, $out/arc.json and $out/trajectory.png"
