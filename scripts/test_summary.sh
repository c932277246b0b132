#!/usr/bin/env bash
# test_summary.sh CTEST_LOG BUILD_DIR: the closing line of a ctest run,
# "test: N passed, N failed, N skipped", and the names of the skipped tests. With
# CI=true, exits 1 when a skipped test carries the label ci_required.
set -euo pipefail
log=$1 build_dir=$2
total=$(sed -nE 's/.*tests passed, [0-9]+ tests? failed out of ([0-9]+).*/\1/p' "$log" | tail -1)
failed=$(sed -nE 's/.*tests passed, ([0-9]+) tests? failed out of [0-9]+.*/\1/p' "$log" | tail -1)
mapfile -t skipped < <(sed -nE 's/^[[:space:]]+[0-9]+ - (.*) \(Skipped\)$/\1/p' "$log")
total=${total:-0} failed=${failed:-0}
passed=$((total - failed - ${#skipped[@]}))
for t in "${skipped[@]}"; do echo "test: skipped: $t (its log says what it needs)"; done
rc=0
if [ "${CI:-}" = "true" ] && ((${#skipped[@]})); then
  mapfile -t required < <(ctest --test-dir "$build_dir" -N -L ci_required |
    sed -nE 's/^[[:space:]]*Test[[:space:]]+#[0-9]+: (.*)$/\1/p')
  for t in "${skipped[@]}"; do
    for r in "${required[@]}"; do
      if [ "$t" = "$r" ]; then
        echo "test: $t is required in CI (label ci_required) but skipped" >&2
        rc=1
      fi
    done
  done
fi
echo "test: $passed passed, $failed failed, ${#skipped[@]} skipped"
exit "$rc"
