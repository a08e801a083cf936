#!/bin/bash
# Runs mpteb_bench ROUNDS times (each --benchmark_repetitions=5) on the
# benchmarks matching FILTER and prints, per benchmark, every round's median
# and the median of those: on a shared machine one run can be slowed as a
# whole, and several runs spread over minutes show it.
# Usage: scripts/bench_medians.sh FILTER [ROUNDS] [BUILD_DIR]
set -euo pipefail
filter=${1:?usage: scripts/bench_medians.sh FILTER [ROUNDS] [BUILD_DIR]}
rounds=${2:-5}
build=${3:-build}
bench="$build/experiments/mpteb_bench"
[ -x "$bench" ] || { echo "no $bench: run make build first" >&2; exit 1; }
out=$(mktemp)
trap 'rm -f "$out"' EXIT
for r in $(seq "$rounds"); do
  "$bench" --benchmark_filter="$filter" --benchmark_repetitions=5 \
    --benchmark_report_aggregates_only=true 2>/dev/null |
    awk -v r="$r" '$1 ~ /_median$/ {print r, $1, $2, $3}' >> "$out"
done
python3 - "$out" <<'PY'
import collections, statistics, sys
rounds = collections.OrderedDict()
for line in open(sys.argv[1]):
    r, name, value, unit = line.split()
    rounds.setdefault(name[:-len('_median')], []).append((float(value), unit))
for name, values in rounds.items():
    unit = values[0][1]
    xs = [v for v, _ in values]
    print(f"{name:60s} {' '.join(f'{x:7.3g}' for x in xs)}   median {statistics.median(xs):.3g} {unit}")
PY
