#!/bin/sh
# The pops table of README.md ("Bends that do not pop"): per clip and per limb, pops, mean
# |bend| and the largest frame-to-frame change with the paper's rule beside the default
# (steady) smoothing; then per clip the default whole-clip, with --causal and in a
# RealtimeBender at a jittered 60 Hz, and the bend each keeps against the paper's rule.
# Clips: the walker's walk, run and throw, the quadruped's trot (examples/quadruped/), and the
# CMU walk 07_01 imported from $TOONBEND_MOCAP_DIR/cmu_07_01_walk.bvh (left out, said aloud,
# when the variable is unset; the capture is not in this repository).
#
#   scripts/pops_table.sh
set -eu
cd "$(dirname "$0")/.."
cmu=""
if [ -n "${TOONBEND_MOCAP_DIR:-}" ]; then
    tmp=$(mktemp -d)
    trap 'rm -rf "$tmp"' EXIT
    cargo run --quiet --release -- import-bvh "$TOONBEND_MOCAP_DIR/cmu_07_01_walk.bvh" \
        -o "$tmp/cmu.json" --first-frame 1 >/dev/null 2>&1
    cmu=$tmp/cmu.json
else
    echo "note: TOONBEND_MOCAP_DIR is unset; the CMU walk is left out" >&2
fi
# shellcheck disable=SC2086
cargo run --quiet --release --example pops_table -- $cmu
