#!/usr/bin/env bash
# toonbend against pycairo on the same frames of the built-in walker, in one run: prints both
# frame rates and their ratios.
#
#   bench/compare_pycairo.sh            # 1024x1024, every core, 3 rounds
#   SIZE=512x512 THREADS=1 ROUNDS=5 bench/compare_pycairo.sh
#
# Needs pycairo for /usr/bin/python3 (`apt-get install -y python3-cairo`; see the top of
# bench/pycairo_walk.py). toonbend encodes PNG into memory at its default (fast) compression
# and also at `--png-compression default`; cairo writes PNG through libpng at its default.
# Each run is repeated ROUNDS times, the runs taking turns, so that load from elsewhere on the
# machine falls on all of them alike; the medians are compared.
set -euo pipefail
cd "$(dirname "$0")/.."

SIZE=${SIZE:-1024x1024}
THREADS=${THREADS:-$(nproc)}
FRAMES=${FRAMES:-480}
PEER_FRAMES=${PEER_FRAMES:-96}
ROUNDS=${ROUNDS:-3}
PYTHON=${PYTHON:-/usr/bin/python3}

cargo build --release --quiet
bin=target/release/toonbend
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

common=(--size "$SIZE" --frames "$FRAMES" --no-compare-gif --json)
"$bin" bench --size "$SIZE" --frames "$PEER_FRAMES" --threads 1 --no-compare-gif --json \
  --dump-geometry "$tmp/geometry.json" >/dev/null
for round in $(seq "$ROUNDS"); do
  "$bin" bench "${common[@]}" --threads "$THREADS" >"$tmp/toonbend.$round.json"
  "$PYTHON" bench/pycairo_walk.py "$tmp/geometry.json" --json >"$tmp/cairo_1.$round.json"
  "$bin" bench "${common[@]}" --threads 1 >"$tmp/toonbend_1.$round.json"
  "$PYTHON" bench/pycairo_walk.py "$tmp/geometry.json" --jobs "$THREADS" --json >"$tmp/cairo_n.$round.json"
  "$bin" bench "${common[@]}" --threads "$THREADS" --png-compression default \
    >"$tmp/toonbend_default.$round.json"
done

"$PYTHON" bench/summarize_compare.py "$tmp" "$THREADS" "$ROUNDS"
