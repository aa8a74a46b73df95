#!/usr/bin/env bash
# Runs a fixed set of inputs through a build's cfear_odometry and cfear_compare and keeps only
# what must not change when code is restructured: every trajectory (17 significant digits)
# and the per-scan counts of scans.csv (timings removed), and the ground truth (<label>.gt). Two runs compare with diff -r:
#   tools/regression_trajectories.sh OLD_BUILD out/old && tools/regression_trajectories.sh build out/new
#   diff -r out/old out/new && echo identical
# With --quick only the real scans and 300 m drives run (about 2 minutes); the full set adds
# every preset on the 2 km urban drive, the 2 km highway and corridor and the 9 km drive along
# the real Oxford profile (about 25 minutes on 2 cores).
set -euo pipefail
quick=0
if [ "${1:-}" = --quick ]; then quick=1; shift; fi
build=${1:?usage: regression_trajectories.sh [--quick] BUILD_DIR OUT_DIR}
out=${2:?usage: regression_trajectories.sh [--quick] BUILD_DIR OUT_DIR}
root=$(cd "$(dirname "$0")/.." && pwd)
data=${CFEAR_DATA_DIR:-$root/../shared/data}
odometry=$build/tools/cfear_odometry
compare=$build/tools/cfear_compare
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

keep() {  # keep(run folder, label): the trajectories and the timing-free columns of scans.csv
  local run=$1 label=$2
  cp "$run/trajectory_kitti.txt" "$out/$label.kitti"
  cp "$run/trajectory.tum" "$out/$label.tum"
  if [ -f "$run/ground_truth_kitti.txt" ]; then cp "$run/ground_truth_kitti.txt" "$out/$label.gt"; fi
  # timestamp, pose, points, features, iterations, correspondences, stop reason, fallback, keyframe
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    { print $col["timestamp_us"], $col["x_m"], $col["y_m"], $col["yaw_rad"], $col["points"], $col["features"],
            $col["outer_iterations"], $col["inner_iterations"], $col["correspondences"], $col["stop_reason"],
            $col["fallback"], $col["keyframe"] }' "$run/scans.csv" > "$out/$label.scans"
}
run_odometry() {  # run_odometry label args...
  local label=$1; shift
  "$odometry" "$@" --out "$work/$label" --force --quiet > /dev/null
  keep "$work/$label" "$label"
}

presets="cfear-1 cfear-2 cfear-3 cfear-3-p2d cfear-ctf cfear-ctf-s10"
if [ -d "$data/oxford_tiny" ]; then
  for p in $presets; do run_odometry "oxford_tiny_$p" "$data/oxford_tiny" --preset "$p"; done
else
  echo "regression_trajectories: $data/oxford_tiny not found: real scans left out" >&2
fi
length=2000
[ $quick = 1 ] && length=300
for p in $presets; do run_odometry "urban_${length}_$p" --simulate urban --length-m $length --preset "$p"; done
for scene in highway corridor; do run_odometry "${scene}_$length" --simulate $scene --length-m $length; done
# Boreas and MulRan layouts (the readers, and Boreas' regularization 1.0) through files.
for format in boreas mulran; do
  "$build/tools/cfear_simulate" --scene urban --length-m 150 --format $format --quiet "$work/sim_$format" > /dev/null
  run_odometry "files_$format" "$work/sim_$format" --preset cfear-ctf
done
profile=$data/oxford_trajectory_gt/2019-01-10-11-46-21_radar_odometry.csv
if [ $quick = 0 ] && [ -f "$profile" ]; then
  run_odometry along_9km_cfear-ctf-s10 --simulate urban --trajectory "$profile"
fi
# The PCL baselines in the same pipeline (trajectories only; their tables carry timings).
inputs=(sim:highway:300)
[ -d "$data/oxford_tiny" ] && inputs+=("$data/oxford_tiny")
"$compare" "${inputs[@]}" --out "$work/compare" --force --quiet --no-plot > /dev/null
for f in "$work"/compare/*/*_kitti.txt; do
  cp "$f" "$out/compare_$(basename "$(dirname "$f")")_$(basename "$f")"
done
echo "regression_trajectories: $(ls "$out" | wc -l) files in $out"
