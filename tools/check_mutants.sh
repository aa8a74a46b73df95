#!/usr/bin/env bash
# Checks that the test suite catches known bugs: each patch in tests/mutants/ puts one realistic
# bug into a scratch copy of the sources (motion compensation halved, a recycled keyframe that
# keeps stale features, an interrupted study job counted complete, ...), and the tests named on
# its "caught by:" line must then fail. That line names a GoogleTest binary and filter
# (test_pipeline:Pipeline.*) or, for the shell and Python tests, a ctest regex (ctest:^study_resume$).
# When every patch names a GoogleTest binary of the core, only cfear::core and its tests are
# built (a few minutes on 2 cores); otherwise the whole project (ccache used when present).
#   tools/check_mutants.sh [scratch folder (default build-mutants)] [patch ...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-$root/build-mutants}
shift || true
patches=("$@")
[ ${#patches[@]} -gt 0 ] || patches=("$root"/tests/mutants/*.patch)
export CFEAR_DATA_DIR=${CFEAR_DATA_DIR:-$root/../shared/data}
export CFEAR_FUZZ_SECONDS=0
full=0
for patch in "${patches[@]}"; do
  [ -f "$patch" ] || { echo "check_mutants.sh: $patch: no such patch" >&2; exit 2; }
  grep -q '^# caught by: ctest:' "$patch" && full=1
done
rm -rf "$work"
mkdir -p "$work/src"
git -C "$root" archive HEAD | tar -x -C "$work/src"
flags=(-DCMAKE_BUILD_TYPE=Release -DCFEAR_BUILD_EXAMPLES=OFF -DCFEAR_BUILD_BENCHMARKS=OFF)
if [ $full = 0 ]; then
  flags+=(-DCFEAR_BUILD_PCL=OFF -DCFEAR_BUILD_RENDER=OFF -DCFEAR_BUILD_TOOLS=OFF)
fi
if command -v ccache > /dev/null; then
  flags+=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
# The Python tests need an interpreter with NumPy, as tools/build.sh picks it.
python=${CFEAR_PYTHON_EXECUTABLE:-}
if [ -z "$python" ] && /usr/bin/python3 -c "import numpy" 2>/dev/null; then
  python=/usr/bin/python3
fi
[ -n "$python" ] && flags+=(-DPython3_EXECUTABLE="$python")
cmake -S "$work/src" -B "$work/build" "${flags[@]}" > "$work/configure.log"
if [ $full = 1 ]; then
  echo "building the whole project in $work/build (see $work/build.log) ..." >&2
  cmake --build "$work/build" -j"$(nproc)" > "$work/build.log" 2>&1
fi
status=0
echo "| mutant | caught by | result |"
echo "| --- | --- | --- |"
for patch in "${patches[@]}"; do
  name=$(basename "$patch" .patch)
  caught=$(sed -n 's/^# caught by: //p' "$patch")
  patch -d "$work/src" -p1 --quiet < "$patch"
  log=$work/$name.test.log
  if [[ $caught == ctest:* ]]; then
    regex=${caught#ctest:}
    shown="ctest -R '$regex'"
    if ! cmake --build "$work/build" -j"$(nproc)" > "$work/$name.build.log" 2>&1; then
      result="build failed (see $work/$name.build.log)"
      status=1
    elif (cd "$work/build" && ctest -R "$regex" --no-tests=error --output-on-failure > "$log" 2>&1); then
      result="NOT caught: the tests pass with the bug (see $log)"
      status=1
    elif grep -q 'No tests were found' "$log"; then
      result="NOT caught: no test matches (see $log)"
      status=1
    else
      result="caught: $(grep -o '[0-9]* tests failed out of [0-9]*' "$log" || echo "ctest failed")"
    fi
  else
    binary=${caught%%:*}
    filter=${caught#*:}
    shown="$binary --gtest_filter=$filter"
    if ! cmake --build "$work/build" -j"$(nproc)" --target "$binary" > "$work/$name.build.log" 2>&1; then
      result="build failed (see $work/$name.build.log)"
      status=1
    elif "$(find "$work/build/tests" -name "$binary" -type f -perm -u+x | head -n 1)" \
        --gtest_filter="$filter" > "$log" 2>&1; then
      result="NOT caught: the tests pass with the bug (see $log)"
      status=1
    else
      result="caught: $(grep -c '^\[  FAILED  \] .* ms)$' "$log" || true) failing"
    fi
  fi
  echo "| $name | \`$shown\` | $result |"
  patch -d "$work/src" -p1 -R --quiet < "$patch"
done
exit $status
