#!/bin/bash
# Runs every libFuzzer target of FUZZ_DIR (make fuzz) for SECONDS each,
# starting from a copy of its seed corpus (tests/fuzz/corpus/<reader>/, left
# unchanged), and prints per target the executions and findings.  Exit 1
# when any target found a crash, a leak or a timeout; its input is kept in
# FUZZ_DIR/findings/<reader>/ (turn it into a regression test).
#   scripts/run_fuzzers.sh FUZZ_DIR [SECONDS]
set -euo pipefail
dir=${1:?usage: scripts/run_fuzzers.sh FUZZ_DIR [SECONDS]}
seconds=${2:-30}
src=$(cd "$(dirname "$0")/.." && pwd)
failed=0
passed=0
for reader in scenario params experiment model_file; do
  fuzzer="$dir/tests/fuzz/fuzz_$reader"
  work="$dir/corpus/$reader"
  findings="$dir/findings/$reader"
  rm -rf "$work" "$findings"
  mkdir -p "$work" "$findings"
  log="$dir/fuzz_$reader.log"
  rc=0
  ASAN_OPTIONS=detect_leaks=1 "$fuzzer" -max_total_time="$seconds" \
    -max_len=8192 -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$findings/" "$work" "$src/tests/fuzz/corpus/$reader" \
    > "$log" 2>&1 || rc=$?
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  found=$(find "$findings" -type f | wc -l)
  echo "fuzz_$reader: ${seconds} s, $execs executions, $found findings (exit $rc)"
  if [ "$rc" -ne 0 ] || [ "$found" -ne 0 ]; then
    failed=1
    grep -E 'ERROR|SUMMARY|==[0-9]+==|Test unit written' "$log" | head -n 20 || true
  else
    passed=$((passed + 1))
  fi
done
echo "fuzz: $passed passed, $((4 - passed)) failed"
exit "$failed"
