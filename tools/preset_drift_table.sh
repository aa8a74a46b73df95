#!/usr/bin/env bash
# Drift of every preset on the simulated 2 km urban drive and on the simulated 9 km drive
# along the real Oxford motion profile (needs ../shared/data). Prints a markdown table.
#   tools/preset_drift_table.sh [build folder]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
profile=$root/../shared/data/oxford_trajectory_gt/2019-01-10-11-46-21_radar_odometry.csv
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "| preset | 2 km urban drift | 9 km Oxford profile drift | ms per scan (2 km) |"
echo "| --- | --- | --- | --- |"
for preset in cfear-1 cfear-2 cfear-3 cfear-3-p2d cfear-ctf cfear-ctf-s10; do
  "$build/tools/cfear_odometry" --simulate urban --length-m 2000 --preset "$preset" --out "$out/a_$preset" --quiet > "$out/a.log"
  a=$(grep '^drift' "$out/a.log" | sed -E 's/drift ([0-9.]+) % \/ ([0-9.]+) deg.*/\1 % \/ \2 deg\/100m/')
  ms=$(grep '^| total' "$out/a.log" | sed -E 's/\| total \(decoding excluded\) \| ([0-9.]+).*/\1/')
  b="(no data)"
  if [ -f "$profile" ]; then
    "$build/tools/cfear_odometry" --simulate urban --trajectory "$profile" --preset "$preset" --out "$out/b_$preset" --quiet > "$out/b.log"
    b=$(grep '^drift' "$out/b.log" | sed -E 's/drift ([0-9.]+) % \/ ([0-9.]+) deg.*/\1 % \/ \2 deg\/100m/')
  fi
  echo "| $preset | $a | $b | $ms |"
done
