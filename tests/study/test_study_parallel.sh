#!/usr/bin/env bash
# The same study through GNU parallel (2 slots): its report must equal the local run's.
# usage: test_study_parallel.sh CFEAR_STUDY_BINARY
set -euo pipefail
export CFEAR_STUDY=$1
here=$(cd "$(dirname "$0")" && pwd)
source "$here/study_common.sh"
command -v parallel >/dev/null || { echo "SKIPPED: GNU parallel is not installed"; exit 77; }
parallel --version 2>/dev/null | grep -q "GNU parallel" ||
  { echo "SKIPPED: 'parallel' is not GNU parallel (moreutils?)"; exit 77; }
work=$(mktemp -d "${TMPDIR:-/tmp}/cfear-study-parallel.XXXXXX")
trap 'rm -rf "$work"' EXIT

write_study "$work/study.yaml" parallel-test urban suburban forest
"$CFEAR_STUDY" run "$work/study.yaml" --out "$work/local" --jobs 2 --quiet
report_of "$work/study.yaml" "$work/local" "$work/local_report"
with_drift "$work/local_report"
"$CFEAR_STUDY" submit "$work/study.yaml" --parallel --jobs 2 --out "$work/parallel" ||
  { echo "FAIL: GNU parallel reported failed tasks"; exit 1; }
report_of "$work/study.yaml" "$work/parallel" "$work/parallel_report"
same_reports "$work/local_report" "$work/parallel_report"
echo "ok: the GNU parallel run's report equals the local one (3 sequences x 2 settings)"
