#!/usr/bin/env bash
# Drift before and after a change, from two folders of tools/regression_trajectories.sh: for
# every input with ground truth and a path of at least 100 m, the KITTI drift (% and
# deg/100 m, cfear_eval) of the trajectory in each folder.
#   tools/regression_accuracy.sh out/old out/new [build folder]
set -euo pipefail
old=${1:?usage: regression_accuracy.sh OLD_DIR NEW_DIR [BUILD_DIR]}
new=${2:?usage: regression_accuracy.sh OLD_DIR NEW_DIR [BUILD_DIR]}
root=$(cd "$(dirname "$0")/.." && pwd)
eval_tool=${3:-$root/build}/tools/cfear_eval
drift() {  # drift GT EST: "t % / r deg/100m", or why there is none
  "$eval_tool" --gt "$1" --est "$2" 2>&1 | awk -F'|' '/^\| overall/ { gsub(/ /, "", $6); gsub(/ /, "", $7); print $6 " % / " $7; found = 1 }
    END { if (!found) print "(no 100 m segment)" }'
}
echo "| input | before | after |"
echo "| --- | --- | --- |"
for gt in "$new"/*.gt; do
  label=$(basename "$gt" .gt)
  [ -f "$old/$label.kitti" ] || continue
  echo "| $label | $(drift "$gt" "$old/$label.kitti") | $(drift "$gt" "$new/$label.kitti") |"
done
