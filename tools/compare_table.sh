#!/usr/bin/env bash
# The tables and figures of docs/performance.md, "Side by side with PCL's registrations":
# cfear_compare (CFEAR's presets against PCL's ICP, GICP, NDT and NDT-2D in the same
# pipeline) on the 11 real Oxford scans, the simulated 9 km drive along the real Oxford motion
# profile, and simulated 2 km highway and corridor drives. Writes the results folder
# (comparison.md, per-input CSVs, trajectories, plots) and copies the plots to
# docs/compare_<input>.png. About 15 minutes on 2 cores.
#   tools/compare_table.sh [results folder (default out/compare)] [build folder]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/out/compare}
build=${2:-$root/build}
data=${CFEAR_DATA_DIR:-$root/../shared/data}
inputs=()
if [ -d "$data/oxford_tiny" ]; then
  inputs+=("$data/oxford_tiny")
else
  echo "compare_table: $data/oxford_tiny not found: the real scans are left out" >&2
fi
profile=$data/oxford_trajectory_gt/2019-01-10-11-46-21_radar_odometry.csv
if [ -f "$profile" ]; then
  inputs+=("sim-along:$profile")
else
  echo "compare_table: $profile not found: the 9 km drive is left out" >&2
fi
inputs+=(sim:highway:2000 sim:corridor:2000)
"$build/tools/cfear_compare" "${inputs[@]}" --out "$out" --force
for plot in "$out"/*/accuracy_vs_time.png; do
  cp "$plot" "$root/docs/compare_$(basename "$(dirname "$plot")").png"
done
echo "compare_table: plots copied to $root/docs/compare_*.png"
