#!/usr/bin/env bash
# Accuracy table for issue #2: gbaram-slam on the Radish logs, scored with the
# Kümmerle et al. 2009 relations by gbaram-eval.
#
#   [PRESETS="default loops paper"] tools/accuracy-table.sh [BUILD_DIR] [DATA_DIR] [SEEDS]
#
# Runs every log x preset (default: config/gbaram-slam.ini, loops:
# config/gbaram-slam-loops.ini, paper: config/paper.ini) x odometry (off, on) x seed,
# two at a time, and prints a Markdown table (mean over seeds, and the
# per-seed values). Outputs go to a temporary folder, removed at the end.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
data=${2:-$here/datasets}
seeds=${3:-"1 2 3"}
presets=${PRESETS:-"default loops paper"}
slam=$build/apps/gbaram-slam
eval=$build/apps/gbaram-eval
[ -x "$slam" ] && [ -x "$eval" ] || { echo "accuracy-table: build first ($slam)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

run_one() {  # log preset odo seed
  local log=$1 preset=$2 odo=$3 seed=$4 out="$tmp/$1_$2_$3_$4"
  local ini="$here/config/gbaram-slam.ini"
  [ "$preset" = paper ] && ini="$here/config/paper.ini"
  [ "$preset" = loops ] && ini="$here/config/gbaram-slam-loops.ini"
  "$slam" --quiet --seed "$seed" --odometry "$odo" --out "$out" "$ini" \
    "$data/radish/$log.clf.gz" > "$out.log" 2>&1
  local rt; rt=$(grep -o '"realtime_factor": [0-9.e+-]*' "$out/summary.json" | awk '{print $2}')
  local tr; tr=$("$eval" "$out/trajectory.txt" "$data/radish/$log.relations" \
    | sed -E 's/.*trans ([0-9.]+) \+- ([0-9.]+).*rot ([0-9.]+) \+- ([0-9.]+).*/\1 \2 \3 \4/')
  echo "$log $preset $odo $seed $tr $rt" > "$out.res"
}
export -f run_one
export slam eval here data tmp

jobs=()
for log in intel aces fr079; do for preset in $presets; do for odo in off on; do
  for seed in $seeds; do echo "$log $preset $odo $seed"; done; done; done; done |
  xargs -P 2 -L 1 bash -c 'run_one "$@"' _

echo "| log | preset | odometry | trans. error mean (m), per seed | rot. error mean (deg) | real-time factor |"
echo "|---|---|---|---|---|---|"
for log in intel aces fr079; do for preset in $presets; do for odo in off on; do
  cat "$tmp"/${log}_${preset}_${odo}_*.res | awk -v L=$log -v P=$preset -v O=$odo '
    { t[NR]=$5; r+=$7; rt+=$9; n++ }
    END { s=""; m=0; for (i=1;i<=n;i++) { s=s sprintf("%s%.3f", (i>1?" / ":""), t[i]); m+=t[i] }
          printf "| %s | %s | %s | **%.3f** (%s) | %.2f | %.0f |\n", L, P, O, m/n, s, r/n, rt/n }'
done; done; done
