#!/usr/bin/env bash
# The generated family family-ci with the default navigation: its sweep passes its own rule (at
# least 95 % of the worlds within the paper's thresholds), and a camera that goes black for 5 s,
# on the first straight and at the first turn of three worlds, never ends in a collision: the
# navigator drives through blind and either passes or ends lost, stopped.
# Usage: family_ci_runs.sh MINAV SOURCE_DIR WORK_DIR
set -euo pipefail
minav=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cd "$src"
fail() { echo "family_ci_runs: FAIL: $*" >&2; exit 1; }
/usr/bin/python3 tools/worldgen/family.py family-ci --out "$work/family" > "$work/generate.log"
status=0
"$minav" sweep "$work/family/sweep.yaml" --no-plots --out "$work/sweep" > "$work/sweep.log" 2>&1 \
  || status=$?
tail -1 "$work/sweep.log"
[ "$status" = 0 ] || { cat "$work/sweep/report.md" >&2 || true; fail "the family-ci sweep exited $status"; }

# Blackout times from each world's taught path: 3 s into the repeat (on the first straight), and
# from 1 s before the robot reaches the first turn (at the straight speed).
mkdir -p "$work/blackout"
for world in f01_lshape_left_60 f02_lshape_right_90 f04_uturn_left_2corner; do
  scenario="$work/family/scenarios/$world.yaml"
  turn_s=$(/usr/bin/python3 - "$scenario" <<'PY'
import math, sys, yaml
s = yaml.safe_load(open(sys.argv[1]))
w = s["teach"]["waypoints"]
travelled = 0.0
heading = math.atan2(w[1][1] - w[0][1], w[1][0] - w[0][0])
for a, b in zip(w, w[1:]):
    h = math.atan2(b[1] - a[1], b[0] - a[0])
    if abs(math.remainder(h - heading, 2 * math.pi)) > 1e-3:
        break
    travelled += math.hypot(b[0] - a[0], b[1] - a[1])
print(round(max(3.0, travelled / s["repeat"]["speed_mps"] - 1.0), 1))
PY
)
  for where in straight turn; do
    start=3.0
    [ "$where" = turn ] && start=$turn_s
    out="$work/blackout/${world}_$where"
    status=0
    "$minav" run "$scenario" --out "$out" --no-plots \
      --set "repeat.faults=[{type: blackout, start_s: $start, duration_s: 5.0}]" \
      > "$out.log" 2>&1 || status=$?
    [ "$status" -le 1 ] || { tail -3 "$out.log" >&2; fail "$world ($where): minav run exited $status"; }
    /usr/bin/python3 - "$out" "$world ($where, black from $start s)" <<'PY'
import csv, json, sys
out, name = sys.argv[1], sys.argv[2]
m = json.load(open(out + "/metrics.json"))
events = list(csv.DictReader(open(out + "/events.csv")))
nav = list(csv.DictReader(open(out + "/navigation.csv")))
def fail(why):
    sys.exit(f"family_ci_runs: FAIL: {name}: {why}")
if m["collisions"] != 0:
    fail(f"{m['collisions']} collision(s)")
if not any(e["event"] == "blind" for e in events):
    fail("the navigator never went blind while the camera was black")
if not m["passed"]:
    if m["end_reason"] != "lost":
        fail(f"failed with end reason {m['end_reason']}")
    if float(nav[-1]["v_mps"]) != 0.0 or float(nav[-1]["omega_radps"]) != 0.0:
        fail("ended lost but not stopped")
verdict = "passed" if m["passed"] else "lost, stopped"
print(f"family_ci_runs: {name}: {verdict}, max drift {100 * m['lateral_drift_m']['max']:.1f} cm")
PY
  done
done
echo "family_ci_runs: all checks passed"
