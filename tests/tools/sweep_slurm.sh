#!/usr/bin/env bash
# minav sweep on a real Slurm: a private single-node cluster (tests/slurm/slurm_cluster.sh) in a
# temporary folder, MaxArraySize 2 so that three tasks go as two arrays; the merged result must
# equal the same sweep run with the local backend, byte for byte in each run's repeat.tum.
# Usage: sweep_slurm.sh MINAV SOURCE_DIR WORK_DIR
set -euo pipefail
minav=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cd "$src"
fail() { echo "sweep_slurm: FAIL: $*" >&2; exit 1; }

cluster=$(mktemp -d /tmp/minav-slurm.XXXXXX)
stop_cluster() { tests/slurm/slurm_cluster.sh stop "$cluster" || true; rm -rf "$cluster"; }
trap stop_cluster EXIT
SLURM_TEST_MAX_ARRAY_SIZE=2 tests/slurm/slurm_cluster.sh start "$cluster" > "$work/cluster.env" \
  || fail "the cluster did not start"
# shellcheck disable=SC1090
. "$work/cluster.env"
export SLURM_CONF

sed -e "s|\.\./\.\./\.\./scenarios/room.yaml|$src/scenarios/room.yaml|" \
    -e 's|\[0.6, 1.0\]|[0.6, 0.8, 1.0]|' tests/tools/data/sweep_short.yaml > "$work/three.yaml"

code=0
"$minav" sweep "$work/three.yaml" --backend slurm --wait --out "$work/slurm" --no-plots \
  2> "$work/slurm.err" || code=$?
cat "$work/slurm.err" >&2
[ "$code" = 0 ] || fail "the Slurm sweep exited $code"
[ "$(wc -l < "$work/slurm/slurm/jobs.txt")" = 2 ] || fail "three tasks at MaxArraySize 2 are not two arrays"
grep -q "3 tasks, 3 passed" "$work/slurm.err" || fail "the merged report does not have three passed tasks"
ls "$work"/slurm/slurm/*_*.err > /dev/null || fail "no %A_%a log of an array task"

"$minav" sweep "$work/three.yaml" --out "$work/local" --jobs 2 --no-plots --quiet \
  || fail "the local sweep failed"
for id in $(tail -n +2 "$work/local/summary.csv" | cut -d, -f1); do
  cmp -s "$work/slurm/runs/$id/repeat.tum" "$work/local/runs/$id/repeat.tum" \
    || fail "$id: repeat.tum differs between the Slurm and the local backend"
done
/usr/bin/python3 - "$work/slurm/summary.json" "$work/local/summary.json" <<'PY' \
  || fail "the merged summaries differ (timing aside)"
import json, sys
def strip(path):
    s = json.load(open(path))
    for row in s["rows"]:
        for key in ("wall_time_s", "cpu_time_s", "run_wall_time_s"):
            row.pop(key, None)
    return s
a, b = strip(sys.argv[1]), strip(sys.argv[2])
assert a == b, (a, b)
PY
echo "sweep_slurm: all checks passed"
