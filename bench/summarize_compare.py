#!/usr/bin/python3
"""Prints the table of bench/compare_pycairo.sh from the JSON its runs wrote.

    summarize_compare.py DIR THREADS ROUNDS

DIR holds NAME.ROUND.json for NAME in toonbend, toonbend_default, toonbend_1 (toonbend bench
--json) and cairo_1, cairo_n (bench/pycairo_walk.py --json), ROUND from 1 to ROUNDS.
"""

import json
import os
import sys


def load(tmp, name, rounds):
    """Every round of one run, slowest first, and the round with the median frame rate."""
    runs = [json.load(open(os.path.join(tmp, f"{name}.{r}.json"))) for r in range(1, rounds + 1)]
    runs.sort(key=lambda r: r["fps"])
    return runs, runs[len(runs) // 2]


def main():
    tmp, threads, rounds = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    tb_all, tb = load(tmp, "toonbend", rounds)
    tbd_all, tbd = load(tmp, "toonbend_default", rounds)
    tb1_all, tb1 = load(tmp, "toonbend_1", rounds)
    c1_all, c1 = load(tmp, "cairo_1", rounds)
    cn_all, cn = load(tmp, "cairo_n", rounds)
    print(
        f"{os.cpu_count()} cores, {tb['width']}x{tb['height']}, walker walk, bent; medians of "
        f"{rounds} rounds (each round's frames/s in brackets)"
    )

    def row(name, r, runs):
        each = ", ".join(f"{x['fps']:.0f}" for x in runs)
        print(f"  {name:42s} {r['fps']:7.1f} frames/s [{each}]")

    row(f"toonbend, {threads} threads, PNG fast", tb, tb_all)
    row(f"toonbend, {threads} threads, PNG default", tbd, tbd_all)
    row("toonbend, 1 thread, PNG fast", tb1, tb1_all)
    row(f"{c1['peer']}, 1 process", c1, c1_all)
    row(f"pycairo, {threads} processes", cn, cn_all)
    print(f"  ratio toonbend ({threads} threads, PNG fast) / pycairo (1 process): {tb['fps'] / c1['fps']:6.1f}x")
    print(f"  ratio, both {threads}-way, both zlib-default PNG:                {tbd['fps'] / cn['fps']:6.1f}x")
    print(f"  ratio, one thread each, each at its default PNG:           {tb1['fps'] / c1['fps']:6.1f}x")
    s1 = tb1["stages_ms"]
    print(
        f"  one thread, median ms per frame: toonbend raster {s1['raster']:.2f} + PNG "
        f"{s1['encode']:.2f}; cairo draw {c1['draw_ms']:.2f} + PNG {c1['encode_ms']:.2f}"
    )
    if tb.get("cpu_ms_per_frame"):
        print(f"  toonbend CPU per frame ({threads} threads): {tb['cpu_ms_per_frame']:.2f} ms of one core")


if __name__ == "__main__":
    main()
