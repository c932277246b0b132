#!/usr/bin/env bash
# Set-up, build with warnings as errors, then the whole suite in parallel with a summary.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build_dir=${BUILD_DIR:-build}
CMAKE_ARGS="-DTWEEZERS_WERROR=ON ${CMAKE_ARGS:-}" BUILD_DIR="$build_dir" scripts/setup.sh
# Shared-memory segments left by a crashed run would confuse the next one.
fastdds shm clean >/dev/null 2>&1 || true
ctest --test-dir "$build_dir" -j "${JOBS:-$(nproc)}" --output-on-failure --timeout 300 "$@"
