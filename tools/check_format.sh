#!/usr/bin/env bash
# Fails, naming the files, unless every C/C++ file of the repository follows the checked-in
# .clang-format (Debian 12's clang-format 14). tools/run_tests.sh runs it first.
#   tools/check_format.sh          check
#   tools/check_format.sh --fix    reformat in place
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cpp' '*.h' '*.hpp')
else
  mapfile -t files < <(find include src pcl_ext tools tests examples -name '*.cpp' -o -name '*.h' -o -name '*.hpp')
fi
if [ "${1:-}" = --fix ]; then
  clang-format -i "${files[@]}"
  exit 0
fi
bad=$(clang-format --dry-run -Werror "${files[@]}" 2>&1 | grep -oE '^[^ :]+\.(cpp|h|hpp):' | sort -u | tr -d ':' || true)
if [ -n "$bad" ]; then
  echo "check_format: these files do not follow .clang-format (tools/check_format.sh --fix):" >&2
  echo "$bad" | sed 's/^/  /' >&2
  exit 1
fi
echo "check_format: ${#files[@]} C/C++ files follow .clang-format" >&2
