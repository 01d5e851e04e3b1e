#!/usr/bin/env bash
# Private single-node Slurm 22.05 cluster (munged + slurmctld + slurmd) living entirely in one
# temporary folder, for the project's tests. Needs root and the Debian packages
# slurmctld slurmd slurm-client munge.
#
#   tests/slurm/slurm_cluster.sh start DIR   DIR: an empty folder made by the caller, e.g. with
#                                            `mktemp -d` (short path: Unix sockets live in it)
#   tests/slurm/slurm_cluster.sh stop DIR    stops what start started; safe to call twice, or
#                                            after a start that failed half-way
#
# start writes in DIR: munge.key (0400), munge.socket, munged.{pid,out,seed} (munged runs in
# the foreground and logs to munged.out rather than --log-file), slurm.conf,
# plugstack.conf (empty), state/ and spool/, slurmctld.{log,pid,out}, slurmd.{log,pid,out},
# pids ("name pid" per line) and env. It picks two free TCP ports (SlurmctldPort, SlurmdPort),
# waits (SLURM_TEST_START_TIMEOUT s, default 60) until sinfo reports the node idle, and then
# prints one line on stdout, also kept in DIR/env:
#     export SLURM_CONF=DIR/slurm.conf
# so `eval "$(slurm_cluster.sh start DIR)"` or `. DIR/env` points sbatch/squeue/scontrol at this
# cluster (SLURM_CONF is the only variable needed). Everything else goes to stderr.
#
# Environment read by start:
#   SLURM_TEST_MAX_ARRAY_SIZE  MaxArraySize (default 1001): array indices must be < this value;
#                              sbatch refuses a larger array, so callers must split it
#   SLURM_TEST_START_TIMEOUT   seconds to wait for the node to become idle (default 60)
#
# stop first cancels the cluster's jobs (skipped when SLURM_TEST_STOP_NO_CANCEL=1, a hook for
# testing the next step), notes the slurmstepd processes of this cluster (those with a file or
# socket under DIR open) with their descendants and session, then SIGTERMs slurmd, slurmctld
# and munged by their recorded pids (SIGKILL after 10 s), and kills whatever of those step
# processes is still alive. A daemon pid is only signalled while /proc/PID/cmdline names DIR.
set -euo pipefail

prog=$(basename "$0")
die() { echo "$prog: error: $*" >&2; exit 1; }
note() { echo "$prog: $*" >&2; }

usage() {
  sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
}

[ $# -eq 2 ] || usage
action=$1
case "$action" in start | stop) ;; *) usage ;; esac
if [ ! -d "$2" ]; then
  # Nothing can be running for a folder that is gone: stop has nothing to do.
  [ "$action" = stop ] && { note "nothing to stop: '$2' is not a directory"; exit 0; }
  die "'$2' is not a directory (the caller creates DIR, e.g. with mktemp -d)"
fi
DIR=$(cd "$2" && pwd -P)

# --- helpers on processes -------------------------------------------------------------------

# True when PID is a live (not zombie) process whose command line mentions a path in DIR.
is_ours() {
  local pid=$1 state cmd
  [[ "$pid" =~ ^[0-9]+$ ]] || return 1
  [ -r "/proc/$pid/stat" ] || return 1
  state=$(sed 's/^.*) //' "/proc/$pid/stat" 2>/dev/null | cut -d' ' -f1) || return 1
  [ "$state" != Z ] || return 1
  cmd=$(tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null) || return 1
  [[ "$cmd" == *"$DIR/"* ]]
}

# opens_dir PID " INODE ... ": true when PID has a file under DIR open, or one of the Unix
# sockets (by inode) bound under DIR.
opens_dir() {
  local pid=$1 sockets=$2 fd target
  for fd in /proc/"$pid"/fd/*; do
    target=$(readlink "$fd" 2>/dev/null) || continue
    [[ "$target" == "$DIR/"* ]] && return 0
    if [[ "$target" =~ ^socket:\[([0-9]+)\]$ ]] && [[ "$sockets" == *" ${BASH_REMATCH[1]} "* ]]; then
      return 0
    fi
  done
  return 1
}

# Note: every reader of /proc below tolerates processes that vanish while it reads.
sid_of() { { sed 's/^.*) //' "/proc/$1/stat" 2>/dev/null || true; } | cut -d' ' -f4; }

alive() { # live, not a zombie
  local state
  [ -r "/proc/$1/stat" ] || return 1
  state=$(sed 's/^.*) //' "/proc/$1/stat" 2>/dev/null | cut -d' ' -f1) || return 1
  [ -n "$state" ] && [ "$state" != Z ]
}

starttime() { # field 22 of /proc/PID/stat, to tell a pid from a later reuse of it
  { sed 's/^.*) //' "/proc/$1/stat" 2>/dev/null || true; } | cut -d' ' -f20
}

# One line per process: "pid ppid sid starttime comm" (comm may hold spaces; it is last).
proc_snapshot() {
  { cat /proc/[0-9]*/stat 2>/dev/null || true; } | awk '{
    pid = $1; c = $0; sub(/^[^(]*\(/, "", c); sub(/\) [^)]*$/, "", c)
    r = $0; sub(/^.*\) /, "", r); split(r, f, " ")
    print pid, f[2], f[4], f[20], c
  }'
}

# job_procs "ROOTS" " EXCLUDED_SIDS " < snapshot: print "pid:starttime" for the ROOTS (pids),
# their descendants, and the other processes in the roots' sessions (unless a session is 0, 1
# or in EXCLUDED_SIDS, which holds ours and the daemons').
job_procs() {
  awk -v roots="$1" -v excl="$2" '
    { pid[NR] = $1; ppid[$1] = $2; sid[$1] = $3; st[$1] = $4 }
    END {
      n = split(roots, r, " ")
      for (i = 1; i <= n; i++) {
        take[r[i]] = 1
        s = sid[r[i]]
        if (s > 1 && index(excl, " " s " ") == 0) sess[s] = 1
      }
      do {                          # closure over parent links and sessions
        more = 0
        for (i = 1; i <= NR; i++) {
          p = pid[i]
          if (!(p in take) && ((ppid[p] in take) || (sid[p] in sess))) { take[p] = 1; more = 1 }
        }
      } while (more)
      for (p in take) if (p in st) print p ":" st[p]
    }'
}

# stop_pid NAME PID: SIGTERM, wait up to 10 s, then SIGKILL (only while it is ours).
stop_pid() {
  local name=$1 pid=$2 i
  is_ours "$pid" || return 0
  kill -TERM "$pid" 2>/dev/null || true
  for ((i = 0; i < 100; i++)); do
    is_ours "$pid" || { note "stopped $name (pid $pid)"; return 0; }
    sleep 0.1
  done
  note "$name (pid $pid) ignored SIGTERM for 10 s; sending SIGKILL"
  kill -KILL "$pid" 2>/dev/null || true
  for ((i = 0; i < 50; i++)); do
    is_ours "$pid" || return 0
    sleep 0.1
  done
  note "warning: $name (pid $pid) is still alive after SIGKILL"
}

recorded_pid() { # recorded_pid NAME -> pid from DIR/pids, or nothing
  [ -f "$DIR/pids" ] || return 0
  awk -v n="$1" '$1 == n { p = $2 } END { if (p != "") print p }' "$DIR/pids"
}

# --- stop -----------------------------------------------------------------------------------

# cancel_jobs CTLD_PID: cancel the jobs still known to the controller, and wait (bounded) for
# the running ones to end. Best effort.
cancel_jobs() {
  local ctld_pid=$1 jobs i
  [ "${SLURM_TEST_STOP_NO_CANCEL:-0}" != 1 ] || return 0
  [ -n "$ctld_pid" ] && is_ours "$ctld_pid" && [ -f "$DIR/slurm.conf" ] || return 0
  jobs=$(SLURM_CONF=$DIR/slurm.conf timeout 10 squeue -h -o %A 2>/dev/null | sort -u | tr '\n' ' ' || true)
  [ -n "${jobs// /}" ] || return 0
  note "cancelling jobs still queued or running: $jobs"
  # shellcheck disable=SC2086
  SLURM_CONF=$DIR/slurm.conf timeout 10 scancel $jobs 2>/dev/null || true
  for ((i = 0; i < 50; i++)); do
    [ -z "$(SLURM_CONF=$DIR/slurm.conf timeout 5 squeue -h -t R,CG -o %A 2>/dev/null || true)" ] && break
    sleep 0.2
  done
  return 0
}

# note_job_procs DAEMON_PID...: set the global array strays to "pid:starttime" of this
# cluster's slurmstepd processes and their job processes. slurmd double-forks slurmstepd, so
# its parent is PID 1 and the parent chain never reaches slurmd; and slurmstepd overwrites its
# environment with its process title. A slurmstepd of this cluster is recognised instead by
# an open file under DIR (it keeps DIR/slurmd.log open, and listens on a Unix socket
# DIR/spool/NODE_JOB.STEP). Its job processes are its descendants plus whatever else is in
# its session (a new one, made by slurmd for the step).
strays=()
note_job_procs() {
  local p snap sockets excluded roots=""
  excluded=" $(sid_of $$) "
  for p in "$@"; do
    if [ -n "$p" ] && is_ours "$p"; then excluded+="$(sid_of "$p") "; fi
  done
  sockets=" $({ awk -v d="$DIR/" 'NR > 1 && index($8, d) == 1 { print $7 }' /proc/net/unix 2>/dev/null || true; } | tr '\n' ' ') "
  snap=$(proc_snapshot)
  for p in $(awk '$5 == "slurmstepd" { print $1 }' <<<"$snap"); do
    if opens_dir "$p" "$sockets"; then roots+="$p "; fi
  done
  if [ -n "$roots" ]; then
    mapfile -t strays < <(job_procs "$roots" "$excluded" <<<"$snap")
  fi
  return 0
}

# kill_job_procs: SIGKILL what is still alive of strays (same pid and same start time).
kill_job_procs() {
  local entry pid st left=()
  for entry in "${strays[@]}"; do
    pid=${entry%%:*}; st=${entry#*:}
    if alive "$pid" && [ "$(starttime "$pid")" = "$st" ]; then
      left+=("$pid")
    fi
  done
  if [ ${#left[@]} -gt 0 ]; then
    note "killing leftover job-step processes: ${left[*]}"
    kill -KILL "${left[@]}" 2>/dev/null || true
  fi
  return 0
}

do_stop() {
  if [ ! -f "$DIR/pids" ]; then
    note "nothing to stop in $DIR (no pids file)"
    return 0
  fi
  local munged_pid ctld_pid slurmd_pid
  munged_pid=$(recorded_pid munged)
  ctld_pid=$(recorded_pid slurmctld)
  slurmd_pid=$(recorded_pid slurmd)

  # The job clean-up is best effort: a failure there must not keep the daemons running.
  cancel_jobs "$ctld_pid" || note "warning: cancelling the jobs failed"
  note_job_procs "$munged_pid" "$ctld_pid" "$slurmd_pid" || note "warning: could not list job processes"
  if [ -n "$slurmd_pid" ]; then stop_pid slurmd "$slurmd_pid"; fi
  if [ -n "$ctld_pid" ]; then stop_pid slurmctld "$ctld_pid"; fi
  kill_job_procs || note "warning: could not kill leftover job processes"
  if [ -n "$munged_pid" ]; then stop_pid munged "$munged_pid"; fi
  rm -f "$DIR/munge.socket" "$DIR/munge.socket.lock"
  return 0
}

# --- start ----------------------------------------------------------------------------------

# Local TCP ports in use (any state, IPv4 and IPv6), one decimal number a line.
used_ports() {
  local f
  for f in /proc/net/tcp /proc/net/tcp6; do
    [ -r "$f" ] || continue
    awk 'NR > 1 { split($2, a, ":"); print a[2] }' "$f"
  done | while read -r hex; do echo $((16#$hex)); done | sort -un
}

# Print a TCP port that nothing uses, that is outside the kernel's ephemeral range (so no
# outgoing connection takes it before the daemon binds it) and not among the arguments.
free_port() {
  local used port i lo=32768 hi=60999 base span
  read -r lo hi </proc/sys/net/ipv4/ip_local_port_range 2>/dev/null || true
  if [ "$lo" -gt 12000 ]; then
    base=10000; span=$((lo - 10000))
  else
    base=$((hi + 1)); span=$((65535 - hi))
  fi
  [ "$span" -gt 100 ] || die "no room for a port outside the ephemeral range $lo-$hi"
  used=" $(used_ports | tr '\n' ' ') $* "
  for ((i = 0; i < 200; i++)); do
    port=$((base + ${SRANDOM:-$((RANDOM * 32768 + RANDOM))} % span))
    [[ "$used" == *" $port "* ]] && continue
    # Nothing must answer on loopback either.
    if (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then continue; fi
    echo "$port"
    return 0
  done
  die "found no free TCP port"
}

show_logs() { # the daemons' last log lines; a daemon's stdout/stderr only if its log is empty
  local f
  for f in munged.out slurmctld.log slurmctld.out slurmd.log slurmd.out; do
    [ -s "$DIR/$f" ] || continue
    case "$f" in slurm*.out) [ -s "$DIR/${f%.out}.log" ] && continue ;; esac
    echo "----- last lines of $DIR/$f -----" >&2
    tail -n 25 "$DIR/$f" >&2
  done
}

fail_start() {
  echo "$prog: error: $*" >&2
  show_logs
  note "stopping what was started"
  do_stop || true
  exit 1
}

do_start() {
  [ "$(id -u)" -eq 0 ] || die "must run as root (slurmd starts jobs as their user)"
  local c
  for c in munged munge unmunge slurmctld slurmd sinfo scontrol squeue scancel timeout; do
    command -v "$c" >/dev/null || die "'$c' not found; install the Debian packages: slurmctld slurmd slurm-client munge"
  done
  [ ! -e "$DIR/pids" ] || die "$DIR already holds a cluster (pids exists); stop it and use a fresh folder"
  [ -z "$(ls -A "$DIR")" ] || note "warning: $DIR is not empty"
  # Unix socket paths (munge.socket, spool/NODE_JOB.STEP) must fit in 108 bytes.
  [ ${#DIR} -le 64 ] || die "path '$DIR' is too long (${#DIR} > 64 characters) for Unix sockets"

  local node max_array timeout_s cpus mem_mb ctld_port slurmd_port
  node=$(hostname -s)
  [ -n "$node" ] || die "hostname -s printed nothing"
  max_array=${SLURM_TEST_MAX_ARRAY_SIZE:-1001}
  [[ "$max_array" =~ ^[0-9]+$ ]] && [ "$max_array" -ge 1 ] ||
    die "SLURM_TEST_MAX_ARRAY_SIZE must be a positive integer, not '$max_array'"
  timeout_s=${SLURM_TEST_START_TIMEOUT:-60}
  [[ "$timeout_s" =~ ^[0-9]+$ ]] || die "SLURM_TEST_START_TIMEOUT must be a number of seconds"
  cpus=$(nproc)
  mem_mb=$(awk '/^MemTotal:/ { printf "%d", $2 / 1024 * 0.9 }' /proc/meminfo)
  [ "${mem_mb:-0}" -gt 0 ] || die "could not read MemTotal from /proc/meminfo"

  : >"$DIR/pids"
  mkdir -p "$DIR/state" "$DIR/spool"
  local t0=$SECONDS

  # munge: own key, socket, pid, log and seed files.
  if command -v mungekey >/dev/null; then
    mungekey --create --keyfile="$DIR/munge.key" ||
      fail_start "mungekey could not create $DIR/munge.key"
  else
    dd if=/dev/urandom of="$DIR/munge.key" bs=1024 count=1 status=none ||
      fail_start "could not write $DIR/munge.key"
  fi
  chmod 0400 "$DIR/munge.key"
  # --force: run even though DIR's parents (e.g. /tmp) may be writable by others.
  munged --foreground --force --origin=127.0.0.1 --socket="$DIR/munge.socket" \
    --key-file="$DIR/munge.key" \
    --pid-file="$DIR/munged.pid" --log-file="$DIR/munged.log" --seed-file="$DIR/munged.seed" \
    </dev/null >"$DIR/munged.out" 2>&1 &
  echo "munged $!" >>"$DIR/pids"
  local i ok=0
  for ((i = 0; i < 100; i++)); do
    if [ -S "$DIR/munge.socket" ] &&
      munge -n -S "$DIR/munge.socket" 2>/dev/null | unmunge -S "$DIR/munge.socket" >/dev/null 2>&1; then
      ok=1; break
    fi
    is_ours "$(recorded_pid munged)" || fail_start "munged exited at start ($(cat "$DIR/munged.out" 2>/dev/null))"
    sleep 0.1
  done
  [ $ok -eq 1 ] || fail_start "munged did not answer on $DIR/munge.socket within 10 s"

  ctld_port=$(free_port) || fail_start "no free TCP port for slurmctld"
  slurmd_port=$(free_port "$ctld_port") || fail_start "no free TCP port for slurmd"
  : >"$DIR/plugstack.conf"

  cat >"$DIR/slurm.conf" <<EOF
# Written by tests/slurm/slurm_cluster.sh for a private test cluster; everything is in $DIR.
ClusterName=minavtest
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
AuthInfo=socket=$DIR/munge.socket
CredType=cred/munge
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool
SlurmctldPidFile=$DIR/slurmctld.pid
SlurmdPidFile=$DIR/slurmd.pid
SlurmctldLogFile=$DIR/slurmctld.log
SlurmdLogFile=$DIR/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
PlugStackConfig=$DIR/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobContainerType=job_container/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MailProg=/bin/true
MaxArraySize=$max_array
MaxJobCount=$((max_array > 10000 ? max_array * 2 : 10000))
KillWait=5
InactiveLimit=0
SlurmctldTimeout=30
SlurmdTimeout=60
NodeName=$node NodeAddr=127.0.0.1 NodeHostname=$node CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF

  export SLURM_CONF=$DIR/slurm.conf
  cd "$DIR" # the daemons' working folder: not the caller's
  slurmctld -D -f "$DIR/slurm.conf" </dev/null >"$DIR/slurmctld.out" 2>&1 &
  echo "slurmctld $!" >>"$DIR/pids"
  slurmd -D -f "$DIR/slurm.conf" -N "$node" </dev/null >"$DIR/slurmd.out" 2>&1 &
  echo "slurmd $!" >>"$DIR/pids"

  local state="" name
  while :; do
    state=$(timeout 5 sinfo -h -N -n "$node" -o %t 2>/dev/null | head -n 1 || true)
    [ "$state" = idle ] && break
    for name in munged slurmctld slurmd; do
      is_ours "$(recorded_pid "$name")" || fail_start "$name exited during start (node state '${state:-none}')"
    done
    [ $((SECONDS - t0)) -lt "$timeout_s" ] ||
      fail_start "node $node not idle after ${timeout_s} s (sinfo says '${state:-nothing}')"
    sleep 0.2
  done

  echo "export SLURM_CONF=$DIR/slurm.conf" >"$DIR/env"
  note "cluster up in $((SECONDS - t0)) s: node $node ($cpus CPUs, ${mem_mb} MB), ports $ctld_port/$slurmd_port, MaxArraySize=$max_array"
  cat "$DIR/env"
}

case "$action" in
  start) do_start ;;
  stop) do_stop ;;
  *) usage ;;
esac
