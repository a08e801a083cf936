#!/usr/bin/env bash
# ctest ReportInBrowser (label browser): an episode and a two-episode
# experiment with --bands, `mpteb report` on both, then
# report_browser_test.py loads the pages in headless Chromium.  Skipped (exit 77) only when Chromium or its driver is absent.
# Usage: report_browser_test.sh MPTEB_TOOL SOURCE_DIR WORK_DIR
set -euo pipefail
tool=$1
source_dir=$2
work=$3

for program in /usr/bin/chromium /usr/bin/chromedriver; do
  if [ ! -x "$program" ]; then
    echo "SKIP: $program is not installed (Debian packages chromium and" \
         "chromium-driver; scripts/install_deps.sh installs them)"
    exit 77
  fi
done

rm -rf "$work"
mkdir -p "$work"
"$tool" run --scenario "$source_dir/tests/experiments/fixtures/oncoming.yaml" \
  --planner mpteb --out "$work/episode" --bands --render >"$work/run.log"
"$tool" report "$work/episode" | tee "$work/report.log"
grep -qx "wrote: $work/episode/report/index.html" "$work/report.log" || {
  echo "FAIL: mpteb report did not print 'wrote: $work/episode/report/index.html'"
  exit 1
}
# An experiment folder: two short episodes with their bands.
cat >"$work/grid.yaml" <<GRID
name: browser
scenarios: [$source_dir/tests/experiments/fixtures/oncoming.yaml]
planners: [teb]
seeds: [1, 2]
variants:
  - {name: short, scenario: {simulation: {duration: 3}}}
GRID
"$tool" experiment "$work/grid.yaml" --out "$work/experiment" --jobs 1 \
  --bands >"$work/experiment.log" 2>&1
"$tool" report "$work/experiment" | tee -a "$work/report.log"
# Debian's python3 with python3-selenium, whatever python3 is first on PATH.
/usr/bin/python3 "$source_dir/tests/experiments/report_browser_test.py" \
  "$work/episode/report" "$work/experiment/report" "$work"
