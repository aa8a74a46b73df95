#!/usr/bin/env bash
# Shared by the study tests: a small simulated study and a digit-by-digit report comparison.

# write_study FILE NAME SCENE... : one simulated 1 km drive per scene (seed 7), its first 80
# scans (about 130 m, so every sequence has drift segments), two presets x two keyframe
# counts.
write_study() {
  local file=$1 name=$2
  shift 2
  local takes
  takes=$(printf 'sim:%s:1000, ' "$@")
  cat > "$file" <<YAML
study: $name
max_scans: 80
sequences:
  - dataset: sim
    take: [${takes%, }]
presets: [${STUDY_PRESETS:-cfear-3-p2d}]
grid:
  max_keyframes: [${STUDY_KEYFRAMES:-1, 4}]
YAML
}

# report_of STUDY RESULTS REPORT: the report without timing (the only figures that differ
# between two runs of the same jobs), no figures.
report_of() {
  "$CFEAR_STUDY" report "$1" --out "$2" --report "$3" --no-timing --no-figures >/dev/null 2>&1 ||
    { echo "FAIL: report of $2"; "$CFEAR_STUDY" report "$1" --out "$2" --report "$3" --no-timing --no-figures; exit 1; }
}

# same_reports A B: the two reports agree in every file, to every digit.
same_reports() {
  local f
  for f in report.md summary.csv sequences.csv; do
    cmp -s "$1/$f" "$2/$f" || { echo "FAIL: $f differs:"; diff "$1/$f" "$2/$f" | head -20; exit 1; }
  done
  # and every job's trajectory, bit for bit
  diff -r "$1/pyboreas" "$2/pyboreas" >/dev/null || { echo "FAIL: the trajectories differ"; exit 1; }
}

# with_drift REPORT: the report has drift figures (not only n/a).
with_drift() {
  awk -F, 'NR > 1 && $8 != "" { n++ } END { exit n > 0 ? 0 : 1 }' "$1/sequences.csv" ||
    { echo "FAIL: no sequence of $1 has a drift figure"; exit 1; }
}
