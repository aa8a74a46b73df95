#!/usr/bin/env bash
# The project's main job on its embedded default. Until the odometry lands this converts
# a simulated 200 m urban drive (Oxford CTS350-X, rendered in memory) to PCD. With
# arguments: tools/run_demo.sh <dataset folder> converts that dataset instead.
# Output goes to out/demo (replaced on every run).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$("$root/tools/build.sh" | tail -n 1)
out=${CFEAR_DEMO_OUT:-$root/out/demo}
mkdir -p "$(dirname "$out")"
if [ $# -ge 1 ]; then
  "$build/tools/cfear_convert" "$1" "$out" --force "${@:2}"
else
  "$build/tools/cfear_convert" --simulate urban --length-m 200 "$out" --force
fi
