#!/usr/bin/env bash
# Does watching the dashboard disturb the pipeline? Runs the real-time sim pipeline
# (config/launch/sim.yaml) with trials going, first with no dashboard client, then with
# CLIENTS clients, and prints for each phase the monitor's CPU and the pipeline's
# end-to-end p99 (the median and the worst of the monitor's per-second p99s).
#
#   bench/monitor/dashboard_load.sh [BUILD_DIR] [DOMAIN] [SECONDS_PER_PHASE] [CLIENTS]
#   bench/monitor/dashboard_load.sh build 90 20 3
#
# A client is what a browser asks of the monitor: one /events stream held open and
# /camera.jpg ten times a second (curl, so the client's own rendering does not load the
# machine). CLIENT_KIND=chromium runs real headless Chromiums instead (their CPU then
# counts against the pipeline too). Run it on an idle machine: its figures are the
# machine's as much as the code's.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
build=${1:-build}
domain=${2:-90}
seconds=${3:-20}
clients=${4:-3}
kind=${CLIENT_KIND:-curl}
port=$((22000 + domain))
work=$(mktemp -d /tmp/dashboard_load.XXXXXX)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

"$build/bin/tweezers-launch" config/launch/sim.yaml --domain "$domain" --exit-with-parent \
  --set sim.arg=--realtime --set monitor.arg=--http-port --set "monitor.arg=$port" \
  --set monitor.arg=--json-out --set "monitor.arg=$work/monitor.jsonl" > "$work/launch.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  curl -fs "http://127.0.0.1:$port/metrics" > /dev/null 2>&1 && break
  sleep 0.2
done
monitor_pid=$(sed -n 's/.*started monitor (pid \([0-9]*\)).*/\1/p' "$work/launch.log" | head -1)
[ -n "$monitor_pid" ] || { echo "no monitor in $work/launch.log" >&2; cat "$work/launch.log" >&2; exit 1; }
"$build/bin/tweezers-trials" --attach --realtime --json --scenario plane_slide --trials 1000 \
  --trial-timeout 10 --domain "$domain" --out "$work/trials" > "$work/trials.log" 2>&1 &
pids+=($!)
sleep 3

cpu_ticks() { awk '{print $14 + $15}' "/proc/$monitor_pid/stat"; }
# The per-second end-to-end p99s reported after uptime $1: "median max count".
e2e_p99() {
  awk -v after="$1" '
    match($0, /"uptime_s":[0-9.]+/) { up = substr($0, RSTART + 11, RLENGTH - 11) + 0 }
    up > after && match($0, /"stage":"end_to_end","invalid":[0-9]+,"period":\{[^}]*\}/) {
      s = substr($0, RSTART, RLENGTH)
      if (match(s, /"p99_us":[0-9.e+-]+/)) { v = substr(s, RSTART + 9, RLENGTH - 9) + 0; if (v > 0) print v }
    }' "$work/monitor.jsonl" | sort -n |
    awk '{ p[n++] = $1 } END { if (n == 0) print "- - 0"; else printf "%.0f %.0f %d\n", p[int((n - 1) / 2)], p[n - 1], n }'
}
uptime_now() { tail -1 "$work/monitor.jsonl" | sed -n 's/.*"uptime_s":\([0-9.]*\).*/\1/p'; }

phase() {  # name, then the per-phase figures on one line
  local name=$1 t0 c0 c1 hz
  t0=$(uptime_now)
  c0=$(cpu_ticks)
  sleep "$seconds"
  c1=$(cpu_ticks)
  hz=$(getconf CLK_TCK)
  read -r median worst n < <(e2e_p99 "$t0")
  printf '%-12s monitor CPU %.3f of a core   e2e p99 median %s us, worst %s us (%s periods)\n' \
    "$name" "$(awk -v a="$c0" -v b="$c1" -v hz="$hz" -v s="$seconds" 'BEGIN { print (b - a) / hz / s }')" "$median" "$worst" "$n"
}

phase "0 clients"
client_pids=()
for i in $(seq "$clients"); do
  if [ "$kind" = chromium ]; then
    chromium --headless --no-sandbox --disable-gpu --user-data-dir="$work/profile$i" \
      --timeout=$(( (seconds + 5) * 1000 )) --dump-dom "http://127.0.0.1:$port/" > /dev/null 2>&1 &
    client_pids+=($!)
  else
    curl -sN "http://127.0.0.1:$port/events" > /dev/null &
    client_pids+=($!)
    ( while :; do curl -s -o /dev/null "http://127.0.0.1:$port/camera.jpg"; sleep 0.1; done ) &
    client_pids+=($!)
  fi
done
pids+=("${client_pids[@]}")
sleep 2
phase "$clients clients"
for p in "${client_pids[@]}"; do kill "$p" 2>/dev/null || true; done
echo "(machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg))"
