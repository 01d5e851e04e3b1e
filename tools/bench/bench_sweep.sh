#!/usr/bin/env bash
# Throughput of minav sweep's local backend with --jobs 1, 2 and 3 on one sweep, and the
# sweep machinery's own cost per task: the sweep with --jobs 1 against the same tasks run one
# after the other as plain `minav run` (the task files the sweep wrote), in turn.
#   tools/bench/bench_sweep.sh [-n ROUNDS] [-s SWEEP] [MINAV]
# Defaults: 2 rounds, sweeps/bench.yaml, build/bin/minav. Plots are off in both (--no-plots),
# so that what is compared is the runs and what the sweep adds to them.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
rounds=2
sweep=$here/sweeps/bench.yaml
while getopts "n:s:h" opt; do
  case "$opt" in
    n) rounds=$OPTARG ;;
    s) sweep=$OPTARG ;;
    *) sed -n '2,7p' "$0"; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
minav=${1:-$here/build/bin/minav}
[ -x "$minav" ] || { echo "bench_sweep.sh: $minav: not an executable" >&2; exit 2; }
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "bench_sweep.sh: -n: expected a number >= 1" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
now() { date +%s.%N; }
tasks=$("$minav" sweep "$sweep" --dry-run 2>/dev/null | wc -l)
echo "bench_sweep: $sweep, $tasks tasks, $rounds rounds, $(nproc) cores"
for round in $(seq 1 "$rounds"); do
  for jobs in 1 2 3; do
    rm -rf "$work/s$jobs"
    t0=$(now)
    "$minav" sweep "$sweep" --out "$work/s$jobs" --jobs "$jobs" --no-plots --quiet || true
    t1=$(now)
    echo "round $round: --jobs $jobs: $(echo "$t1 - $t0" | bc -l | xargs printf '%.2f') s," \
      "$(echo "$tasks * 60 / ($t1 - $t0)" | bc -l | xargs printf '%.2f') tasks/min"
  done
  # The same tasks as plain runs, one after the other.
  t0=$(now)
  for task in "$work"/s1/tasks/*.yaml; do
    "$minav" run "$task" --out "$work/direct" --no-plots --quiet 2>/dev/null || true
  done
  t1=$(now)
  direct=$(echo "$t1 - $t0" | bc -l)
  # The sweep with --jobs 1 once more, right after, so that both see the host alike.
  rm -rf "$work/s1"
  t2=$(now)
  "$minav" sweep "$sweep" --out "$work/s1" --jobs 1 --no-plots --quiet || true
  t3=$(now)
  swept=$(echo "$t3 - $t2" | bc -l)
  echo "round $round: plain runs $(printf '%.2f' "$direct") s, the sweep (--jobs 1)" \
    "$(printf '%.2f' "$swept") s: the sweep adds" \
    "$(echo "($swept - $direct) / $tasks" | bc -l | xargs printf '%.3f') s per task" \
    "($(echo "100 * ($swept - $direct) / $direct" | bc -l | xargs printf '%.1f') %)"
done
