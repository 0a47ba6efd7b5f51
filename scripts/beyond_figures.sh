#!/bin/sh
# The before/after pictures of README.md's "Beyond the paper" section, written into docs/
# (replacing the ones there): the four comparisons of examples/beyond_figures.rs and the
# interpolation curves of `toonbend curves --all-curves`.
#
#   scripts/beyond_figures.sh
set -eu
cd "$(dirname "$0")/.."
cargo run --quiet --example beyond_figures -- docs
cargo run --quiet -- curves --all-curves --size 640x480 -o docs/beyond_curves.png --force
