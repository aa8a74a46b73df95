#!/usr/bin/env bash
# Peak memory of cfear_odometry against the distance driven (simulated urban drives), measured
# by the kernel (GNU time's maximum resident set size). Prints a markdown table.
#   tools/memory_profile.sh [build folder] [lengths in m...]   (default: build 2000 10000 50000)
# The 50 km drive takes about 4 minutes on the 2-core machine.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
shift || true
lengths=${*:-2000 10000 50000}
[ -x /usr/bin/time ] || { echo "memory_profile: needs GNU time (apt-get install time)" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "| drive | scans | keyframes | peak memory | keyframe_map.pcd | drift |"
echo "| --- | --- | --- | --- | --- | --- |"
for length in $lengths; do
  /usr/bin/time -f '%M' -o "$out/rss" "$build/tools/cfear_odometry" --simulate urban \
    --length-m "$length" --out "$out/run" --force --quiet > "$out/log"
  rss_mb=$(( $(cat "$out/rss") / 1024 ))
  scans=$(sed -nE 's/^cfear_odometry: .*, ([0-9]+) of [0-9]+ scans.*/\1/p' "$out/log")
  keyframes=$(sed -nE 's/^keyframes ([0-9]+),.*/\1/p' "$out/log")
  map_mb=$(( $(stat -c %s "$out/run/keyframe_map.pcd") / 1048576 ))
  drift=$(sed -nE 's/^drift ([0-9.]+) %.*/\1 %/p' "$out/log")
  echo "| $((length / 1000)) km | $scans | $keyframes | $rss_mb MB | $map_mb MB | $drift |"
done
