#!/usr/bin/env bash
# The project's main job on its embedded default: CFEAR odometry (cfear-ctf-s10) on a
# simulated 2 km urban drive (Oxford CTS350-X, rendered in memory), printing the drift and
# the frame rate, and draws the figures (offscreen, no display needed) into the results.
# With arguments, runs on a dataset folder instead:
#   tools/run_demo.sh <dataset folder> [cfear_odometry options]
# Results go to out/demo (replaced on every run).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$("$root/tools/build.sh" | tail -n 1)
out=${CFEAR_DEMO_OUT:-$root/out/demo}
mkdir -p "$(dirname "$out")"
if [ $# -ge 1 ]; then
  "$build/tools/cfear_odometry" "$1" --out "$out" --force --render "${@:2}"
else
  "$build/tools/cfear_odometry" --simulate urban --length-m 2000 --out "$out" --force --render
fi
