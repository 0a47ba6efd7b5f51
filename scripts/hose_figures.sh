#!/bin/sh
# The pictures of README.md's "Rubber hoses" section, written into docs/ (replacing the ones
# there): examples/hose_figures.rs on the hose walker.
#
#   scripts/hose_figures.sh
set -eu
cd "$(dirname "$0")/.."
cargo run --quiet --example hose_figures -- docs
