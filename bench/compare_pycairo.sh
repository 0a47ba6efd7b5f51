#!/usr/bin/env bash
# toonbend against pycairo on the same frames of the built-in walker, in one run: prints both
# frame rates and their ratios.
#
#   bench/compare_pycairo.sh            # 1024x1024, every core
#   SIZE=512x512 THREADS=1 bench/compare_pycairo.sh
#
# Needs pycairo for /usr/bin/python3 (`apt-get install -y python3-cairo`; see the top of
# bench/pycairo_walk.py). toonbend encodes PNG into memory at its default (fast) compression
# and also at `--png-compression default`; cairo writes PNG through libpng at its default.
set -euo pipefail
cd "$(dirname "$0")/.."

SIZE=${SIZE:-1024x1024}
THREADS=${THREADS:-$(nproc)}
FRAMES=${FRAMES:-480}
PEER_FRAMES=${PEER_FRAMES:-96}
PYTHON=${PYTHON:-/usr/bin/python3}

cargo build --release --quiet
bin=target/release/toonbend
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

common=(--size "$SIZE" --frames "$FRAMES" --no-compare-gif --json)
"$bin" bench "${common[@]}" --threads "$THREADS" >"$tmp/toonbend.json"
"$bin" bench "${common[@]}" --threads "$THREADS" --png-compression default >"$tmp/toonbend_default.json"
"$bin" bench "${common[@]}" --threads 1 >"$tmp/toonbend_1.json"
"$bin" bench --size "$SIZE" --frames "$PEER_FRAMES" --threads 1 --no-compare-gif --json \
  --dump-geometry "$tmp/geometry.json" >/dev/null
"$PYTHON" bench/pycairo_walk.py "$tmp/geometry.json" --json >"$tmp/cairo_1.json"
"$PYTHON" bench/pycairo_walk.py "$tmp/geometry.json" --jobs "$THREADS" --json >"$tmp/cairo_n.json"

"$PYTHON" - "$tmp" "$THREADS" <<'EOF'
import json, os, sys
tmp, threads = sys.argv[1], int(sys.argv[2])
load = lambda name: json.load(open(os.path.join(tmp, name)))
tb, tbd, tb1 = load("toonbend.json"), load("toonbend_default.json"), load("toonbend_1.json")
c1, cn = load("cairo_1.json"), load("cairo_n.json")
print(f"{os.cpu_count()} cores, {tb['width']}x{tb['height']}, walker walk, bent")
def row(name, r, extra=""):
    print(f"  {name:44s} {r['fps']:8.1f} frames/s{extra}")
s = tb["stages_ms"]
row(f"toonbend, {threads} threads, PNG fast", tb,
    f"  (median ms: raster {s['raster']:.2f}, encode {s['encode']:.2f}, deform {s['deform']:.2f})")
row(f"toonbend, {threads} threads, PNG default", tbd)
row("toonbend, 1 thread, PNG fast", tb1)
row(f"{c1['peer']}, 1 process", c1, f"  (median ms: draw {c1['draw_ms']:.2f}, PNG {c1['encode_ms']:.2f})")
row(f"pycairo, {threads} processes", cn)
print(f"  ratio toonbend ({threads} threads) / pycairo (1 process):          {tb['fps'] / c1['fps']:6.1f}x")
print(f"  ratio toonbend / pycairo, both {threads}-way, PNG default:         {tbd['fps'] / cn['fps']:6.1f}x")
print(f"  ratio toonbend / pycairo, one thread each:                {tb1['fps'] / c1['fps']:6.1f}x")
s1 = tb1["stages_ms"]
print(f"  one thread, median ms per frame: toonbend raster {s1['raster']:.2f} + PNG {s1['encode']:.2f}, "
      f"cairo draw {c1['draw_ms']:.2f} + PNG {c1['encode_ms']:.2f}")
if tb.get("cpu_ms_per_frame"):
    print(f"  toonbend CPU per frame ({threads} threads): {tb['cpu_ms_per_frame']:.2f} ms of one core")
EOF
