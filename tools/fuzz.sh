#!/usr/bin/env bash
# Builds the libFuzzer harnesses of fuzz/ (clang, the core under ASan + UBSan; folder build-fuzz,
# or $CFEAR_FUZZ_BUILD), makes their seed corpora (synthetic seeds from the library's writers and
# real files from ../shared/data, or $CFEAR_SHARED_DATA), runs every target for N seconds and
# prints one line per target. New corpus entries stay in <build>/fuzz/corpus/<target>, crashing
# inputs go to <build>/fuzz/crashes/<target>/; exits 1 if any target found one.
#   tools/fuzz.sh [--seconds N] [--jobs J] [target ...]
#     --seconds N  fuzzing time per target (default 60)
#     --jobs J     targets fuzzed at the same time (default: the number of cores)
#     target       fuzz_navtech_png, navtech_pixels, ... (the fuzz_ prefix may be left out);
#                  default: all of them
# Reproduce a crash: <build>/fuzz/<target> <crashing input> (runs it once and prints the report).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)

all_targets=(fuzz_navtech_png fuzz_navtech_pixels fuzz_ground_truth_csv fuzz_mulran_ray_csv
  fuzz_scan_report_csv fuzz_trajectory_io fuzz_config_text fuzz_pcd_file fuzz_study_file
  fuzz_polar_scan fuzz_cdr)
# Longest input per target: the PNGs are whole scans (an Oxford scan is about 0.5 MB, Boreas-RT
# 1.2 MB), a MulRan ray CSV is 3.1 MB; the other text files need no more than a few hundred lines.
declare -A max_len=(
  [fuzz_navtech_png]=2097152 [fuzz_navtech_pixels]=65536 [fuzz_ground_truth_csv]=65536
  [fuzz_mulran_ray_csv]=4194304 [fuzz_scan_report_csv]=65536 [fuzz_trajectory_io]=65536
  [fuzz_config_text]=16384 [fuzz_pcd_file]=65536 [fuzz_study_file]=16384
  [fuzz_polar_scan]=16384 [fuzz_cdr]=65536)

usage() { sed -n '2,13s/^# \{0,1\}//p' "$0"; }
seconds=60
jobs=$(nproc)
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds=${2:?--seconds needs a number}; shift 2 ;;
    --jobs) jobs=${2:?--jobs needs a number}; shift 2 ;;
    -h | --help) usage; exit 0 ;;
    -*) echo "fuzz: unknown option '$1'" >&2; usage >&2; exit 2 ;;
    *)
      t=$1
      [[ $t == fuzz_* ]] || t=fuzz_$t
      [[ " ${all_targets[*]} " == *" $t "* ]] || { echo "fuzz: unknown target '$1' (${all_targets[*]})" >&2; exit 2; }
      targets+=("$t"); shift ;;
  esac
done
[[ $seconds =~ ^[1-9][0-9]*$ ]] || { echo "fuzz: --seconds needs a positive whole number" >&2; exit 2; }
[[ $jobs =~ ^[1-9][0-9]*$ ]] || { echo "fuzz: --jobs needs a positive whole number" >&2; exit 2; }
[ ${#targets[@]} -gt 0 ] || targets=("${all_targets[@]}")

"$root/tools/install_deps.sh"
if ! command -v clang++ >/dev/null || ! command -v clang >/dev/null; then
  echo "fuzz: error: needs clang and its libFuzzer (Debian package 'clang')" >&2
  exit 1
fi
if ! grep -q 'add_subdirectory(fuzz)' "$root/CMakeLists.txt"; then
  echo "fuzz: error: the top-level CMakeLists.txt does not add fuzz/ (CFEAR_BUILD_FUZZERS)" >&2
  exit 1
fi

build=${CFEAR_FUZZ_BUILD:-$root/build-fuzz}
flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++
  -DCFEAR_BUILD_FUZZERS=ON -DCFEAR_BUILD_PCL=OFF -DCFEAR_BUILD_RENDER=OFF -DCFEAR_BUILD_TOOLS=OFF
  -DCFEAR_BUILD_TESTS=OFF -DCFEAR_BUILD_EXAMPLES=OFF -DCFEAR_BUILD_BENCHMARKS=OFF)
if command -v ccache >/dev/null; then
  flags+=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
start=$(date +%s)
CC=clang CXX=clang++ cmake -S "$root" -B "$build" "${flags[@]}" >/dev/null
cmake --build "$build" -j"$(nproc)" --target cfear_fuzzers >&2
echo "fuzz: built in $(($(date +%s) - start)) s in $build" >&2

# ---- Seed corpora, made afresh every run; the corpora the fuzzers grow are kept. ----
work=$build/fuzz
seeds=$work/seeds
rm -rf "$seeds"
mkdir -p "$seeds" "$work/corpus" "$work/crashes" "$work/logs" "$work/tmp"
data=${CFEAR_SHARED_DATA:-$root/../shared/data}
shopt -s nullglob
kitti=()
if [ -d "$data" ]; then
  kitti=("$data"/cfear_2024_all_p2d/*/job_1/est/01.txt)
  kitti=("${kitti[@]:0:1}")
fi
"$build/fuzz/cfear_fuzz_seeds" "$seeds" "${kitti[@]}"

# with_selector BYTE FILE OUT: FILE behind one selector byte (octal, for printf).
with_selector() { { printf "\\$1"; cat "$2"; } > "$3"; }
# head_of N FILE OUT: the first N lines of a real file (a whole file would exceed max_len).
head_of() { head -n "$1" "$2" > "$3" || true; }

if [ -d "$data" ]; then
  d=$seeds/fuzz_navtech_png
  for f in "$data"/oxford_tiny/radar/1547131046353776.png \
    "$data"/oxford_extra_frames/2019-01-10-11-46-21/radar/*.png; do
    with_selector 000 "$f" "$d/oxford_$(basename "$f")"
  done
  with_selector 200 "$data/oxford_tiny/radar/1547131046353776.png" "$d/oxford_crc_repair"
  for f in "$data"/boreas_rt_frame/*.png; do with_selector 001 "$f" "$d/boreas_$(basename "$f")"; done
  # RADIATE scans are polar PNGs of another shape (576 x 400, no metadata): refused, but real.
  for f in "$data"/radiate_tiny_foggy/Navtech_Polar/000001.png; do
    with_selector 002 "$f" "$d/radiate_as_mulran"
    with_selector 003 "$f" "$d/radiate_as_navtech"
  done

  d=$seeds/fuzz_ground_truth_csv
  for f in "$data"/oxford_tiny/gt/radar_odometry.csv "$data"/oxford_trajectory_gt/*_radar_odometry.csv \
    "$data"/boreas_gt/*_radar_poses.csv; do
    head_of 40 "$f" "$d/$(basename "$(dirname "$f")")_$(basename "$f")"
  done

  d=$seeds/fuzz_mulran_ray_csv
  for f in "$data"/mulran_scan/*.csv; do
    cp "$f" "$d/real_$(basename "$f")"
    head_of 2 "$f" "$d/real_2_lines_$(basename "$f")"
  done

  d=$seeds/fuzz_trajectory_io
  n=0
  for f in "$data"/cfear_2024_all_p2d/*/job_1/est/01.txt "$data"/cfear_2024_all_p2d/*/job_1/gt/01.txt \
    "$data"/cfear_2024_all_p2d/boreas_*/job_1/*/boreas/*.txt "$data"/cfear_eval_oracle/*/gt/*.txt; do
    head_of 30 "$f" "$d/real_$((n++))_$(basename "$f")"
  done
else
  echo "fuzz: no real data at $data: the seeds are the synthetic ones only" >&2
fi

# ---- Run the targets, $jobs at a time. ----
export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
# The harnesses' scratch files (one folder per process): in memory if possible, a file written
# per input to a disk costs ten times the parsing. Removed at the end, also after a crash.
shm=$work/tmp
if [ -d /dev/shm ] && [ -w /dev/shm ]; then shm=/dev/shm; fi
TMPDIR=$(mktemp -d "$shm/cfear_fuzz.XXXXXX")
export TMPDIR
trap 'rm -rf "$TMPDIR"' EXIT
run_target() {
  local t=$1 dict=()
  [ -f "$seeds/$t.dict" ] && dict=(-dict="$seeds/$t.dict")
  set +e
  "$build/fuzz/$t" -max_total_time="$seconds" -max_len="${max_len[$t]}" -timeout=30 \
    -rss_limit_mb=2048 -print_final_stats=1 "${dict[@]}" -artifact_prefix="$work/crashes/$t/" \
    "$work/corpus/$t" "$seeds/$t" > "$work/logs/$t.log" 2>&1
  echo $? > "$work/logs/$t.rc"
}
declare -A corpus_before
running=0
for t in "${targets[@]}"; do
  mkdir -p "$work/corpus/$t" "$work/crashes/$t"
  corpus_before[$t]=$(find "$work/corpus/$t" -type f | wc -l)
  if [ "$running" -ge "$jobs" ]; then
    wait -n || true
    running=$((running - 1))
  fi
  echo "fuzz: $t for $seconds s" >&2
  run_target "$t" &
  running=$((running + 1))
done
wait

# ---- One line per target. ----
failed=0
for t in "${targets[@]}"; do
  log=$work/logs/$t.log
  rc=$(cat "$work/logs/$t.rc")
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)
  after=$(find "$work/corpus/$t" -type f | wc -l)
  result=ok
  if [ "$rc" != 0 ]; then
    failed=1
    what=$(grep -m1 -E 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error:|fuzz finding:' "$log" ||
      echo "exit status $rc")
    saved=$(sed -n 's/.*Test unit written to //p' "$log" | tail -n 1)
    result="FOUND: ${what}; input saved to ${saved:-?} (log $log)"
  fi
  printf '%-22s runs %9s  exec/s %6s  corpus %5s (+%s)  %s\n' "$t" "${runs:-?}" "${rate:-?}" \
    "$after" "$((after - ${corpus_before[$t]}))" "$result"
done
exit "$failed"
