#!/usr/bin/env bash
# The default job of the Quick start: runs the room scenario end to end (teach, map, repeat,
# score) and writes its run folder and plots to runs/room/. Usage: tools/demo.sh BUILD_DIR
# Exits 0 when the run completed (whether or not it passed its thresholds: metrics.json and the
# summary line say which), and with minav's code on bad input or an error.
set -uo pipefail
build=${1:-build}
"$build/bin/minav" run scenarios/room.yaml --out runs/room
code=$?
case $code in
  0) echo "demo: the room scenario passed its thresholds; see runs/room/ (metrics.json, *.png)" ;;
  1) echo "demo: the room scenario ran but did not pass its thresholds; see runs/room/ (metrics.json, *.png)" ;;
  *) exit $code ;;
esac
