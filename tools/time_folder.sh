#!/usr/bin/env bash
# Times the whole cfear_odometry process (start-up, decoding, odometry, writing the results)
# on a simulated Oxford-format folder, for several decode-thread counts and presets, and
# prints a Markdown table of the wall time and scans per second (min-max over the runs),
# then the per-stage costs (decoding a scan, the odometry of a scan) and what they give on
# more cores. The folder is simulated once with cfear_simulate and reused while complete.
#
#   tools/time_folder.sh [--build DIR] [--cache DIR] [--scans N] [--runs N]
#                        [--threads "1 2"] [--presets "cfear-ctf-s10 cfear-3-p2d"]
#                        [--odometry BINARY]
#
#   --build DIR      the build folder with tools/cfear_odometry, cfear_simulate, cfear_study
#                    (default: <repo>/build)
#   --cache DIR      where the simulated folder is kept (default /tmp/cfear_timing)
#   --scans N        scans in the folder (default 2000)
#   --runs N         runs per row (default 3)
#   --threads LIST   decode threads per row; "default" passes no --decode-threads (the
#                    machine's cores minus one within 2-8, or a binary that predates the option)
#   --presets LIST   presets per row (default "cfear-ctf-s10 cfear-3-p2d")
#   --odometry BIN   time this cfear_odometry instead of the build's (e.g. an older build)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build
cache=/tmp/cfear_timing
scans=2000
runs=3
threads="1 2"
presets="cfear-ctf-s10 cfear-3-p2d"
odometry=""
die() {
  echo "time_folder.sh: error: $*" >&2
  exit 1
}
while [ $# -gt 0 ]; do
  [ $# -ge 2 ] || die "option '$1' needs a value (see the comment at the top of $0)"
  case "$1" in
    --build) build=$2 ;;
    --cache) cache=$2 ;;
    --scans) scans=$2 ;;
    --runs) runs=$2 ;;
    --threads) threads=$2 ;;
    --presets) presets=$2 ;;
    --odometry) odometry=$2 ;;
    *) die "unknown option '$1' (see the comment at the top of $0)" ;;
  esac
  shift 2
done
[[ "$scans" =~ ^[1-9][0-9]*$ ]] || die "--scans needs a positive whole number, got '$scans'"
[[ "$runs" =~ ^[1-9][0-9]*$ ]] || die "--runs needs a positive whole number, got '$runs'"
for t in $threads; do
  [[ "$t" =~ ^([1-9][0-9]*|default)$ ]] || die "--threads: '$t' is not a count or 'default'"
done
simulate=$build/tools/cfear_simulate
study=$build/tools/cfear_study
odometry=${odometry:-$build/tools/cfear_odometry}
for tool in "$simulate" "$study" "$odometry"; do
  [ -x "$tool" ] || die "$tool: not built (build first: see README, 'The two commands')"
done

# The folder: an urban drive long enough for the scans asked for (about 10 m per second at
# 4 Hz), cut at exactly that many. 'complete' is written last: a folder without it was cut
# short (Ctrl-C, full disk) and is simulated again.
folder=$cache/oxford_urban_${scans}
recipe="cfear_simulate --scene urban --length-m $((scans * 4)) --seed 7 --max-scans $scans"
if [ "$(cat "$folder/complete" 2>/dev/null)" != "$recipe" ]; then
  echo "simulating $scans scans into $folder (once; later runs reuse it)" >&2
  rm -rf "$folder"
  mkdir -p "$cache"
  "$simulate" --scene urban --length-m $((scans * 4)) --seed 7 --max-scans "$scans" --quiet \
    "$folder" >/dev/null
  listed=$(grep -c . "$folder/radar.timestamps")
  [ "$listed" -eq "$scans" ] || die "$folder: simulated $listed scans, expected $scans"
  echo "$recipe" >"$folder/complete"
fi

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "cfear_odometry on $folder ($scans simulated Oxford scans), $runs runs per row," \
  "$(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg) at the start"
echo
echo "| preset | decode threads | wall time s | scans/s |"
echo "| --- | --- | --- | --- |"
declare -A odometry_ms
for preset in $presets; do
  for t in $threads; do
    flag=()
    [ "$t" = default ] || flag=(--decode-threads "$t")
    walls=()
    for ((r = 0; r < runs; r++)); do
      start=$(date +%s.%N)
      if ! "$odometry" "$folder" --preset "$preset" "${flag[@]}" --out "$out/res" --force \
        --quiet >"$out/log" 2>&1; then
        cat "$out/log" >&2
        die "cfear_odometry failed (preset $preset, decode threads $t)"
      fi
      walls+=("$(echo "$start $(date +%s.%N)" | awk '{printf "%.3f", $2 - $1}')")
    done
    # The odometry's own time per scan, mean over the folder (the four stages of scans.csv),
    # from the first thread count's last run: with fewer decode threads it competes less.
    [ -n "${odometry_ms[$preset]:-}" ] || odometry_ms[$preset]=$(awk -F, 'NR > 1 { s += $7 + $8 + $9 + $10; n++ }
      END { printf "%.2f", s / n }' "$out/res/scans.csv")
    printf '%s\n' "${walls[@]}" | sort -g | awk -v preset="$preset" -v t="$t" -v n="$scans" '
      NR == 1 { lo = $1 } { hi = $1 }
      END { printf "| %s | %s | %.2f-%.2f | %.0f-%.0f |\n", preset, t, lo, hi, n / hi, n / lo }'
  done
done

# Decoding: cfear_study plan times read() on the folder's first 30 scans (median).
printf 'study: decode-cost\nsequences:\n  - dataset: oxford\n    root: %s\n' "$folder" \
  >"$out/study.yaml"
decode_ms=$("$study" plan "$out/study.yaml" --out "$out/study" |
  sed -nE 's/.*decoding ([0-9.]+) ms per scan.*/\1/p')
[ -n "$decode_ms" ] || die "cfear_study plan did not report the decoding time"
echo
echo "per stage: decoding $decode_ms ms per scan (median of the first 30, cfear_study plan);"
for preset in $presets; do
  echo "  $preset: odometry ${odometry_ms[$preset]} ms per scan (mean over the folder, scans.csv," \
    "decode threads ${threads%% *})"
done
echo "on C cores (C - 1 decode threads, one consumer) at most min(1000 (C - 1) / decoding ms,"
echo "1000 / odometry ms) scans/s, start-up and writing the results left out:"
for preset in $presets; do
  for cores in 8 16; do
    awk -v p="$preset" -v c="$cores" -v d="$decode_ms" -v o="${odometry_ms[$preset]}" 'BEGIN {
      dec = 1000 * (c - 1) / d; odo = 1000 / o
      printf "  %s, %d cores: min(%.0f, %.0f) = %.0f scans/s (%s-bound)\n", p, c, dec, odo,
        dec < odo ? dec : odo, dec < odo ? "decoding" : "odometry" }'
  done
done
