#!/usr/bin/env bash
# Self-test of tests/slurm/slurm_cluster.sh (needs root and the Debian packages slurmctld slurmd
# slurm-client munge). In a folder from mktemp -d, with a trap that always stops the cluster:
#   start (MaxArraySize from SLURM_TEST_MAX_ARRAY_SIZE, default 5 here) -> scontrol reports the
#   MaxArraySize -> a 4-task array with %2 runs every task and leaves squeue -> sbatch --wait
#   returns the job's exit status -> an array past MaxArraySize is refused -> stop while a job
#   is running leaves none of the daemons nor the job's processes -> stop again is harmless;
#   then a second cluster whose stop skips scancel (SLURM_TEST_STOP_NO_CANCEL=1) must still
#   kill its running job's processes; then a start whose slurmd dies at once (a fake one first
#   in PATH) must fail, show the logs and leave no daemon behind.
# Prints "ok"/"not ok" lines and a closing "N passed, N failed"; exits 0 only when all passed,
# 77 when it cannot run here (not root, packages missing): give ctest SKIP_RETURN_CODE 77 to
# count that as skipped, or leave it a failure.
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
cluster=$here/slurm_cluster.sh
export SLURM_TEST_MAX_ARRAY_SIZE=${SLURM_TEST_MAX_ARRAY_SIZE:-5}
max=$SLURM_TEST_MAX_ARRAY_SIZE
[ "$max" -ge 4 ] || { echo "cluster_selftest: SLURM_TEST_MAX_ARRAY_SIZE must be >= 4" >&2; exit 2; }

if [ "$(id -u)" -ne 0 ]; then
  echo "cluster_selftest: skipped: must run as root" >&2
  exit 77
fi
for c in munged slurmctld slurmd sbatch squeue scontrol sinfo; do
  if ! command -v "$c" >/dev/null; then
    echo "cluster_selftest: skipped: '$c' missing (apt-get install slurmctld slurmd slurm-client munge)" >&2
    exit 77
  fi
done

passed=0 failed=0
ok() { echo "ok - $* [${SECONDS}s]"; passed=$((passed + 1)); }
notok() { echo "not ok - $* [${SECONDS}s]"; failed=$((failed + 1)); }
check() { # check DESCRIPTION COMMAND...
  local what=$1; shift
  if "$@"; then ok "$what"; else notok "$what"; fi
}
all() { # all 'CONDITION' ...: every bash condition holds
  local c
  for c in "$@"; do eval "$c" || return 1; done
}

dirs=()
cleanup() {
  local d
  for d in "${dirs[@]}"; do
    "$cluster" stop "$d" >/dev/null 2>&1 || true
    if [ "$failed" -gt 0 ] || [ -n "${KEEP_SLURM_TEST_DIR:-}" ]; then
      echo "cluster_selftest: kept $d for inspection" >&2
    else
      rm -rf "$d"
    fi
  done
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# alive PID: a live, non-zombie process.
alive() {
  local state
  state=$(sed 's/^.*) //' "/proc/$1/stat" 2>/dev/null | cut -d' ' -f1) || return 1
  [ -n "$state" ] && [ "$state" != Z ]
}
none_alive() { # none_alive PID...: none is alive; shows those that are
  local p rc=0
  for p in "$@"; do
    if alive "$p"; then
      echo "# still alive: $(ps -o pid=,ppid=,stat=,args= -p "$p" 2>/dev/null || echo "$p")"
      rc=1
    fi
  done
  return $rc
}
recorded_pids() { awk '{ print $2 }' "$1/pids"; }

# wait_left_queue JOBID SECONDS: until squeue -h -j JOBID prints nothing.
wait_left_queue() {
  local i
  for ((i = 0; i < $2 * 5; i++)); do
    [ -z "$(squeue -h -j "$1" 2>/dev/null)" ] && return 0
    sleep 0.2
  done
  return 1
}

# wait_file FILE SECONDS
wait_file() {
  local i
  for ((i = 0; i < $2 * 5; i++)); do
    [ -s "$1" ] && return 0
    sleep 0.2
  done
  return 1
}

# job_pids PID: PID (the batch script, which wrote its $$) and its descendants.
job_pids() {
  { cat /proc/[0-9]*/stat 2>/dev/null || true; } | awk -v root="$1" '
    { r = $0; sub(/^.*\) /, "", r); split(r, f, " "); pid[NR] = $1; ppid[$1] = f[2] }
    END {
      take[root] = 1
      do { more = 0; for (i = 1; i <= NR; i++) { p = pid[i]
        if (!(p in take) && (ppid[p] in take)) { take[p] = 1; more = 1 } } } while (more)
      for (p in take) print p
    }'
}

# ---------------------------------------------------------------- cluster 1: the full check
D=$(mktemp -d /tmp/minav-slurm.XXXXXX)
dirs+=("$D")
t0=$(date +%s.%N)
if ! envline=$("$cluster" start "$D"); then
  notok "start"
  echo "$passed passed, $failed failed"
  exit 1
fi
t1=$(date +%s.%N)
ok "start ($(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }') s)"
eval "$envline"
check "start prints export SLURM_CONF=$D/slurm.conf" [ "$SLURM_CONF" = "$D/slurm.conf" ]
check "DIR/env holds the same line" [ "$(cat "$D/env")" = "$envline" ]
check "munge.key has mode 0400" [ "$(stat -c %a "$D/munge.key")" = 400 ]
check "three daemons recorded in DIR/pids" [ "$(recorded_pids "$D" | wc -l)" -eq 3 ]

conf_max=$(scontrol show config | awk -F' *= *' '/^MaxArraySize/ { print $2 }')
check "scontrol show config reports MaxArraySize = $max (got '$conf_max')" [ "$conf_max" = "$max" ]

jobid=$(sbatch --parsable --array=0-3%2 -o "$D/slurm-%A_%a.out" \
  --wrap "echo \$SLURM_ARRAY_TASK_ID > $D/out_\$SLURM_ARRAY_TASK_ID; sleep 1")
check "sbatch --array=0-3%2 gives a job id ($jobid)" all '[[ "$jobid" =~ ^[0-9]+$ ]]'
throttle=$(scontrol show job "$jobid" 2>/dev/null | grep -o 'ArrayTaskThrottle=[0-9]*' | head -n 1 || true)
check "the array is throttled to 2 ($throttle)" [ "$throttle" = ArrayTaskThrottle=2 ]
check "squeue -h -j $jobid becomes empty within 120 s" wait_left_queue "$jobid" 120
all_out=1
for i in 0 1 2 3; do
  [ "$(cat "$D/out_$i" 2>/dev/null)" = "$i" ] || all_out=0
done
check "all four tasks wrote their index" [ $all_out -eq 1 ]

rc=0
sbatch --wait -o "$D/wait.out" --wrap "echo waited > $D/wait_ok" >/dev/null || rc=$?
check "sbatch --wait returns 0 after the job ran" all '[ $rc -eq 0 ]' '[ "$(cat "$D/wait_ok" 2>/dev/null)" = waited ]'
rc=0
sbatch --wait -o /dev/null --wrap "exit 3" >/dev/null || rc=$?
check "sbatch --wait returns the failing job's exit status (3, got $rc)" [ $rc -eq 3 ]

rc=0
err=$(sbatch --parsable --array=0-$max -o /dev/null --wrap true 2>&1) || rc=$?
check "sbatch refuses --array=0-$max with MaxArraySize=$max ($err)" all '[ $rc -ne 0 ]' '[[ "$err" == *"Invalid job array"* ]]'
rc=0
big=$(sbatch --parsable --array=0-$((max - 1)) -o /dev/null --wrap true 2>&1) || rc=$?
check "sbatch accepts --array=0-$((max - 1))" all '[ $rc -eq 0 ]' '[[ "$big" =~ ^[0-9]+$ ]]'
if [ $rc -eq 0 ]; then check "that array leaves squeue" wait_left_queue "$big" 120; fi

# A job still running at stop.
run=$(sbatch --parsable -o /dev/null --wrap "echo \$\$ > $D/running_pid; sleep 600")
check "a long job starts" wait_file "$D/running_pid" 60
sleep 0.5
mapfile -t jpids < <(job_pids "$(cat "$D/running_pid")")
check "its processes are visible (${jpids[*]})" [ ${#jpids[@]} -ge 2 ]
mapfile -t dpids < <(recorded_pids "$D")
t0=$(date +%s.%N)
check "stop succeeds" "$cluster" stop "$D"
t1=$(date +%s.%N)
echo "# stop with job $run running took $(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }') s"
check "no recorded daemon is alive after stop (${dpids[*]})" none_alive "${dpids[@]}"
check "the running job's processes are gone" none_alive "${jpids[@]}"
check "stop again is harmless" "$cluster" stop "$D"

# --------------------------------------- cluster 2: stop without scancel must still clean up
D2=$(mktemp -d /tmp/minav-slurm.XXXXXX)
dirs+=("$D2")
if envline=$("$cluster" start "$D2"); then
  ok "second cluster starts"
  eval "$envline"
  sbatch --parsable -o /dev/null --wrap "echo \$\$ > $D2/running_pid; sleep 600" >/dev/null
  if wait_file "$D2/running_pid" 60; then
    sleep 0.5
    mapfile -t jpids < <(job_pids "$(cat "$D2/running_pid")")
    mapfile -t dpids < <(recorded_pids "$D2")
    check "stop without scancel succeeds" env SLURM_TEST_STOP_NO_CANCEL=1 "$cluster" stop "$D2"
    check "no recorded daemon is alive (${dpids[*]})" none_alive "${dpids[@]}"
    check "the job's processes (${jpids[*]}) are killed though not cancelled" none_alive "${jpids[@]}"
  else
    notok "a long job starts on the second cluster"
  fi
else
  notok "second cluster starts"
fi
unset SLURM_CONF

# ------------------------------ cluster 3: a start that fails half-way cleans up after itself
D3=$(mktemp -d /tmp/minav-slurm.XXXXXX)
dirs+=("$D3")
mkdir "$D3/fakebin"
printf '#!/bin/sh\necho "fake slurmd: refusing to start" >&2\nexit 1\n' >"$D3/fakebin/slurmd"
chmod +x "$D3/fakebin/slurmd"
rc=0
err=$(PATH=$D3/fakebin:$PATH SLURM_TEST_START_TIMEOUT=20 "$cluster" start "$D3" 2>&1 >/dev/null) || rc=$?
check "start fails when slurmd dies at once (rc $rc)" all '[ $rc -ne 0 ]' '[[ "$err" == *"slurmd exited during start"* ]]'
check "its error shows the daemon's output" all '[[ "$err" == *"fake slurmd: refusing to start"* ]]'
if [ -f "$D3/pids" ]; then
  mapfile -t dpids < <(recorded_pids "$D3")
  check "the failed start left no daemon alive (${dpids[*]})" none_alive "${dpids[@]}"
else
  notok "the failed start recorded pids"
fi
check "stop after the failed start is harmless" "$cluster" stop "$D3"
check "stop of a folder that is gone is harmless" "$cluster" stop "$D3/no-such-folder"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
