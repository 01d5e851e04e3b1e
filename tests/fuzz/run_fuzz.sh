#!/usr/bin/env bash
# Runs every fuzz target of a MINAV_FUZZ build for a bounded time, each on a copy of its seed
# corpus (tests/fuzz/corpus/<target>/ is never written). Fails when any target reports a finding
# (a crash, an uncaught exception, a sanitizer report, a leak, an input slower than the per-input
# timeout, or more memory than the limit) and names the target and the input that caused it.
#   tests/fuzz/run_fuzz.sh BUILD_DIR [SECONDS]     SECONDS per target, default 60
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:?usage: tests/fuzz/run_fuzz.sh BUILD_DIR [SECONDS]}
seconds=${2:-60}
targets=(fuzz_scenario fuzz_sweep fuzz_map fuzz_png fuzz_jpeg fuzz_world)
# A loader takes milliseconds on these inputs (at most a few kilobytes, the default -max_len);
# 10 s of one input is a hang. 2 GB is libFuzzer's default memory limit, said explicitly.
timeout_s=10
rss_limit_mb=2048

findings="$build/fuzz-findings"  # this run's crash, leak, timeout and out-of-memory inputs
work=$(mktemp -d "${TMPDIR:-/tmp}/minav-fuzz.XXXXXX")
trap 'rm -rf "$work"' EXIT
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0
# Leaks inside third-party libraries, each with its upstream report (tests/fuzz/lsan.supp).
export LSAN_OPTIONS="suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
failed=()
for target in "${targets[@]}"; do
  exe="$build/bin/$target"
  [ -x "$exe" ] || { echo "fuzz: $exe is missing (build the fuzz_targets target)" >&2; exit 1; }
  corpus="$work/$target"
  rm -rf "$findings/$target"
  mkdir -p "$corpus" "$findings/$target"
  cp -R "tests/fuzz/corpus/$target/." "$corpus/"
  log="$work/$target.log"
  echo "fuzz: $target for ${seconds} s ($(find "$corpus" -type f | wc -l) seeds)"
  status=0
  "$exe" "$corpus" -max_total_time="$seconds" -timeout="$timeout_s" -rss_limit_mb="$rss_limit_mb" \
    -detect_leaks=1 -print_final_stats=1 -artifact_prefix="$findings/$target/" >"$log" 2>&1 ||
    status=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  if [ "$status" -eq 0 ]; then
    echo "fuzz: $target: no finding in ${runs:-?} inputs (${rate:-?} per second)"
    continue
  fi
  artifact=$(sed -n 's/.*Test unit written to \(.*\)$/\1/p' "$log" | tail -n 1)
  failed+=("$target: ${artifact:-see $findings/$target/last.log}")
  echo "fuzz: FINDING in $target (exit $status): ${artifact:-no input written, see the log}" >&2
  grep -E -m 1 -A 40 '^==[0-9]+==|^(ERROR|SUMMARY)|terminate called|deadly signal|out-of-memory' \
    "$log" >&2 || tail -n 40 "$log" >&2
  cp "$log" "$findings/$target/last.log"
  echo "fuzz: reproduce: $exe ${artifact:-INPUT}   (log: $findings/$target/last.log)" >&2
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: ${#failed[@]} of ${#targets[@]} targets have a finding:" >&2
  printf 'fuzz:   %s\n' "${failed[@]}" >&2
  exit 1
fi
echo "fuzz: ${#targets[@]} targets, ${seconds} s each, no finding"
