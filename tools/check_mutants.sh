#!/usr/bin/env bash
# Checks that the test suite catches known estimation bugs: each patch in tests/mutants/ puts
# one realistic bug into a scratch copy of the sources (motion compensation halved, Huber where
# coarse-to-fine needs Cauchy, similarity weights ignored, the keyframe FIFO one short, ...),
# and the tests named on its "caught by:" line must then fail. Builds only cfear::core and its
# tests (no PCL, no tools), so it takes a few minutes on 2 cores.
#   tools/check_mutants.sh [scratch folder (default build-mutants)]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-$root/build-mutants}
export CFEAR_DATA_DIR=${CFEAR_DATA_DIR:-$root/../shared/data}
rm -rf "$work"
mkdir -p "$work/src"
git -C "$root" archive HEAD | tar -x -C "$work/src"
cmake -S "$work/src" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DCFEAR_BUILD_PCL=OFF \
  -DCFEAR_BUILD_RENDER=OFF -DCFEAR_BUILD_TOOLS=OFF -DCFEAR_BUILD_EXAMPLES=OFF \
  -DCFEAR_BUILD_BENCHMARKS=OFF > "$work/configure.log"
status=0
echo "| mutant | caught by | result |"
echo "| --- | --- | --- |"
for patch in "$root"/tests/mutants/*.patch; do
  name=$(basename "$patch" .patch)
  caught=$(sed -n 's/^# caught by: //p' "$patch")
  binary=${caught%%:*}
  filter=${caught#*:}
  patch -d "$work/src" -p1 --quiet < "$patch"
  if ! cmake --build "$work/build" -j"$(nproc)" --target "$binary" > "$work/$name.build.log" 2>&1; then
    result="build failed (see $work/$name.build.log)"
    status=1
  elif "$(find "$work/build/tests" -name "$binary" -type f -perm -u+x | head -n 1)" \
      --gtest_filter="$filter" > "$work/$name.test.log" 2>&1; then
    result="NOT caught: the tests pass with the bug (see $work/$name.test.log)"
    status=1
  else
    result="caught: $(grep -c '^\[  FAILED  \] .* ms)$' "$work/$name.test.log" || true) failing"
  fi
  echo "| $name | \`$binary --gtest_filter=$filter\` | $result |"
  patch -d "$work/src" -p1 -R --quiet < "$patch"
done
exit $status
