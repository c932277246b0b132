#!/usr/bin/env bash
# Does watching the dashboard disturb the pipeline? Runs the real-time sim pipeline
# (config/launch/sim.yaml, the monitor with --http-port) and, against it, two phases of
# real-time trials of SECONDS each (tweezers-trials --attach --duration): the first with
# no dashboard client, the second with three (two headless Chromium pages of the
# dashboard and one Prometheus-style scraper, curl on /metrics every SCRAPE_S seconds).
# For each phase it prints the monitor's CPU (user + system from /proc, as a fraction of
# one core), the clients' CPU, the pipeline's end-to-end p99 over every trial frame of the
# phase (the runner's figure: exposure to command applied) and the median of the
# monitor's per-second p99s, and the monitor's deadline misses by cause in the phase.
#
#   bench/monitor/dashboard_load.sh [BUILD_DIR] [DOMAIN] [SECONDS_PER_PHASE]
#   bench/monitor/dashboard_load.sh build 90 30
#
# CAMERA (default 0): the pages as they open by default, without the camera view; CAMERA=N
# (1, 2, 5 or 10) opens them with it at N pictures a second (?camera=1&camera_fps=N).
#
# Run it on an idle machine: its figures are the machine's as much as the code's. The
# clients run on the pipeline's machine here, so their own CPU competes with it too; on a
# cell the browsers are elsewhere.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
build=${1:-build}
domain=${2:-90}
seconds=${3:-30}
scrape_s=${SCRAPE_S:-1}
port=$((22000 + domain))
camera=${CAMERA:-0}
page="http://127.0.0.1:$port/"
[ "$camera" != 0 ] && page="http://127.0.0.1:$port/?camera=1&camera_fps=$camera"
work=$(mktemp -d /tmp/dashboard_load.XXXXXX)
pids=()
client_pids=()
cleanup() {
  for p in "${client_pids[@]}" "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
for tool in curl jq chromium; do
  command -v "$tool" > /dev/null || { echo "dashboard_load.sh: needs $tool" >&2; exit 1; }
done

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

ticks_of() { awk '{print $14 + $15}' "/proc/$1/stat" 2>/dev/null || echo 0; }
descendants() {  # a process and all its children (a Chromium is a tree: renderer, GPU, ...)
  local p
  echo "$1"
  for p in $(pgrep -P "$1" 2>/dev/null); do descendants "$p"; done
}
clients_ticks() {
  local sum=0 p c
  for p in "${client_pids[@]}"; do
    for c in $(descendants "$p"); do sum=$((sum + $(ticks_of "$c"))); done
  done
  echo "$sum"
}
# The monitor appends a line per second: the last one may be half written, so every read
# skips lines that do not parse.
last_report() { tail -n 3 "$work/monitor.jsonl" | jq -R -c 'fromjson? // empty' | tail -1; }
uptime_now() { last_report | jq -r '.uptime_s // 0'; }
# The median of the monitor's per-second end-to-end p99s after uptime $1.
monitor_p99() {
  jq -R -r --argjson after "$1" 'fromjson? // empty | select(.uptime_s > $after) | .stages[]
      | select(.stage == "end_to_end") | .period | select(.count > 0) | .p99_us' \
    "$work/monitor.jsonl" | sort -n | awk '{ p[n++] = $1 } END { print n ? p[int((n - 1) / 2)] : "-" }'
}
# The monitor's attributed misses (events) per cause, summed over topics, at this moment.
miss_counts() {
  last_report | jq -c '[.misses.topics[].events] | reduce .[] as $e ({};
      reduce ($e | keys[]) as $k (.; .[$k] += $e[$k]))'
}

phase() {  # name
  local name=$1 t0 c0 k0 c1 k1 hz before after
  hz=$(getconf CLK_TCK)
  t0=$(uptime_now)
  before=$(miss_counts)
  c0=$(ticks_of "$monitor_pid")
  k0=$(clients_ticks)
  local start=$SECONDS
  # No matplotlib figures (minutes on a loaded machine): the runner's OpenCV previews.
  TWEEZERS_PLOT_SCRIPT=/nonexistent/plot_trials.py \
    "$build/bin/tweezers-trials" --attach --realtime --json --scenario plane_slide \
      --duration "$seconds" --trial-timeout 10 --domain "$domain" --out "$work/trials-$name" \
      > "$work/trials-$name.json" 2> "$work/trials-$name.log" || {
    echo "tweezers-trials failed in phase '$name':" >&2; tail -20 "$work/trials-$name.log" >&2; exit 1; }
  local wall=$((SECONDS - start))
  c1=$(ticks_of "$monitor_pid")
  k1=$(clients_ticks)
  after=$(miss_counts)
  local e2e trials
  e2e=$(jq -r '.scenarios[0].e2e_latency_us.p99' "$work/trials-$name.json")
  trials=$(jq -r '.scenarios[0].trials' "$work/trials-$name.json")
  awk -v n="$name" -v a="$c0" -v b="$c1" -v ka="$k0" -v kb="$k1" -v hz="$hz" -v s="$wall" \
      -v e2e="$e2e" -v mp="$(monitor_p99 "$t0")" -v tr="$trials" 'BEGIN {
    printf "%-10s monitor CPU %.3f core, clients CPU %.3f core, e2e p99 %.0f us (%d trials; monitor per-second p99 median %s us)\n",
      n, (b - a) / hz / s, (kb - ka) / hz / s, e2e, tr, mp }'
  echo "           monitor misses by cause in the phase: $(jq -cn --argjson a "$before" --argjson b "$after" \
    '$b | with_entries(.value -= ($a[.key] // 0))')"
}

for _ in $(seq 100); do  # the monitor's first report written
  [ -n "$(last_report)" ] && break
  sleep 0.2
done
echo "real-time sim pipeline on domain $domain, dashboard at $page, $seconds s per phase"
phase "0-clients"
# The browsers share this machine's cores with the pipeline; on a cell they run elsewhere.
# CLIENT_NICE (default 0) lowers them to stand in for that: what is left is the monitor's
# own cost of serving them.
for i in 1 2; do
  nice -n "${CLIENT_NICE:-0}" chromium --headless --no-sandbox --disable-gpu --no-first-run --disable-extensions \
    --mute-audio --disable-background-networking --disable-background-timer-throttling \
    --disable-renderer-backgrounding --user-data-dir="$work/profile$i" \
    --remote-debugging-port=0 "$page" > "$work/chromium$i.log" 2>&1 &
  client_pids+=($!)
done
( while :; do curl -s -o /dev/null "http://127.0.0.1:$port/metrics"; sleep "$scrape_s"; done ) &
client_pids+=($!)
sleep 3  # the pages loaded and their streams and camera view running
phase "3-clients"
images=$(curl -s "http://127.0.0.1:$port/api/state" | jq -r 'first(.. | objects | select(has("camera")) | .camera.frames)' 2>/dev/null || echo "?")
echo "(camera view frames copied for the dashboard: $images; machine: $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg))"
