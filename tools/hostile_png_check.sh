#!/usr/bin/env bash
# The cost of refusing a hostile scan PNG: a real Oxford scan whose header is edited to claim
# 3779 x 250000 pixels (945 MB inflated), in a one-scan Oxford folder, run through
# cfear_convert; beside it the tool's start-up alone (--version). GNU time measures both.
#   tools/hostile_png_check.sh [build folder]   (needs ../shared/data/oxford_tiny)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
data=$root/../shared/data/oxford_tiny
[ -d "$data" ] || { echo "hostile_png_check: no real data at $data" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
stamp=1547131047108396
mkdir -p "$work/one/radar"
grep "^$stamp" "$data/radar.timestamps" > "$work/one/radar.timestamps"
python3 - "$data/radar/$stamp.png" "$work/one/radar/$stamp.png" <<'PY'
import struct, sys, zlib
png = bytearray(open(sys.argv[1], 'rb').read())
assert png[12:16] == b'IHDR'
png[20:24] = struct.pack('>I', 250000)                      # the height
png[29:33] = struct.pack('>I', zlib.crc32(bytes(png[12:29])) & 0xffffffff)
open(sys.argv[2], 'wb').write(png)
PY
echo "file: $(stat -c %s "$work/one/radar/$stamp.png") bytes, header claims 3779 x 250000"
/usr/bin/time -f "refusal: %e s, peak %M KB" "$build/tools/cfear_convert" "$work/one" "$work/out" \
  --no-gt --quiet || true
/usr/bin/time -f "start-up (--version): %e s, peak %M KB" "$build/tools/cfear_convert" --version
