#!/usr/bin/env bash
# The API reference: Doxygen over the installed headers (cmake/installed_headers.cmake), HTML
# in build/docs/html (or $1). Then a strict pass over
# the public classes (docs/api/strict_headers.txt: the PCL classes, RadarOdometry, the
# configuration and report structs): there every public member must be documented and any
# warning fails the script. Needs Debian's doxygen (tools/install_deps.sh installs it).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-build/docs}
command -v doxygen >/dev/null || { echo "build_docs: doxygen is not installed (apt-get install doxygen)" >&2; exit 1; }
mkdir -p "$out"

# The installed headers, by their path in the source tree.
inputs=()
while read -r header; do
  for root in include pcl_ext/include; do
    [ -f "$root/$header" ] && inputs+=("$root/$header")
  done
done < <(sed -n 's/^  \(cfear\/[^ ]*\)$/\1/p' cmake/installed_headers.cmake)

# Doxygen reads its settings from standard input; paths with spaces are quoted.
settings() {  # $1: output folder, $2: warn as error (YES/NO), rest: inputs
  local dir=$1 strict=$2
  shift 2
  printf 'PROJECT_NAME = cfear\nPROJECT_BRIEF = "CFEAR radar odometry for PCL"\n'
  printf 'OUTPUT_DIRECTORY = "%s"\nGENERATE_LATEX = NO\nQUIET = YES\n' "$dir"
  printf 'EXTRACT_ALL = NO\nEXTRACT_PRIVATE = NO\nHIDE_UNDOC_MEMBERS = NO\nWARN_IF_UNDOCUMENTED = YES\n'
  printf 'WARN_NO_PARAMDOC = NO\nWARN_AS_ERROR = %s\nJAVADOC_AUTOBRIEF = YES\n' "$strict"
  printf 'EXCLUDE_SYMBOLS = detail detail::* cfear::detail cfear::detail::*\n'
  printf 'ENABLE_PREPROCESSING = YES\nMACRO_EXPANSION = NO\nSTRIP_FROM_PATH = include pcl_ext/include\n'
  printf 'STRIP_FROM_INC_PATH = include pcl_ext/include\nINCLUDE_PATH = include pcl_ext/include\n'
  printf 'FILE_PATTERNS = *.h\nRECURSIVE = NO\nUSE_MDFILE_AS_MAINPAGE = README.md\nINPUT ='
  for f in "$@"; do printf ' "%s"' "$f"; done
  printf '\n'
}

settings "$out" NO README.md "${inputs[@]}" | doxygen - >"$out/doxygen.log" 2>&1 ||
  { echo "build_docs: doxygen failed, see $out/doxygen.log" >&2; exit 1; }
echo "build_docs: API reference in $out/html/index.html ($(grep -c warning "$out/doxygen.log" || true) warnings outside the public classes, in $out/doxygen.log)"

strict=()
while read -r header; do
  [ -n "$header" ] && [ "${header#\#}" = "$header" ] && strict+=("$header")
done < docs/api/strict_headers.txt
mkdir -p "$out/strict"
if ! settings "$out/strict" FAIL_ON_WARNINGS "${strict[@]}" | doxygen - >"$out/strict.log" 2>&1 ||
  grep -qE "warning|error" "$out/strict.log"; then
  echo "build_docs: undocumented public API in the strict headers:" >&2
  grep -E "warning|error" "$out/strict.log" | head -40 >&2
  exit 1
fi
echo "build_docs: every public member of the ${#strict[@]} strict headers is documented"
