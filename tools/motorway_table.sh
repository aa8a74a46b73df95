#!/usr/bin/env bash
# The targets of the motorway issue as one Markdown table: every seed of the realistic
# motorway and of the highway stress test, both P2D presets, through cfear_diagnose (drift,
# gross pairs from scan 20 on, and what the per-scan confidence caught), then the drives where
# nothing may be flagged. Two drives at a time; about 15 minutes on 2 cores.
#   tools/motorway_table.sh [build folder] [seeds, default "7 8 9 10 11 12"]
# CFEAR_DIAGNOSE_SET=K=V[,K=V] runs the motorway and highway drives with those settings.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
seeds=${2:-7 8 9 10 11 12}
diagnose=$build/tools/cfear_diagnose
[ -x "$diagnose" ] || { echo "motorway_table: no $diagnose (build first)" >&2; exit 1; }
jobs=()
for scene in motorway highway; do
  for seed in $seeds; do
    for preset in cfear-ctf-s10 cfear-3-p2d; do
      jobs+=("--simulate $scene --seed $seed --preset $preset ${CFEAR_DIAGNOSE_SET:+--set $CFEAR_DIAGNOSE_SET}")
    done
  done
done
for preset in cfear-ctf-s10 cfear-3-p2d; do
  for scene in urban suburban forest corridor; do jobs+=("--simulate $scene --preset $preset"); done
done
"$diagnose" --simulate urban --length-m 10 --header --quiet | head -n 2
# One row per job, in the order given (xargs runs two at a time; each row is one write).
printf '%s\n' "${jobs[@]}" | xargs -P 2 -I{} sh -c '"$0" {} --quiet' "$diagnose" | sort -t'|' -k2,2V
