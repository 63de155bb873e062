#!/usr/bin/env bash
# Runs every libFuzzer harness of a fuzz build (tests/fuzz) for a number of seconds each.
#   scripts/run-fuzzers.sh <build-dir> <seconds> [harness ...]
# Seeds: tests/fuzz/corpus/<harness>/ (read only); the growing corpus and any finding
# (crash-*, leak-*, timeout-*, oom-*) go to out/fuzz/<harness>/. Exit 1 when a harness
# found something: keep the input as tests/fuzz/regressions/<harness>/<name>, fix it.
set -uo pipefail
build=${1:?usage: run-fuzzers.sh <build-dir> <seconds> [harness ...]}
seconds=${2:?seconds per harness}
shift 2
harnesses=("$@")
[ ${#harnesses[@]} -eq 0 ] && harnesses=(experiment image_header segment_grades paraview_preset phantom_spec view_state figure)
found=0
for h in "${harnesses[@]}"; do
  bin="$build/bin/fuzz_$h"
  [ -x "$bin" ] || { echo "stenomap: error: $bin: not built (make fuzz builds it)" >&2; exit 2; }
  work="out/fuzz/$h"
  mkdir -p "$work/corpus"
  log="$work/fuzz.log"
  # -timeout: an input that takes longer is a hang, a finding; -rss_limit_mb: as is memory.
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$work/" "$work/corpus" "tests/fuzz/corpus/$h" >"$log" 2>&1
  rc=$?
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  artifacts=$(ls "$work" | grep -E '^(crash|leak|timeout|oom|slow-unit)-' || true)
  if [ $rc -ne 0 ] || [ -n "$artifacts" ]; then
    found=1
    echo "fuzz_$h: FINDING after ${runs:-?} runs (exit $rc): ${artifacts:-see $log}"
    grep -m3 -E 'ERROR|SUMMARY|runtime error|uncaught' "$log" | sed 's/^/    /'
  else
    echo "fuzz_$h: ${runs:-?} runs in ${seconds} s, nothing found"
  fi
done
exit $found
