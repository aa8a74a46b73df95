#!/usr/bin/env bash
# Configures and builds (Release; CFEAR_SANITIZE=1 for an ASan+UBSan build in build-sanitize).
# Prints the build folder on the last line.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/tools/install_deps.sh"
if [ "${CFEAR_SANITIZE:-0}" = 1 ]; then
  build=${CFEAR_BUILD_DIR:-$root/build-sanitize}
  flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DCFEAR_SANITIZE=ON)
else
  build=${CFEAR_BUILD_DIR:-$root/build}
  flags=(-DCMAKE_BUILD_TYPE=Release)
fi
# The Python module needs an interpreter with NumPy: CFEAR_PYTHON_EXECUTABLE, else Debian's
# /usr/bin/python3 (python3-numpy) when it has it, ahead of whatever python3 is first on PATH.
python=${CFEAR_PYTHON_EXECUTABLE:-}
if [ -z "$python" ] && /usr/bin/python3 -c "import numpy" 2>/dev/null; then
  python=/usr/bin/python3
fi
[ -n "$python" ] && flags+=(-DPython3_EXECUTABLE="$python")
# Rebuilds after a branch switch or in a scratch copy reuse what was compiled before.
if command -v ccache > /dev/null; then
  flags+=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S "$root" -B "$build" "${flags[@]}" >/dev/null
cmake --build "$build" -j"$(nproc)" >&2
echo "$build"
