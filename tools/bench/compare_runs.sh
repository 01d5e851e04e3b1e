#!/usr/bin/env bash
# Wall time of `minav run` for two builds, run in turn: this machine's speed drifts with its host
# by up to a fifth within minutes, so only interleaved runs compare two builds.
#   tools/bench/compare_runs.sh [-n PAIRS] [-s SCENARIO] MINAV_A MINAV_B
# e.g. keep a copy of the old binary, build, then
#   tools/bench/compare_runs.sh -n 8 /tmp/minav_old build/bin/minav
# Prints each run's wall time (/usr/bin/time -f %e), then per build the range and the mean, the
# pairs in which B was faster, and whether the two builds wrote the same repeat.tum and
# navigation.csv (same outputs: a pure speed change).
set -euo pipefail
pairs=5
scenario="$(dirname "$0")/../../scenarios/room_corridor.yaml"
while getopts "n:s:h" opt; do
  case "$opt" in
    n) pairs=$OPTARG ;;
    s) scenario=$OPTARG ;;
    *) sed -n '2,9p' "$0"; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
if [ $# -ne 2 ]; then
  sed -n '2,9p' "$0"
  exit 2
fi
if ! [[ "$pairs" =~ ^[1-9][0-9]*$ ]]; then
  echo "compare_runs.sh: -n: expected a number of pairs >= 1, got '$pairs'" >&2
  exit 2
fi
for exe in "$1" "$2"; do
  [ -x "$exe" ] || { echo "compare_runs.sh: $exe: not an executable" >&2; exit 2; }
done
[ -f "$scenario" ] || { echo "compare_runs.sh: $scenario: no such scenario file" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "compare_runs.sh: needs /usr/bin/time (Debian package time)" >&2; exit 2; }

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
run() {  # <exe> <folder>: prints the wall time
  /usr/bin/time -f "%e" -o "$out/time" "$1" run "$scenario" --no-plots --quiet --out "$2" \
    >/dev/null 2>"$out/stderr" || { cat "$out/stderr" >&2; exit 1; }
  cat "$out/time"
}
a=() b=()
for ((i = 1; i <= pairs; i++)); do
  a+=("$(run "$1" "$out/a")")
  b+=("$(run "$2" "$out/b")")
  echo "pair $i: A ${a[-1]} s   B ${b[-1]} s"
done
printf '%s\n' "${a[@]}" | paste -d' ' - <(printf '%s\n' "${b[@]}") | awk -v n="$pairs" '
  { sa += $1; sb += $2; if ($2 < $1) faster++
    if (NR == 1 || $1 < mina) mina = $1; if (NR == 1 || $1 > maxa) maxa = $1
    if (NR == 1 || $2 < minb) minb = $2; if (NR == 1 || $2 > maxb) maxb = $2 }
  END { printf "A: %.2f-%.2f s, mean %.2f s\nB: %.2f-%.2f s, mean %.2f s\nB faster in %d of %d pairs\n",
               mina, maxa, sa / n, minb, maxb, sb / n, faster, n }'
for f in repeat.tum navigation.csv; do
  if cmp -s "$out/a/$f" "$out/b/$f"; then echo "$f: the same bytes"; else echo "$f: differs"; fi
done
