#!/usr/bin/env bash
# A study of 20 jobs (5 simulated sequences x 2 presets x 2 keyframe counts) is killed
# (SIGKILL) halfway and run again: the resumed run must skip the complete jobs, redo the rest,
# and report exactly what an uninterrupted run reports. Then: a complete job whose
# configuration was changed is refused, not overwritten; --force runs it again; a job whose
# status.txt says it was interrupted, with a matching configuration, is pending and redone.
# usage: test_study_resume.sh CFEAR_STUDY_BINARY
set -euo pipefail
export CFEAR_STUDY=$1
here=$(cd "$(dirname "$0")" && pwd)
source "$here/study_common.sh"
work=$(mktemp -d "${TMPDIR:-/tmp}/cfear-study-resume.XXXXXX")
# Signal only the run this test started, never pid 0 (kill 0 would signal this whole process
# group, ctest included, and a failing run would end with no result line).
pid=
trap '[ -n "$pid" ] && kill -9 "$pid" 2>/dev/null; rm -rf "$work"' EXIT
export STUDY_PRESETS="cfear-3-p2d, cfear-3"
write_study "$work/study.yaml" resume-test urban suburban forest corridor highway
jobs=$("$CFEAR_STUDY" plan "$work/study.yaml" --out "$work/killed" | grep -c '^| sim_' || true)
[ "$jobs" = 5 ] || { echo "FAIL: plan lists $jobs sequences, expected 5"; exit 1; }

"$CFEAR_STUDY" run "$work/study.yaml" --out "$work/whole" --jobs 2 --quiet
report_of "$work/study.yaml" "$work/whole" "$work/whole_report"
with_drift "$work/whole_report"
[ "$(grep -c '^sim' "$work/whole_report/sequences.csv")" = 20 ] || { echo "FAIL: not 20 jobs"; exit 1; }

# One worker, killed once some tasks are complete and others are not.
"$CFEAR_STUDY" run "$work/study.yaml" --out "$work/killed" --jobs 1 --quiet &
pid=$!
for _ in $(seq 1 600); do
  done_jobs=$( (find "$work/killed/jobs" -name status.txt -not -path '*.partial.*' 2>/dev/null || true) | wc -l)
  [ "$done_jobs" -ge 8 ] && break
  sleep 0.1
done
kill -9 "$pid" || true
wait "$pid" 2>/dev/null || true
pid=
done_jobs=$(find "$work/killed/jobs" -name status.txt -not -path '*.partial.*' | wc -l)
[ "$done_jobs" -ge 8 ] && [ "$done_jobs" -lt 20 ] ||
  { echo "FAIL: the kill came at $done_jobs complete jobs, not halfway"; exit 1; }
"$CFEAR_STUDY" plan "$work/study.yaml" --out "$work/killed" | grep -q "^$done_jobs jobs complete, $((20 - done_jobs)) pending" ||
  { echo "FAIL: plan does not count $done_jobs complete jobs"; exit 1; }
"$CFEAR_STUDY" run "$work/study.yaml" --out "$work/killed" --jobs 2 > "$work/resume.log" 2>&1
grep -q "$((20 - done_jobs)) jobs run, $done_jobs already complete, 0 failed" "$work/resume.log" ||
  { echo "FAIL: the resumed run did not skip exactly the $done_jobs complete jobs:"; cat "$work/resume.log"; exit 1; }
leftovers=$(find "$work/killed/jobs" -name '*.partial.*' | wc -l)
[ "$leftovers" = 0 ] || { echo "FAIL: $leftovers staging folders of the killed run are left"; exit 1; }
report_of "$work/study.yaml" "$work/killed" "$work/killed_report"
same_reports "$work/whole_report" "$work/killed_report"

# Idempotent: a third run does nothing.
"$CFEAR_STUDY" run "$work/study.yaml" --out "$work/killed" --quiet | grep -q "0 jobs run" ||
  { echo "FAIL: a complete study ran jobs again"; exit 1; }
# Nothing is overwritten silently: a complete job made with another configuration.
job=$(ls -d "$work"/killed/jobs/sim_urban_1000m/cfear-3+max_keyframes=4)
sed -i 's/^max_keyframes = 4$/max_keyframes = 5/' "$job/config.txt"
if "$CFEAR_STUDY" run "$work/study.yaml" --out "$work/killed" --quiet 2> "$work/conflict.log"; then
  echo "FAIL: a job made with another configuration was overwritten"; exit 1
fi
grep -q "another configuration" "$work/conflict.log" || { echo "FAIL: no clear message:"; cat "$work/conflict.log"; exit 1; }
grep -q "^max_keyframes = 5$" "$job/config.txt" || { echo "FAIL: the job was touched"; exit 1; }
"$CFEAR_STUDY" run "$work/study.yaml" --out "$work/killed" --force --quiet | grep -q "1 jobs run" ||
  { echo "FAIL: --force did not run the job again"; exit 1; }
report_of "$work/study.yaml" "$work/killed" "$work/forced_report"
same_reports "$work/whole_report" "$work/forced_report"
# A job whose run was interrupted (Ctrl-C keeps its poses and says so in status.txt) is not
# complete, however its configuration matches: plan counts it pending, run redoes it, and the
# report equals the uninterrupted run's.
job=$(ls -d "$work"/killed/jobs/sim_forest_1000m/cfear-3-p2d+max_keyframes=1)
sed -i 's/^status complete$/status interrupted/' "$job/status.txt"
grep -q "^status interrupted$" "$job/status.txt" || { echo "FAIL: no status line to edit"; exit 1; }
head -n 41 "$job/trajectory_kitti.txt" > "$job/trajectory_kitti.tmp" && mv "$job/trajectory_kitti.tmp" "$job/trajectory_kitti.txt"
"$CFEAR_STUDY" plan "$work/study.yaml" --out "$work/killed" | grep -q "^19 jobs complete, 1 pending" ||
  { echo "FAIL: plan counts an interrupted job complete"; "$CFEAR_STUDY" plan "$work/study.yaml" --out "$work/killed"; exit 1; }
"$CFEAR_STUDY" run "$work/study.yaml" --out "$work/killed" --quiet | grep -q "1 jobs run, 19 already complete" ||
  { echo "FAIL: run did not redo the interrupted job"; exit 1; }
grep -q "^status complete$" "$job/status.txt" || { echo "FAIL: the job is still interrupted"; exit 1; }
report_of "$work/study.yaml" "$work/killed" "$work/redone_report"
same_reports "$work/whole_report" "$work/redone_report"
echo "ok: killed at $done_jobs of 20 jobs, resumed; the report equals the uninterrupted run's"
