#!/usr/bin/env bash
# minav sweep, local backend, end to end on a short sweep of two runs:
#   the same bytes whatever --jobs and the order of the tasks; the report agrees with each
#   run's metrics.json; --resume rewrites nothing; a task killed with SIGKILL, one that hangs
#   past its limit and one whose folder cannot be written are recorded as such while the
#   others finish; Ctrl-C keeps the finished tasks and --resume runs only the rest.
# (The hung task's limit is 15 s so that the other, a 1 s run, finishes within it on a loaded
# machine.)
# Usage: sweep_local.sh MINAV SOURCE_DIR WORK_DIR
set -euo pipefail
minav=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cd "$src"
sweep=tests/tools/data/sweep_short.yaml
py=/usr/bin/python3
fail() { echo "sweep_local: FAIL: $*" >&2; exit 1; }

expect_code() {  # <code> <command...>
  local want=$1; shift
  local got=0
  "$@" > "$work/last.out" 2> "$work/last.err" || got=$?
  [ "$got" = "$want" ] || { cat "$work/last.err" >&2; fail "exit $got, expected $want: $*"; }
}

# 1. Two workers, then one worker with the grid's values in the other order.
expect_code 0 "$minav" sweep "$sweep" --out "$work/a" --jobs 2 --quiet
sed -e "s|\.\./\.\./\.\./scenarios/room.yaml|$src/scenarios/room.yaml|" \
    -e 's|\[0.6, 1.0\]|[1.0, 0.6]|' "$sweep" > "$work/reversed.yaml"
expect_code 0 "$minav" sweep "$work/reversed.yaml" --out "$work/b" --jobs 1 --quiet
first_a=$(sed -n 2p "$work/a/summary.csv" | cut -d, -f1)
first_b=$(sed -n 2p "$work/b/summary.csv" | cut -d, -f1)
[ "$first_a" != "$first_b" ] || fail "the reversed sweep runs its tasks in the same order"
for id in room__repeat.lighting=0.6 room__repeat.lighting=1.0; do
  for f in repeat.tum teach.tum navigation.csv keyimages.csv; do
    cmp -s "$work/a/runs/$id/$f" "$work/b/runs/$id/$f" || fail "$id/$f differs between --jobs 2 and --jobs 1 in another order"
  done
done

# 2. The report's numbers are each run's metrics.json.
"$py" - "$work/a" <<'PY'
import csv, json, os, sys
d = sys.argv[1]
summary = json.load(open(os.path.join(d, "summary.json")))
rows = list(csv.DictReader(open(os.path.join(d, "summary.csv"))))
assert summary["tasks"] == 2 and len(rows) == 2, summary
assert summary["counts"]["passed"] == sum(r["passed"] == "true" for r in rows)
for row, js in zip(rows, summary["rows"]):
    m = json.load(open(os.path.join(d, "runs", row["id"], "metrics.json")))
    assert row["passed"] == ("true" if m["passed"] else "false"), row
    assert row["end_reason"] == m["end_reason"], row
    for key in ("max", "rms", "final"):
        assert float(row["drift_%s_m" % key]) == m["lateral_drift_m"][key], (row, key)
        assert js["lateral_drift_m"][key] == m["lateral_drift_m"][key]
    assert int(row["key_images"]) == m["key_images"]
    assert int(row["collisions"]) == m["collisions"]
    assert int(row["lost_frames"]) == m["lost_frames"]
    assert float(row["run_wall_time_s"]) == m["wall_time_s"]
PY

# 3. The folder holds a sweep: refused without --resume; --resume rewrites nothing.
expect_code 2 "$minav" sweep "$sweep" --out "$work/a" --quiet
grep -q "holds a sweep already" "$work/last.err" || fail "no reason for refusing the folder"
before=$(stat -c '%Y.%y' "$work"/a/runs/*/metrics.json "$work"/a/results/*.json)
expect_code 0 "$minav" sweep "$sweep" --out "$work/a" --resume
after=$(stat -c '%Y.%y' "$work"/a/runs/*/metrics.json "$work"/a/results/*.json)
[ "$before" = "$after" ] || fail "--resume rewrote finished tasks"
grep -q "\[1/" "$work/last.err" && fail "--resume ran a complete task"

# 4. Faults of the runs: SIGKILL, a hang past the limit, a folder that cannot be written.
cat > "$work/killer.sh" <<SH
#!/bin/sh
case "\$*" in *lighting=0.6*) kill -9 \$\$ ;; esac
exec "$minav" "\$@"
SH
cat > "$work/hanger.sh" <<SH
#!/bin/sh
case "\$*" in *lighting=0.6*) sleep 300 ;; esac
exec "$minav" "\$@"
SH
chmod +x "$work/killer.sh" "$work/hanger.sh"
expect_code 3 "$minav" sweep "$sweep" --out "$work/killed" --minav "$work/killer.sh" --quiet
grep -q '^room__repeat.lighting=0.6,.*,crashed,false,crashed,.*,9$' "$work/killed/summary.csv" || fail "the killed task is not reported as crashed by signal 9"
grep -q '^room__repeat.lighting=1.0,.*,passed,true,finished,' "$work/killed/summary.csv" || fail "the other task did not finish"
expect_code 3 "$minav" sweep "$sweep" --out "$work/hung" --minav "$work/hanger.sh" --task-timeout 15 --quiet
grep -q '^room__repeat.lighting=0.6,.*,timeout,false,timeout,' "$work/hung/summary.csv" || fail "the hung task is not reported as timed out"
grep -q '^room__repeat.lighting=1.0,.*,passed,' "$work/hung/summary.csv" || fail "the other task did not finish"
mkdir -p "$work/blocked/runs"
echo "not a folder" > "$work/blocked/runs/room__repeat.lighting=0.6"
expect_code 3 "$minav" sweep "$sweep" --out "$work/blocked" --quiet
grep -q '^room__repeat.lighting=0.6,.*,error,false,error,.*,2,$' "$work/blocked/summary.csv" || fail "the task whose folder is a file is not reported as refused"
"$py" - "$work/blocked" <<'PY'
import json, sys
rows = json.load(open(sys.argv[1] + "/summary.json"))["rows"]
assert "room__repeat.lighting=0.6" in rows[0]["stderr_tail"], rows[0]
PY
[ "$(cat "$work/blocked/runs/room__repeat.lighting=0.6")" = "not a folder" ] || fail "the file in the way was changed"

# 5. Ctrl-C (SIGINT to the sweep) while the second task runs, then --resume.
cat > "$work/slow.sh" <<SH
#!/bin/sh
case "\$*" in *lighting=1.0*) sleep 300 ;; esac
exec "$minav" "\$@"
SH
chmod +x "$work/slow.sh"
"$minav" sweep "$sweep" --out "$work/stopped" --jobs 1 --minav "$work/slow.sh" --quiet \
  > "$work/stopped.out" 2> "$work/stopped.err" &
pid=$!
for _ in $(seq 1 600); do
  [ -f "$work/stopped/results/room__repeat.lighting=0.6.json" ] && break
  sleep 0.1
done
[ -f "$work/stopped/results/room__repeat.lighting=0.6.json" ] || { kill -KILL $pid; fail "the first task did not finish"; }
sleep 0.5
kill -INT $pid
code=0
wait $pid || code=$?
[ "$code" = 130 ] || fail "the stopped sweep exited $code, expected 130"
[ ! -e "$work/stopped/results/room__repeat.lighting=1.0.json" ] || fail "the stopped task has a result"
grep -q '1 without a result' "$work/stopped.err" || fail "the report does not count the stopped task"
kept=$(stat -c '%Y.%y' "$work/stopped/runs/room__repeat.lighting=0.6/metrics.json")
expect_code 0 "$minav" sweep "$sweep" --out "$work/stopped" --resume
[ "$kept" = "$(stat -c '%Y.%y' "$work/stopped/runs/room__repeat.lighting=0.6/metrics.json")" ] || fail "--resume ran the finished task again"
cmp -s "$work/stopped/runs/room__repeat.lighting=1.0/repeat.tum" "$work/a/runs/room__repeat.lighting=1.0/repeat.tum" || fail "the resumed task's run differs"
echo "sweep_local: all checks passed"
