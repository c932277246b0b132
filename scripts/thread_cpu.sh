#!/usr/bin/env bash
# Where a running node's CPU goes, per thread: CPU time (ns, /proc/PID/task/TID/schedstat),
# context switches and the thread's scheduling, over a window, as microseconds of CPU per
# camera frame and % of one core.
#
#   scripts/thread_cpu.sh [--seconds S] [--fps F] [--stacks [--after S]] PID...
#   scripts/thread_cpu.sh --seconds 5 --fps 500 --stacks $(pgrep -d' ' -f 'tweezers-(sim|tracker|servo|monitor|trials)')
#
# Fast DDS 2.9 leaves its threads unnamed (each has the executable's name), so each thread
# gets a role from what it is blocked in (/proc/PID/task/TID/syscall): recvmsg/recvfrom is
# a UDP receive thread, a futex inside a /dev/shm/fastrtps_* mapping a shared-memory
# transport receive thread, inside a fast_datasharing_* mapping a reader's data-sharing
# listener; any other futex is "futex (timer?)" and so on. --stacks asks gdb once, before
# the window, for each thread's stack and names the role from Fast DDS's frames
# (ResourceEvent = the timer thread); it stops each process for a moment (seconds on a
# loaded machine), so the window starts --after S seconds later (default 5).
#
# Environment: none. Needs read access to /proc/PID (same user or root); --stacks needs gdb
# and ptrace permission.
set -euo pipefail

seconds=5
fps=500
stacks=0
after=5
pids=()
while (($#)); do
  case "$1" in
    --seconds) seconds=$2; shift 2 ;;
    --fps) fps=$2; shift 2 ;;
    --stacks) stacks=1; shift ;;
    --after) after=$2; shift 2 ;;
    -h|--help) sed -n '2,18p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "thread_cpu.sh: unknown option '$1' (see --help)" >&2; exit 2 ;;
    *) [[ " ${pids[*]-} " == *" $1 "* ]] || pids+=("$1"); shift ;;
  esac
done
((${#pids[@]})) || { echo "thread_cpu.sh: no PID given (see --help)" >&2; exit 2; }
[[ $seconds =~ ^[0-9]+([.][0-9]+)?$ ]] || { echo "thread_cpu.sh: --seconds '$seconds' is not a number" >&2; exit 2; }
[[ $fps =~ ^[0-9]+([.][0-9]+)?$ ]] || { echo "thread_cpu.sh: --fps '$fps' is not a number" >&2; exit 2; }
for p in "${pids[@]}"; do
  [[ -d /proc/$p/task ]] || { echo "thread_cpu.sh: no process $p" >&2; exit 2; }
done
if ((stacks)) && ! command -v gdb >/dev/null; then
  echo "thread_cpu.sh: --stacks needs gdb (apt-get install gdb)" >&2
  exit 2
fi

declare -A role_of

# The role from gdb's stack of every thread of $1: the first frame that names a known part.
stack_roles() {
  local pid=$1
  gdb -p "$pid" -batch -nx -ex 'set pagination off' -ex 'thread apply all bt 30' 2>/dev/null |
    awk -v pid="$pid" '
      /^Thread [0-9]+ \(Thread .*LWP [0-9]+\)/ {
        if (tid != "" && role == "") print tid, "other";
        match($0, /LWP [0-9]+/); tid = substr($0, RSTART + 4, RLENGTH - 4); role = ""; next }
      tid != "" && role == "" {
        if ($0 ~ /ResourceEvent/) role = "dds-timer";
        else if ($0 ~ /UDPChannelResource/) role = "dds-udp-receive";
        else if ($0 ~ /SharedMemChannelResource/) role = "dds-shm-receive";
        else if ($0 ~ /DataSharingListener/) role = "dds-datasharing-listener";
        else if ($0 ~ /SharedMemWatchdog|Watchdog/) role = "dds-shm-watchdog";
        else if ($0 ~ /fastdds::dds::Log|Log::run/) role = "dds-log";
        else if ($0 ~ /FlowController|flow_controller/) role = "dds-async-writer";
        else if ($0 ~ /diagnostics_thread/) role = "diagnostics";
        else if ($0 ~ / main \(|in main /) role = "main";
        else if ($0 ~ /IdlePoller|idle_poll/) role = "idle-poller";
        else if ($0 ~ /PolledDelivery/) role = "polled-reader";
        else if ($0 ~ /ShutdownSignal/) role = "signal-watch";
        else if ($0 ~ /libfastrtps/) role = "dds-other";
        if (role != "") print tid, role }
      END { if (tid != "" && role == "") print tid, "other" }'
}

# The role of thread $2 of $1 from the system call it is blocked in.
syscall_role() {
  local pid=$1 tid=$2 sc nr addr
  [[ $tid == "$pid" ]] && { echo main; return; }
  { read -r sc < "/proc/$pid/task/$tid/syscall"; } 2>/dev/null || sc=gone
  read -r nr addr _ <<<"$sc"
  case "$nr" in
    45|47|299) echo udp-receive ;;   # recvfrom, recvmsg, recvmmsg (x86_64)
    202)                             # futex: whose memory?
      local a=$((addr)) lo hi path
      while read -r range _ _ _ _ path; do
        lo=$((16#${range%-*})); hi=$((16#${range#*-}))
        if ((a >= lo && a < hi)); then
          case "$path" in
            *fastrtps_*) echo shm-receive; return ;;
            *fast_datasharing*) echo datasharing-listener; return ;;
          esac
        fi
      done < <(grep -E 'fastrtps_|fast_datasharing' "/proc/$pid/maps" 2>/dev/null || true)
      echo "futex(timer?)" ;;
    7|271|232|281|23|270) echo poll/select ;;
    230) echo sleep ;;
    running) echo running ;;
    *) echo "syscall-$nr" ;;
  esac
}

# "TID RUN_NS SWITCHES POLICY/PRIO COMM" for every thread of $1. Builtins only: forking
# per thread takes seconds on a loaded machine, longer than a thread lives.
snapshot() {
  local pid=$1 t tid run sw stat pol prio key value comm
  [[ -d /proc/$pid/task ]] || return 0
  for t in /proc/"$pid"/task/*; do
    tid=${t##*/}
    { read -r run _ < "$t/schedstat"; } 2>/dev/null || continue
    sw=0
    while read -r key value _; do
      [[ $key == *ctxt_switches: ]] && sw=$((sw + value))
    done < "$t/status" 2>/dev/null || true
    { read -r stat < "$t/stat"; } 2>/dev/null || continue
    { read -r comm < "$t/comm"; } 2>/dev/null || comm=gone
    stat=${stat##*) }   # fields from 3 on (the name may hold spaces)
    # shellcheck disable=SC2086
    set -- $stat
    prio=${38}; pol=${39}
    case "$pol" in 0) pol=other ;; 1) pol=fifo ;; 2) pol=rr ;; 3) pol=batch ;; 5) pol=idle ;; esac
    echo "$tid $run $sw $pol/$prio ${comm// /_}"
  done
}

if ((stacks)); then
  for p in "${pids[@]}"; do
    while read -r tid role; do role_of[$p.$tid]=$role; done < <(stack_roles "$p")
  done
  sleep "$after"
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for p in "${pids[@]}"; do snapshot "$p" > "$tmp/before.$p"; done
sleep "$seconds"

frames=$(awk -v s="$seconds" -v f="$fps" 'BEGIN { printf "%.0f", s * f }')
echo "window ${seconds} s, ${fps} fps: ${frames} frames; CPU per frame in us, % of one core"
for p in "${pids[@]}"; do
  [[ -d /proc/$p ]] || { echo "process $p ended during the window"; continue; }
  after=$(snapshot "$p")
  { read -r name < "/proc/$p/comm"; } 2>/dev/null || name=gone
  roles=""
  while read -r tid _; do
    r=${role_of[$p.$tid]:-}
    [[ -n $r ]] || r=$(syscall_role "$p" "$tid")
    roles+="$tid $r"$'\n'
  done <<<"$after"
  echo
  echo "pid $p $name"
  printf '  %-8s %-26s %-10s %9s %7s %9s\n' tid role sched us/frame core switch/s
  awk -v s="$seconds" -v frames="$frames" '
    FNR == 1 { part++ }
    part == 1 { run0[$1] = $2; sw0[$1] = $3; next }
    part == 2 { role[$1] = $2; next }
    {
      d = $2 - (($1 in run0) ? run0[$1] : 0); w = $3 - (($1 in sw0) ? sw0[$1] : 0)
      total += d; wtotal += w
      if (d < 1000 && w == 0) { idle++; next }
      printf "  %-8s %-26s %-10s %9.1f %6.1f%% %9.0f\n", $1, role[$1], $4, d / 1e3 / frames,
             100 * d / (s * 1e9), w / s
    }
    END {
      if (idle) printf "  (%d threads without CPU or switches in the window not shown)\n", idle
      printf "  %-8s %-26s %-10s %9.1f %6.1f%% %9.0f\n", "total", "", "", total / 1e3 / frames,
             100 * total / (s * 1e9), wtotal / s
    }' "$tmp/before.$p" <(printf '%s' "$roles") <(printf '%s\n' "$after")
done
