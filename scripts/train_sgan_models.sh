#!/bin/bash
# Trains the five leave-one-out SGAN-20VP-20 models (models/sgan/) one after
# another, each resumed from its file if one exists, so the script can be
# stopped at any time and started again (`mpteb predict train --resume`
# continues exactly).  Long: ~1.6-2 h of one core per scene; run it in the
# background, e.g.
#   setsid nohup scripts/train_sgan_models.sh out/sgan_training > log 2>&1 &
# Files: OUT_DIR/<scene>_12.json (model + resume state, ~6 MB) and
# OUT_DIR/<scene>.log; a scene without a file there starts from
# models/sgan/training/<scene>_12.json.xz when that exists.  Extra
# arguments go to `mpteb predict train`.
# Note: with kernel.sched_autogroup_enabled=1 (Debian's default) nice only
# ranks processes within one autogroup (the processes descending from one
# setsid(2) call): a trainer started with setsid or from another terminal
# takes a full share of the cores from builds whatever its nice value.
# Started with its own autogroup (`setsid scripts/...`, its pid is then its
# sid), the script therefore gives that autogroup nice 19
# (/proc/self/autogroup), so that builds and tests in other autogroups get
# the cores first.  For benchmarks pause it anyway (`pkill -STOP -f
# mpteb_train`, then -CONT): it still shares caches and memory bandwidth.
# SCENES (default "zara1 zara2 univ hotel eth") picks the scenes, e.g. two
# instances with disjoint lists use both cores.
# Usage: [SCENES="..."] scripts/train_sgan_models.sh OUT_DIR [MPTEB] [-- ARGS...]
set -euo pipefail
out=${1:?usage: scripts/train_sgan_models.sh OUT_DIR [MPTEB] [-- ARGS...]}
shift
mpteb=build/experiments/mpteb
if [ $# -gt 0 ] && [ "$1" != "--" ]; then mpteb=$1; shift; fi
if [ $# -gt 0 ] && [ "$1" = "--" ]; then shift; fi
[ -x "$mpteb" ] || { echo "no $mpteb: run make build first" >&2; exit 1; }
mkdir -p "$out"
# Only when started with setsid (sid = pid): otherwise the autogroup is the
# caller's (its shell, its builds), which must keep its priority.
if [ "$(ps -o sid= -p $$ | tr -d ' ')" = "$$" ] && [ -w /proc/self/autogroup ]; then
  echo 19 > /proc/self/autogroup || true
fi
for scene in ${SCENES:-zara1 zara2 univ hotel eth}; do
  file="$out/${scene}_12.json"
  # A scene whose model is committed (models/sgan/README.md) is finished.
  if [ ! -f "$file" ] && [ -f "models/sgan/${scene}_12.json" ]; then
    echo "$(date) $scene: models/sgan/${scene}_12.json exists, skipped" >> "$out/$scene.log"
    continue
  fi
  # A training interrupted earlier and committed to the repository
  # (models/sgan/training/README.md) continues from there.
  saved="models/sgan/training/${scene}_12.json.xz"
  if [ ! -f "$file" ] && [ -f "$saved" ]; then
    xz -dc "$saved" > "$file.tmp" && mv "$file.tmp" "$file"
  fi
  resume=()
  [ -f "$file" ] && resume=(--resume "$file")
  echo "$(date) $scene: start" >> "$out/$scene.log"
  "$mpteb" predict train --scene "$scene" --out "$file" "${resume[@]}" \
    --threads 1 "$@" >> "$out/$scene.log" 2>&1
  echo "$(date) $scene: done" >> "$out/$scene.log"
done
