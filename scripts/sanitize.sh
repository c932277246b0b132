#!/usr/bin/env bash
# Set-up, a build with AddressSanitizer + UndefinedBehaviorSanitizer (build-asan, warnings
# as errors, no benchmarks: they are not part of the suite), then the whole suite, the
# libFuzzer targets included. Every process the tests start inherits the sanitizer options
# below, so a report from a service started by an integration test is not lost in a pipe:
# each goes to a file under $BUILD_DIR/sanitizer/, and the run fails if any was written.
#
#   scripts/sanitize.sh              everything
#   scripts/sanitize.sh -L fuzz      extra arguments go to ctest
#
# Environment: BUILD_DIR (default: build-asan), JOBS (default: nproc),
# TWEEZERS_TEST_DOMAIN_BASE (default 1; give another when a second suite runs at once).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
root=$PWD
build_dir=${BUILD_DIR:-build-asan}
CMAKE_ARGS="-DTWEEZERS_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTWEEZERS_WERROR=ON \
-DTWEEZERS_BUILD_BENCH=OFF -DTWEEZERS_TEST_DOMAIN_BASE=${TWEEZERS_TEST_DOMAIN_BASE:-1} \
${CMAKE_ARGS:-}" BUILD_DIR="$build_dir" scripts/setup.sh

reports=$root/$build_dir/sanitizer
rm -rf "$reports"
mkdir -p "$reports"
# halt_on_error: the first report ends the process, so a test cannot pass after one.
# new_delete_type_mismatch=0: Debian's Fast DDS 2.9.1 allocates its Statistics module's
# readers and writers as StatisticsReaderImpl/StatisticsWriterImpl (64 bytes) and deletes
# them through RTPSReader/RTPSWriter (56 bytes) when a participant is deleted, in every
# DDS process; the check cannot be suppressed by library, so it is off (our own classes
# are still covered by the other checks and by -Wdelete-non-virtual-dtor).
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:new_delete_type_mismatch=0:\
strict_init_order=1:check_initialization_order=1:log_path=$reports/asan"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:log_path=$reports/ubsan"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0"
fastdds shm clean >/dev/null 2>&1 || true
status=0
ctest --test-dir "$build_dir" -j "${JOBS:-$(nproc)}" --output-on-failure --timeout 600 "$@" ||
  status=$?
fastdds shm clean >/dev/null 2>&1 || true

# A report is a file with an error in it; a file holding only a sanitizer's warning (the
# printf interceptor not knowing a format some library uses) is shown, not failed on.
if compgen -G "$reports/*" >/dev/null; then
  for f in "$reports"/*; do
    if grep -qE "ERROR: |runtime error" "$f"; then
      echo "==== sanitizer report: $f" >&2
      head -60 "$f" >&2
      status=1
    else
      echo "==== sanitizer warning (not an error): $f" >&2
      head -5 "$f" >&2
    fi
  done
fi
exit $status
