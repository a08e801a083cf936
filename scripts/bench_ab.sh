#!/bin/bash
# A/B comparison of two builds on a shared, noisy machine: ROUNDS rounds,
# each running the benchmarks matching FILTER with build A then build B
# (--benchmark_repetitions=5 each, A and B seconds apart, the order
# alternating between rounds); prints per benchmark every round's B/A ratio
# of medians and the median ratio.  Usage:
#   scripts/bench_ab.sh BUILD_A BUILD_B FILTER [ROUNDS]
set -euo pipefail
a=${1:?usage: scripts/bench_ab.sh BUILD_A BUILD_B FILTER [ROUNDS]}
b=${2:?usage}
filter=${3:?usage}
rounds=${4:-6}
out=$(mktemp)
trap 'rm -f "$out"' EXIT
run() {
  "$1/experiments/mpteb_bench" --benchmark_filter="$filter" \
    --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
    2>/dev/null | awk -v r="$3" -v w="$2" '$1 ~ /_median$/ {print r, w, $1, $2}' >> "$out"
}
for r in $(seq "$rounds"); do
  if [ $((r % 2)) -eq 1 ]; then run "$a" A "$r"; run "$b" B "$r"
  else run "$b" B "$r"; run "$a" A "$r"; fi
done
python3 - "$out" <<'PY'
import collections, statistics, sys
v = collections.defaultdict(dict)
for line in open(sys.argv[1]):
    r, w, name, value = line.split()
    v[name[:-len('_median')]].setdefault(r, {})[w] = float(value)
for name, rounds in v.items():
    ratios = [x['B'] / x['A'] for x in rounds.values() if 'A' in x and 'B' in x]
    a = statistics.median(x['A'] for x in rounds.values())
    b = statistics.median(x['B'] for x in rounds.values())
    print(f"{name:50s} A {a:7.3g}  B {b:7.3g}  B/A per round {' '.join(f'{q:.3f}' for q in ratios)}  median {statistics.median(ratios):.3f}")
PY
