#!/usr/bin/env bash
# The hostile-input attack of docs/reliability.md ("The attack, continued"): about 600 cases
# against every public function and class of the Python module, each in its own process with
# a 30 s limit, and about 480 against every file and flag of the tools, each in a fresh scratch
# folder (exit code, one error line, nothing left behind, nothing written elsewhere). Prints
# the counts per group; report_py.txt and report_tools.txt in the work folder list each case.
#   tools/attack/run.sh [build folder (default build)]     about 15 minutes on 2 cores
# The cases name their paths as /tmp/attack (the work folder), /work/main/build and
# /work/shared/data; they are rewritten here to this checkout's build and ../shared/data.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:-$root/build}" && pwd)
data=$(cd "${CFEAR_DATA_DIR:-$root/../shared/data}" && pwd)
work=/tmp/attack
[ -x "$build/tools/cfear_odometry" ] || { echo "attack: no tools in $build (build first)" >&2; exit 1; }
python=${CFEAR_PYTHON_EXECUTABLE:-/usr/bin/python3}
mkdir -p "$work"
for f in "$root"/tools/attack/*.py; do
  sed -e "s|/work/main/build|$build|g" -e "s|/work/shared/data|$data|g" "$f" > "$work/$(basename "$f")"
done
cd "$work"
export PYTHONPATH=$build/python
"$python" make_fixtures.py
"$python" make_tool_fixtures.py
"$python" - <<'PY'
l = open("fx/traj/good.txt").read().splitlines(True)
l[50] = "1 0 0 5e7 0 1 0 0 0 0 1 0\n"; open("fx/traj/jump_5e7.txt", "w").write("".join(l))
l[50] = "1 0 0 1e5 0 1 0 0 0 0 1 0\n"; open("fx/traj/jump_1e5.txt", "w").write("".join(l))
PY
[ -d fx/res_ox ] || timeout 58 "$build/tools/cfear_odometry" "$data/oxford_tiny" --out fx/res_ox --quiet > /dev/null
rm -f results_py.jsonl results_tools.jsonl
while "$python" run_py.py --budget 25 2> /dev/null | grep -q "budget reached"; do :; done
while "$python" run_tools.py --budget 25 2> /dev/null | grep -q "budget reached"; do :; done
"$python" report_py.py -v > report_py.txt
"$python" report_tools.py -v > report_tools.txt
grep -E "cases|total" report_py.txt | head -12
grep -E "cases|total" report_tools.txt | head -8
