#!/usr/bin/env bash
# Draws the libraries and the layers they form from the build's own CMake targets:
# cmake --graphviz over a configuration of the libraries alone (no tests, examples, benchmarks
# or Python), then Graphviz's dot. Writes docs/layers.dot and docs/layers.svg (the drawing in
# docs/design.md); tools/draw_layers.sh --check exits 1 if docs/layers.dot is not what the
# targets give now.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
check=0
if [ "${1:-}" = --check ]; then check=1; fi
command -v dot >/dev/null || { echo "draw_layers: error: Graphviz's dot is missing (apt-get install graphviz)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Only our libraries: external ones (Eigen, PCL, VTK, ...) and the tools' static helper are left
# out, so the drawing is the layers and nothing else.
cat > "$work/CMakeGraphVizOptions.cmake" <<'OPTIONS'
set(GRAPHVIZ_GRAPH_NAME "cfear layers")
set(GRAPHVIZ_EXECUTABLES OFF)
set(GRAPHVIZ_EXTERNAL_LIBS OFF)
set(GRAPHVIZ_GENERATE_PER_TARGET OFF)
set(GRAPHVIZ_GENERATE_DEPENDERS OFF)
set(GRAPHVIZ_IGNORE_TARGETS "^cfear_cli$;^cfear_all$")
OPTIONS
cmake -S "$root" -B "$work" -DCFEAR_BUILD_TESTS=OFF -DCFEAR_BUILD_EXAMPLES=OFF \
  -DCFEAR_BUILD_BENCHMARKS=OFF -DCFEAR_PYTHON=OFF -DCFEAR_BUILD_TOOLS=OFF \
  --graphviz="$work/targets.dot" >/dev/null
# CMake names nodes by counter ("node3"); keep its edges and labels, drop the legend, and draw
# bottom-up so the method is at the foot of the page. Sorted, so the file changes only when the
# targets do.
{
  echo 'digraph "cfear layers" {'
  echo '  rankdir = BT; node [shape = box, fontname = "Helvetica", fontsize = 11];'
  grep -E '^\s*"node[0-9]+" \[' "$work/targets.dot" | sed -E 's/ shape = [a-z]+//; s/\s*\];/ ];/' | sort
  grep -E '^\s*"node[0-9]+" -> "node[0-9]+"' "$work/targets.dot" | sed -E 's/ \/\/.*$//; s/\s*\[[^]]*\]//' | sort
  echo '}'
} > "$work/layers.dot"
if [ $check = 1 ]; then
  diff -u "$root/docs/layers.dot" "$work/layers.dot" >&2 || {
    echo "draw_layers: docs/layers.dot is out of date: run tools/draw_layers.sh" >&2; exit 1; }
  exit 0
fi
cp "$work/layers.dot" "$root/docs/layers.dot"
dot -Tsvg "$root/docs/layers.dot" -o "$root/docs/layers.svg"
echo "draw_layers: docs/layers.dot and docs/layers.svg"
