#!/usr/bin/env bash
# Separate processes against composed (config/launch/sim.yaml against sim-composed.yaml),
# plain against DDS Security, at two camera rates in real time, in one run, and the
# lockstep throughput of both: one markdown table on stdout.
#
#   bench/latency/compare.sh [SECONDS] [RATES] [LOCKSTEP_TRIALS]
#   (defaults: 30 s of real time per configuration, rates "500 1000", 20 lockstep trials
#    per scenario; build dir: $BUILD_DIR or ./build; DDS domain: $TWEEZERS_DOMAIN or 90;
#    extra tweezers-trials options, e.g. --idle-poll: $TRIALS_ARGS; a subset of the rows:
#    $LAYOUTS, default "sim sim-composed", and $SECURITY, default "plain secure")
#
# Per real-time configuration, from tweezers-trials --trace --json (services/trials):
#   frame -> cmd   frame published -> command applied (e2e_us - sim_us of every traced frame)
#   exp -> cmd     exposure -> command applied (e2e_us: the sim's render inside)
#   misses         deadline misses over frames published, every reader (report.json)
#   monitor's      the monitor's own readers' miss events / those a machine stall covers /
#                  the cell's (beyond the timer floor, no stall: deadline_misses_cell),
#                  and the last over frames published; then every reader's misses (the
#                  monitor's last report's readers[]) less those during a machine stall
#   unexplained    misses the monitor could not attribute to a stage (its last report's
#                  readers[].causes.unexplained; the monitor writes it with --json-out)
# and per launch file, lockstep trials per second (scenario all). Run it on an idle
# machine: on a loaded one it measures the load.
set -euo pipefail
seconds=${1:-30}
rates=${2:-"500 1000"}
lockstep_trials=${3:-20}
build=${BUILD_DIR:-build}
domain=${TWEEZERS_DOMAIN:-90}
src=$(cd "$(dirname "$0")/../.." && pwd)
trials="$build/bin/tweezers-trials"
for exe in tweezers-trials tweezers-launch tweezers-container tweezers-sim tweezers-tracker \
  tweezers-servo tweezers-monitor; do
  [[ -x "$build/bin/$exe" ]] || { echo "no $build/bin/$exe (build it)" >&2; exit 2; }
done
command -v python3 > /dev/null || { echo "python3 is needed to read the reports" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

"$src/scripts/make_security.sh" "$work/security" > /dev/null

# A launch file's copy with absolute paths, its monitor writing JSON lines to $2.
launch_copy() {
  local name=$1 monitor_out=$2
  sed -e "s|\.\./|$src/config/|g" \
    -e "s|^\(    executable: tweezers-monitor\)$|\1\n    args: [\"--json-out\", \"$monitor_out\"]|" \
    "$src/config/launch/$name.yaml" > "$work/$name-$(basename "$monitor_out" .jsonl).yaml"
  echo "$work/$name-$(basename "$monitor_out" .jsonl).yaml"
}

# One real-time configuration: LAUNCH_NAME RATE SECURITY(plain|secure) -> a table row.
realtime_row() {
  local name=$1 rate=$2 sec=$3 tag="$1-$2-$3"
  local launch
  launch=$(launch_copy "$name" "$work/$tag.jsonl")
  local extra=()
  [[ $sec == secure ]] && extra=(--security "$work/security")
  # shellcheck disable=SC2086
  "$trials" --realtime --duration "$seconds" --camera-rate "$rate" --scenario all --trace \
    --json --domain "$domain" --launch "$launch" --out "$work/$tag" "${extra[@]}" \
    ${TRIALS_ARGS:-} > "$work/$tag.json" 2> "$work/$tag.log" || true
  python3 - "$name" "$rate" "$sec" "$work/$tag" "$work/$tag.json" "$work/$tag.jsonl" <<'PY'
import csv, glob, json, sys
name, rate, sec, out, report_path, monitor_path = sys.argv[1:]
def pct(v, q):
    if not v: return float("nan")
    v = sorted(v); return v[min(len(v) - 1, int(q * len(v)))]
frame, exposure = [], []
for path in glob.glob(out + "/trace_*.csv"):
    for row in csv.DictReader(open(path)):
        try:
            e2e, sim = float(row["e2e_us"]), float(row["sim_us"])
        except (KeyError, ValueError):
            continue
        exposure.append(e2e); frame.append(e2e - sim)
published = 0
try:
    report = json.load(open(report_path))
    misses = sum(s["deadline_misses"] for s in report["scenarios"])
    published = sum(s["frames_published"] for s in report["scenarios"])
    miss = "%.3f%%" % (100.0 * misses / published) if published else "-"
except Exception as e:
    miss = "no report (%s)" % type(e).__name__
unexplained = "-"
monitor_misses = "-"
try:
    last = [l for l in open(monitor_path) if l.strip()][-1]
    mon = json.loads(last)
    unexplained = str(sum(r["causes"].get("unexplained", 0) for r in mon["readers"]))
    events = sum(sum(t["events"].values()) for t in mon["misses"]["topics"])
    stalls = sum(t.get("machine_stall", 0) for t in mon["misses"]["topics"])
    cell = mon.get("deadline_misses_cell", "-")
    monitor_misses = "%d / %d / %s" % (events, stalls, cell)
    if published and cell != "-":
        monitor_misses += " (%.3f%%)" % (100.0 * cell / published)
    # Every reader (the monitor's in periods, the nodes' DDS counts), less those during a
    # machine stall.
    rest = sum(r["missed"] - r.get("machine_stall", 0) for r in mon["readers"])
    monitor_misses += "; all readers outside stalls %d" % rest
    if published:
        monitor_misses += " (%.3f%%)" % (100.0 * rest / published)
except Exception:
    pass
layout = "composed" if "composed" in name else "separate"
print("| %s | %s | %s | %.0f / %.0f | %.0f / %.0f | %s | %s | %s | %d |" % (
    layout, sec, rate, pct(frame, .5), pct(frame, .99), pct(exposure, .5), pct(exposure, .99),
    miss, monitor_misses, unexplained, len(frame)))
PY
}

lockstep_row() {
  local name=$1 launch
  launch=$(launch_copy "$name" "$work/$name-lockstep.jsonl")
  "$trials" --trials "$lockstep_trials" --scenario all --json --domain "$domain" \
    --launch "$launch" --out "$work/$name-lockstep" > "$work/$name-lockstep.json" \
    2> "$work/$name-lockstep.log" || true
  python3 - "$name" "$work/$name-lockstep.json" <<'PY'
import json, sys
name, path = sys.argv[1:]
try:
    s = json.load(open(path))["scenarios"]
    n = sum(x["trials"] for x in s); wall = sum(x["trials"] / x["trials_per_second"] for x in s)
    grasped = sum(x["grasped"] for x in s)
    print("| %s | %d | %.1f | %d |" % ("composed" if "composed" in name else "separate", n,
                                       n / wall, grasped))
except Exception as e:
    print("| %s | no report (%s) | | |" % (name, type(e).__name__))
PY
}

echo "Real time, ${seconds} s per row, scenario all (frame -> cmd: frame published -> command applied; exp -> cmd: exposure -> command applied)"
echo
echo "| layout | DDS | fps | frame -> cmd p50 / p99 [us] | exp -> cmd p50 / p99 [us] | deadline misses | monitor's misses / machine stalls / cell (over frames) | unexplained | frames traced |"
echo "|---|---|---|---|---|---|---|---|---|"
for rate in $rates; do
  for sec in ${SECURITY:-plain secure}; do
    for name in ${LAYOUTS:-sim sim-composed}; do realtime_row "$name" "$rate" "$sec"; done
  done
done
echo
echo "Lockstep, $lockstep_trials trials per scenario, scenario all"
echo
echo "| layout | trials | trials/s | grasped |"
echo "|---|---|---|---|"
for name in ${LAYOUTS:-sim sim-composed}; do lockstep_row "$name"; done
