#!/usr/bin/env bash
# Does recording disturb the pipeline? Runs the real-time sim pipeline (tweezers-trials
# --realtime, 500 fps by the launch file) for SECONDS of trials without a recorder, then
# for SECONDS again with tweezers-record taking every topic with full frames, and prints
# side by side the deadline misses (every node's readers), the end-to-end latency
# (exposure to command applied) p50/p99, and what the recorder took and dropped.
#
#   scripts/bench_record_overhead.sh [BUILD_DIR] [DOMAIN] [SECONDS] [OUT_FILE] [SCENARIO]
#   scripts/bench_record_overhead.sh build 90 60 /var/tmp/tweezers_overhead.mcap plane_slide
#
# Target: no more misses with the recorder than without, p99 within 5%.
#
# Every frame is 1.31 MB of CDR: 60 s at 500 fps is ~39 GB, more than a 24 GB tmpfs
# holds, so the default OUT_FILE is on the disk, which must then take 655 MB/s or the
# recorder drops (counted, per topic, in the last lines). It is removed afterwards; KEEP=1
# keeps it and the runs' reports and logs.
# Environment: RECORD_RT_PRIORITY (default 1: SCHED_FIFO above every normal thread, so
# the recorder is not starved, and below every pipeline thread, so it never pre-empts
# one), QUEUE_FRAMES (default 128: frames the recorder may hold behind a slow write),
# WRITER_PRIORITY (default auto: the recorder's writer thread SCHED_IDLE, raised to
# normal only while its queue backs up), CAMERA_RATE (default: the launch file's 500
# fps). The recorder's CPU per thread (from /proc) is printed at the end. Run it on an
# idle machine: its
# figures are the machine's as much as the code's.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=${1:-build}
domain=${2:-90}
seconds=${3:-60}
out=${4:-/var/tmp/tweezers_overhead.mcap}
scenario=${5:-plane_slide}
rt_priority=${RECORD_RT_PRIORITY:-1}
queue_frames=${QUEUE_FRAMES:-128}
writer_priority=${WRITER_PRIORITY:-auto}
work=$(mktemp -d /tmp/record_overhead.XXXXXX)
recorder=""
cleanup() {
  if [ -n "$recorder" ]; then kill "$recorder" 2>/dev/null || true; wait "$recorder" 2>/dev/null || true; fi
  if [ "${KEEP:-0}" = 1 ]; then
    echo "kept $out and $work (reports and logs)" >&2
  else
    rm -f "$out"
    rm -rf "$work"
  fi
}
trap cleanup EXIT

trials() {  # name: one run of the trials, its JSON report in $work/name.json
  local rate=()
  [ -n "${CAMERA_RATE:-}" ] && rate=(--camera-rate "$CAMERA_RATE")
  if ! "$build/bin/tweezers-trials" --realtime --scenario "$scenario" --duration "$seconds" \
      --seed 1 --json --domain "$domain" --out "$work/$1" "${rate[@]}" \
      > "$work/$1.json" 2> "$work/$1.log"; then
    echo "tweezers-trials ($1) failed:" >&2
    tail -20 "$work/$1.log" >&2
    exit 1
  fi
}

echo "without the recorder: $seconds s of $scenario trials on domain $domain ..." >&2
trials without

echo "with the recorder (every topic, full frames, to $out) ..." >&2
"$build/bin/tweezers-record" --domain "$domain" --out "$out" --frames all --json \
  --rt-priority "$rt_priority" --queue-frames "$queue_frames" --ready-file "$work/ready" \
  --writer-priority "$writer_priority" \
  > "$work/record.json" 2> "$work/record.log" &
recorder=$!
for _ in $(seq 150); do
  [ -e "$work/ready" ] && break
  kill -0 "$recorder" 2>/dev/null || { echo "tweezers-record exited:" >&2; cat "$work/record.log" >&2; exit 1; }
  sleep 0.2
done
[ -e "$work/ready" ] || { echo "tweezers-record not ready after 30 s" >&2; exit 1; }
trials with
# The recorder's CPU per thread over the run (utime + stime, clock ticks), before it exits.
tick=$(getconf CLK_TCK)
for s in /proc/"$recorder"/task/*/stat; do
  sed -E 's/^[0-9]+ \((.*)\) [A-Z] (([^ ]+ ){10})([0-9]+) ([0-9]+).*/\1 \4 \5/' "$s"
done 2>/dev/null | awk -v t="$tick" '{c[$1] += ($2 + $3) / t; n[$1]++}
  END {for (k in c) printf "  recorder thread %-16s x%-2d %8.1f s CPU\n", k, n[k], c[k]}' \
  | sort -k5 -nr > "$work/record_cpu.txt" || true
kill -INT "$recorder"
wait "$recorder" || { echo "tweezers-record failed:" >&2; cat "$work/record.log" >&2; exit 1; }
recorder=""

python3 - "$work/without.json" "$work/with.json" "$work/record.json" <<'EOF'
import json, sys

runs = [json.load(open(p)) for p in sys.argv[1:3]]
rec = json.load(open(sys.argv[3]))

def scenarios(r):
    return {s["scenario"]: s for s in r["scenarios"]}

print(f"{'':28}{'without':>14}{'with recorder':>16}{'change':>10}")
for name in scenarios(runs[0]):
    a, b = scenarios(runs[0])[name], scenarios(runs[1]).get(name)
    if b is None:
        continue
    rows = [
        ("frames", a["frames"], b["frames"]),
        ("deadline misses", a["deadline_misses"], b["deadline_misses"]),
        ("e2e p50 [us]", a["e2e_latency_us"]["p50"], b["e2e_latency_us"]["p50"]),
        ("e2e p99 [us]", a["e2e_latency_us"]["p99"], b["e2e_latency_us"]["p99"]),
        ("success rate", a["success_rate"], b["success_rate"]),
    ]
    print(name)
    for label, x, y in rows:
        change = f"{(y - x) / x * 100:+.1f}%" if x else "-"
        fmt = (lambda v: f"{v:.1f}") if isinstance(x, float) else str
        print(f"  {label:26}{fmt(x):>14}{fmt(y):>16}{change:>10}")
    misses_ok = b["deadline_misses"] <= a["deadline_misses"]
    p99_ok = b["e2e_latency_us"]["p99"] <= 1.05 * a["e2e_latency_us"]["p99"]
    print(f"  target: misses not above without: {'yes' if misses_ok else 'NO'}; "
          f"p99 within 5%: {'yes' if p99_ok else 'NO'}")
frames = rec["topics"].get("camera/frame", {})
published = sum(s.get("frames_published", s["frames"]) for s in runs[1]["scenarios"])
print("wall time of the trials: " + ", ".join(f"{r['wall_s']:.0f} s" for r in runs))
for topic, t in sorted(rec["topics"].items()):
    print(f"  recorded {topic:20} taken {t['taken']:>8}  dropped {t['dropped']:>8}")
print(f"  camera/frame lost before the recorder (frame_seq gaps): {frames.get('lost_before', 0)}")
print(f"recorder: {rec['messages']} messages, {rec['file_bytes'] / 1e9:.2f} GB, "
      f"{rec['record_mb_per_s']:.0f} MB/s over its {rec['seconds']:.0f} s (pipeline start to report); "
      f"camera/frame taken "
      f"{frames.get('taken', 0)} (sim published {published} during the trials), dropped "
      f"{rec['dropped']}, queue peak {rec['queue_peak_frames']} frames, write error "
      f"'{rec['write_error']}', writer thread {rec.get('writer_priority', '?')} "
      f"(raised {rec.get('priority_raises', 0)} times)")
EOF
cat "$work/record_cpu.txt" 2>/dev/null || true
