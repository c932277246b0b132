#!/usr/bin/env bash
# tweezers-frame-grabber against Aravis's fake GigE Vision camera on loopback, and the
# V4L2/OpenCV path on the same machine where a /dev/video device exists: frames per
# second, CPU per frame (the whole grabber process: Aravis's stream thread, Fast DDS),
# source-ready -> Frame published latency p50/p99 (for Aravis: buffer complete in the
# stream thread -> publish_loan returned), lost and incomplete frames, and for the fake
# camera (whose clock is CLOCK_REALTIME) the camera-clock mapping's error.
#
#   bench/frame_grabber/bench_aravis.sh [SECONDS] [RATE_HZ] [WIDTHxHEIGHT]
#   (defaults: 10 s, 200 Hz, 1280x1024; build dir: $BUILD_DIR or ./build; DDS domain:
#    $TWEEZERS_DOMAIN or 90)
set -euo pipefail
seconds=${1:-10}
rate=${2:-200}
geometry=${3:-1280x1024}
width=${geometry%x*}
height=${geometry#*x}
build=${BUILD_DIR:-build}
domain=${TWEEZERS_DOMAIN:-90}
grabber="$build/bin/tweezers-frame-grabber"
fake=$(command -v arv-fake-gv-camera-0.8 || true)
[[ -x "$grabber" ]] || { echo "no $grabber (build tweezers-frame-grabber)" >&2; exit 2; }
[[ -n "$fake" ]] || { echo "arv-fake-gv-camera-0.8 not found (Debian: aravis-tools)" >&2; exit 2; }
export FASTRTPS_DEFAULT_PROFILES_FILE=${FASTRTPS_DEFAULT_PROFILES_FILE:-config/qos/tweezers.xml}
count=$((seconds * rate))
serial="TB$$"
work=$(mktemp -d)
fake_pid=""
cleanup() {
  [[ -n "$fake_pid" ]] && kill "$fake_pid" 2>/dev/null && wait "$fake_pid" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT

# The fake camera answers on 127.0.0.1:3956 only: one at a time (the test holds the same lock).
exec 9>/tmp/tweezers-arv-fake-gvcp-3956.lock
flock 9
"$fake" -i 127.0.0.1 -s "$serial" > "$work/fake.log" 2>&1 &
fake_pid=$!
sleep 0.5
cat > "$work/aravis.yaml" <<YAML
source: {type: aravis, location: Aravis-Fake-$serial}
roi: {x: 0, y: 0, width: $width, height: $height}
rate_hz: $rate
exposure_us: 1000
aravis: {pixel_format: Mono8, packet_size: 8192, buffers: 16}
YAML
echo "aravis fake GigE camera, ${width}x${height} Mono8 at $rate Hz, $count frames:"
"$grabber" --config "$work/aravis.yaml" --count "$count" --stats --domain "$domain" \
  --camera-rate "$rate" --log-level warn | tail -n 1

device=$(ls /dev/video* 2>/dev/null | head -n 1 || true)
if [[ -n "$device" ]]; then
  cat > "$work/v4l2.yaml" <<YAML
source: {type: camera, location: $device}
roi: {x: 0, y: 0, width: 0, height: 0}
rate_hz: 0
YAML
  echo "V4L2/OpenCV $device, as the device delivers, $count frames (latency: grab returned -> published):"
  "$grabber" --config "$work/v4l2.yaml" --count "$count" --stats --domain "$domain" \
    --log-level warn | tail -n 1
else
  echo "V4L2/OpenCV: no /dev/video* device on this machine, not run"
fi
