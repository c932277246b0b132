#!/usr/bin/env bash
# CPU per camera frame of every process of the real-time sim pipeline, per thread: starts
# `tweezers-trials --realtime` for a while, lets it settle, then measures each node (sim,
# tracker, servo, monitor) and the trial runner over a window with scripts/thread_cpu.sh.
#
#   scripts/cpu_per_frame.sh [BUILD_DIR] [DOMAIN] [WINDOW_S] [FPS] [-- TRIALS_ARGS...]
#   scripts/cpu_per_frame.sh build 86 10 500
#   TWEEZERS_SAMPLE_TIMERS=dds scripts/cpu_per_frame.sh build 86 10 500   # Fast DDS's timers
#   scripts/cpu_per_frame.sh build 86 10 500 -- --launch config/launch/sim-composed.yaml
#
# Target (docs/design/cpu-cost.md): each node's total at most 3x its algorithm's time per
# frame plus 30 us. STACKS=1 names Fast DDS's threads from gdb stacks first (stops each
# process for a moment; the window starts SETTLE_S, default 8, later). Run it on an idle
# machine for figures.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=${1:-build}
domain=${2:-86}
window=${3:-10}
fps=${4:-500}
shift $(($# < 4 ? $# : 4))
[[ ${1:-} == -- ]] && shift
extra=("$@")
settle=${SETTLE_S:-8}
bin=$build/bin
[[ -x $bin/tweezers-trials ]] || { echo "cpu_per_frame.sh: no $bin/tweezers-trials (build it)" >&2; exit 2; }
out=$(mktemp -d /tmp/cpu_per_frame.XXXXXX)
stacks=()
extra_s=0
[[ ${STACKS:-0} == 1 ]] && { stacks=(--stacks --after "$settle"); extra_s=$((60 + settle)); }
duration=$((settle + window + extra_s + 20))
"$bin/tweezers-trials" --realtime --camera-rate "$fps" --duration "$duration" --domain "$domain" \
  --scenario plane_slide --out "$out" "${extra[@]}" > "$out/trials.log" 2>&1 &
runner=$!
trap 'kill "$runner" 2>/dev/null || true; wait "$runner" 2>/dev/null || true' EXIT
sleep "$settle"
pids=()
# A composed launch file (-- --launch config/launch/sim-composed.yaml) runs its nodes in
# one tweezers-container, measured as one process; its threads carry the nodes' work.
container=$(pgrep -f "bin/tweezers-container .*--domain $domain( |$)" | head -1 || true)
[[ -n $container ]] && pids+=("$container")
for name in sim tracker servo monitor; do
  p=$(pgrep -f "bin/tweezers-$name .*--domain $domain( |$)" | head -1 || true)
  [[ -n $p ]] && pids+=("$p") || [[ -n $container ]] ||
    echo "no tweezers-$name on domain $domain yet" >&2
done
pids+=("$runner")
scripts/thread_cpu.sh --seconds "$window" --fps "$fps" "${stacks[@]}" "${pids[@]}"
wait "$runner" || true
trap - EXIT
echo
tail -n 8 "$out/trials.log"
echo "report and log: $out"
