#!/usr/bin/env bash
# Installs what is missing, checks the formatting, builds in Release and runs every test
# through ctest. CFEAR_SANITIZE=1 tools/run_tests.sh runs the same suite under ASan + UBSan.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install_deps.sh" --ros  # the tests read and write ROS 1 bags too
"$root/tools/check_format.sh"
build=$("$root/tools/build.sh" | tail -n 1)
cd "$build"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
ctest --output-on-failure -j"$(nproc)"
# The fuzzers, briefly (tools/fuzz.sh --seconds 600 is the long run): a crash, a sanitizer
# report or a round trip that does not hold fails the tests. CFEAR_FUZZ_SECONDS=0 skips them.
fuzz_seconds=${CFEAR_FUZZ_SECONDS:-5}
if [ "$fuzz_seconds" != 0 ]; then
  "$root/tools/fuzz.sh" --seconds "$fuzz_seconds"
fi
