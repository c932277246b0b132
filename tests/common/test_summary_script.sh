#!/usr/bin/env bash
# scripts/test_summary.sh on a ctest log: counts passed, failed and skipped, and with
# CI=true fails only when a skipped test carries the label ci_required.
set -euo pipefail
summary=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cat >"$dir/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.22)
project(summary NONE)
enable_testing()
add_test(NAME ok COMMAND sh -c "echo fine")
add_test(NAME skips COMMAND sh -c "echo '[  SKIPPED ] 1 test'")
add_test(NAME skips_required COMMAND sh -c "echo '[  SKIPPED ] 1 test'")
add_test(NAME fails COMMAND sh -c "exit 1")
set_tests_properties(skips skips_required PROPERTIES SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
set_tests_properties(skips_required PROPERTIES LABELS ci_required)
CMAKE
cmake -S "$dir" -B "$dir/b" >/dev/null
ctest --test-dir "$dir/b" >"$dir/log" 2>&1 || true
out=$(CI= bash "$summary" "$dir/log" "$dir/b")
echo "$out"
[ "$(echo "$out" | tail -1)" = "test: 1 passed, 1 failed, 2 skipped" ] || { echo "wrong counts"; exit 1; }
if CI=true bash "$summary" "$dir/log" "$dir/b" >"$dir/ci" 2>&1; then
  echo "CI=true did not fail on a skipped ci_required test"; exit 1
fi
grep -q "skips_required is required in CI" "$dir/ci" || { cat "$dir/ci"; exit 1; }
# Without the required test skipping, CI passes.
grep -v "skips_required" "$dir/log" >"$dir/log2"
CI=true bash "$summary" "$dir/log2" "$dir/b" >/dev/null
echo "test_summary.sh: ok"
