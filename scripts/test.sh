#!/usr/bin/env bash
# Set-up, build with warnings as errors, then the whole suite in parallel with a summary:
# "test: N passed, N failed, N skipped". A test that skips (GTEST_SKIP, or its
# SKIP_RETURN_CODE) shows as Skipped, not Passed. With CI=true a skipped test labelled
# ci_required fails the run: CI's machine has what it needs (root, namespaces), so its
# skipping would hide that the test no longer runs.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build_dir=${BUILD_DIR:-build}
CMAKE_ARGS="-DTWEEZERS_WERROR=ON ${CMAKE_ARGS:-}" BUILD_DIR="$build_dir" scripts/setup.sh
# Shared-memory segments left by a crashed run would confuse the next one.
fastdds shm clean >/dev/null 2>&1 || true
log=$(mktemp)
trap 'rm -f "$log"' EXIT
set +e
ctest --test-dir "$build_dir" -j "${JOBS:-$(nproc)}" --output-on-failure --timeout 300 "$@" \
  2>&1 | tee "$log"
rc=${PIPESTATUS[0]}
set -e
bash scripts/test_summary.sh "$log" "$build_dir" || rc=$((rc == 0 ? 1 : rc))
exit "$rc"
