#!/bin/sh
# The smoothing table of README.md ("Beyond the paper"): for each smoothing (none, paper,
# gaussian, spring, steady) on the walker's walk and run and on the CMU walk 07_01, the sign
# flips per limb per cycle (between bends of half a degree or more; and visible: both sides at
# least 2 degrees), the pops per cycle over the limbs, and the largest frame-to-frame jump of
# any limb's bend; and, so that a filter cannot win by flattening every bend, the mean |bend|
# over the limbs, kept as a percentage of the raw bends'.
#
#   scripts/smoothing_table.sh [TOONBEND_BINARY]
#
# The binary defaults to target/release/toonbend (build it with `cargo build --release`).
# The capture is read from $TOONBEND_MOCAP_DIR/cmu_07_01_walk.bvh (the CMU captures are not
# in this repository).
#
# Cycles: the walker's walk (28 frames) and run (16 frames) loop over one gait cycle each.
# The capture does not loop: its flips are counted over its frames - 1 steps, which span
# (frames - 1) / fps seconds, divided by the walk's cycle of about 1.09 s.
set -eu

bin=${1:-target/release/toonbend}
mocap=${TOONBEND_MOCAP_DIR:?set TOONBEND_MOCAP_DIR to the directory holding cmu_07_01_walk.bvh}
cycle_s=1.09

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$bin" import-bvh "$mocap/cmu_07_01_walk.bvh" -o "$tmp/cmu.json" --first-frame 1 >/dev/null 2>&1

# The capture's frames and frame rate, from `validate` and the rig file.
frames=$("$bin" validate "$tmp/cmu.json" | sed -n 's/.* \([0-9][0-9]*\) frames$/\1/p')
fps=$(sed -n 's/^ *"fps": *\([0-9.]*\).*/\1/p' "$tmp/cmu.json" | head -n 1)
cmu_cycles=$(awk -v n="$frames" -v f="$fps" -v c="$cycle_s" 'BEGIN { printf "%.3f", (n - 1) / f / c }')

echo "| clip | smoothing | sign flips per limb per cycle | visible flips per limb per cycle | pops per cycle | largest jump (deg) | mean bend kept |"
echo "|---|---|---:|---:|---:|---:|---:|"
for clip in walk run cmu; do
    case $clip in
        cmu) rig=$tmp/cmu.json; clip_flag=""; cycles=$cmu_cycles; name="CMU 07_01 ($cmu_cycles cycles)" ;;
        *) rig=builtin:walker; clip_flag="--clip $clip"; cycles=1; name="walker $clip (1 cycle)" ;;
    esac
    raw=""
    for smoothing in none paper gaussian spring steady; do
        # shellcheck disable=SC2086
        row=$("$bin" inspect "$rig" $clip_flag --summary --format csv --smoothing "$smoothing" |
            awk -F, -v c="$cycles" -v name="$name" -v s="$smoothing" -v raw="$raw" '
                NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
                {
                    n++
                    flips += $(col["sign_flips"])
                    visible += $(col["visible_flips"])
                    pops += $(col["pops"])
                    j = $(col["max_jump_deg"]) + 0
                    if (j > jump) jump = j
                    mean += $(col["mean_abs_bend_deg"])
                }
                END {
                    mean /= n
                    if (raw == "") raw = mean
                    printf "%s | %s | %s | %.2f | %.2f | %.1f | %.1f | %.0f%% |\n", mean, name, s, flips / n / c, visible / n / c, pops / c, jump, 100 * mean / raw
                }')
        # The first field is the mean |bend|: kept from `none` to scale the others by.
        mean=${row%% |*}
        if [ -z "$raw" ]; then raw=$mean; fi
        echo "|${row#* |}"
    done
done
