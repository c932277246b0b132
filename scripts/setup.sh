#!/usr/bin/env bash
# Installs what the build and the tests need from Debian 12's packages (skipping what is
# already installed), then configures and builds with every core.
#
#   scripts/setup.sh            install + build
#   scripts/setup.sh --no-build install only
#
# Environment: BUILD_DIR (default: build), CMAKE_ARGS (extra configure arguments),
# JOBS (default: nproc).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

packages=(
  build-essential cmake pkg-config git ca-certificates ccache
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libeigen3-dev libopencv-dev liburdfdom-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev nlohmann-json3-dev libcli11-dev libssl-dev libtinyxml2-dev
  python3 python3-matplotlib  # scripts/plot_trials.py: the reports' figures
  clang clang-format libclang-rt-14-dev
  iproute2 openssl procps
  libzstd-dev liblz4-dev zlib1g-dev  # MCAP chunk compression and CRC-32 (services/record)
  libaravis-dev libusb-1.0-0-dev aravis-tools  # GigE / USB3 Vision cameras; the fake camera for tests
  libcpp-httplib-dev  # the monitor's HTTP server (dashboard, /metrics)
  chromium prometheus  # tests: the dashboard in a headless browser, promtool check metrics
  slurm-wlm munge parallel  # tweezers-study: plots, the Slurm test, a workstation
  libvisp-vs-dev libvisp-blob-dev  # optional: the ViSP comparisons in bench/
)

# Node and npm run the reference MCAP reader check (tests/record/js): Debian's packages
# where no node is installed (a machine that has another build of node keeps it).
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup: installing packages needs root (run as root or with sudo)" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#packages[@]} Debian packages already installed"
fi

# The reference reader (@mcap/core) for tests/record, pinned by its package-lock.json.
if [ ! -d tests/record/js/node_modules/@mcap/core ]; then
  if command -v npm >/dev/null 2>&1; then
    (cd tests/record/js && npm ci --no-audit --no-fund --loglevel=error) ||
      echo "setup: npm ci in tests/record/js failed: the @mcap/core check will skip" >&2
  else
    echo "setup: no npm: the @mcap/core check in tests/record will skip" >&2
  fi
fi

[ "${1:-}" = "--no-build" ] && exit 0

build_dir=${BUILD_DIR:-build}
jobs=${JOBS:-$(nproc)}
# Paths under the source root hash as relative ones, so every clone shares ccache entries.
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
# shellcheck disable=SC2086
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release ${CMAKE_ARGS:-} >/dev/null
cmake --build "$build_dir" -j "$jobs"
echo "setup: built in $build_dir"
