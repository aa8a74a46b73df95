#!/usr/bin/env bash
# A study of 3 simulated sequences x 2 settings submitted as a Slurm job array to a private
# single-node Slurm started here (slurm_local.sh); its report must equal, digit by digit, the
# report of the same study run locally with `run --jobs 2`.
# usage: test_study_slurm.sh CFEAR_STUDY_BINARY
set -euo pipefail
export CFEAR_STUDY=$1
here=$(cd "$(dirname "$0")" && pwd)
source "$here/study_common.sh"
source "$here/slurm_local.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/cfear-study-slurm.XXXXXX")
cleanup() { slurm_stop; rm -rf "$work"; }
trap cleanup EXIT
rc=0
slurm_start "$work/slurm" || rc=$?
if [ "$rc" = 77 ]; then echo "SKIPPED: no Slurm here (install slurm-wlm and munge, run as root)"; exit 77; fi
[ "$rc" = 0 ] || { echo "FAIL: the private Slurm did not start"; exit 1; }

write_study "$work/study.yaml" slurm-test urban suburban forest
"$CFEAR_STUDY" run "$work/study.yaml" --out "$work/local" --jobs 2 --quiet
report_of "$work/study.yaml" "$work/local" "$work/local_report"
with_drift "$work/local_report"

"$CFEAR_STUDY" submit "$work/study.yaml" --slurm --wait --out "$work/cluster" ||
  { echo "FAIL: sbatch --wait failed"; cat "$work"/cluster/slurm/*.out; exit 1; }
logs=$(ls "$work"/cluster/slurm/task-*.out | wc -l)
[ "$logs" = 3 ] || { echo "FAIL: expected 3 array tasks, found $logs logs"; exit 1; }
grep -q '^#SBATCH --array=0-2$' "$work/cluster/slurm/study.sbatch" ||
  { echo "FAIL: the script is not an array of tasks 0-2"; exit 1; }
report_of "$work/study.yaml" "$work/cluster" "$work/cluster_report"
same_reports "$work/local_report" "$work/cluster_report"

# Resubmitting a complete study submits nothing.
"$CFEAR_STUDY" submit "$work/study.yaml" --slurm --wait --out "$work/cluster" | grep -q "nothing to submit" ||
  { echo "FAIL: a complete study was submitted again"; exit 1; }
echo "ok: the Slurm array's report equals the local one (3 sequences x 2 settings)"
