#!/usr/bin/python3
"""The peer comparison: draw the frames toonbend drew, with pycairo, and write them as PNG.

Install pycairo for Debian's Python (what was used here, Debian 12, pycairo 1.20 on cairo 1.16):

    apt-get install -y python3-cairo        # then run this file with /usr/bin/python3

or, for another Python, `pip install pycairo`, which builds against cairo and needs
`apt-get install -y libcairo2-dev pkg-config` (and a C compiler) first.

The geometry comes from toonbend itself, so both draw exactly the same shapes:

    toonbend bench --frames 96 --dump-geometry geometry.json
    /usr/bin/python3 bench/pycairo_walk.py geometry.json [--jobs 2] [--out DIR] [--json]

Each frame is drawn as toonbend paints it (background, ground line and ticks, radial-gradient
contact shadows, then every fill with the nonzero rule and every stroke with round caps and
joins, anti-aliased) and encoded as PNG by cairo (libpng at its default compression) into
memory, or into DIR with --out. The time counted is drawing and encoding; reading the JSON is
not. With --jobs N the frames are shared among N processes, as toonbend shares them among
threads. bench/compare_pycairo.sh runs both and prints the ratio.
"""

import argparse
import io
import json
import math
import multiprocessing
import os
import statistics
import sys
import time

import cairo

FRAMES = None  # set before the workers fork, so they share it


def rgba(c):
    return c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, c[3] / 255.0


def draw(frame):
    """One frame's drawing onto a new surface."""
    surface = cairo.ImageSurface(cairo.FORMAT_ARGB32, frame["width"], frame["height"])
    ctx = cairo.Context(surface)
    ctx.set_antialias(cairo.ANTIALIAS_DEFAULT)
    ctx.set_source_rgba(*rgba(frame["background"]))
    ctx.paint()
    for op in frame["ops"]:
        kind = op["op"]
        if kind == "fill":
            ctx.set_fill_rule(cairo.FILL_RULE_WINDING)
            for polygon in op["polygons"]:
                ctx.move_to(*polygon[0])
                for p in polygon[1:]:
                    ctx.line_to(*p)
                ctx.close_path()
            ctx.set_source_rgba(*rgba(op["colour"]))
            ctx.fill()
        elif kind == "stroke":
            ctx.set_line_width(op["width"])
            ctx.set_line_cap(cairo.LINE_CAP_ROUND)
            ctx.set_line_join(cairo.LINE_JOIN_ROUND)
            for line, closed in zip(op["lines"], op["closed"]):
                ctx.move_to(*line[0])
                for p in line[1:]:
                    ctx.line_to(*p)
                if closed:
                    ctx.close_path()
            ctx.set_source_rgba(*rgba(op["colour"]))
            ctx.stroke()
        elif kind == "rect":
            left, top, right, bottom = op["ltrb"]
            ctx.rectangle(left, top, right - left, bottom - top)
            ctx.set_source_rgba(*rgba(op["colour"]))
            ctx.fill()
        elif kind == "shadow":
            (cx, cy), (rx, ry) = op["centre"], op["radii"]
            ctx.save()
            ctx.translate(cx, cy)
            ctx.scale(rx, ry)
            gradient = cairo.RadialGradient(0, 0, 0, 0, 0, 1)
            for offset, (r, g, b, a) in op["stops"]:
                gradient.add_color_stop_rgba(offset, r, g, b, a)
            ctx.arc(0, 0, 1, 0, 2 * math.pi)
            ctx.set_source(gradient)
            ctx.fill()
            ctx.restore()
        elif kind == "fade":
            polygon = op["polygon"]
            ctx.move_to(*polygon[0])
            for p in polygon[1:]:
                ctx.line_to(*p)
            ctx.close_path()
            r, g, b, a = rgba(op["colour"])
            gradient = cairo.LinearGradient(*op["from"], *op["to"])
            gradient.add_color_stop_rgba(0, r, g, b, a * op["opacity"])
            gradient.add_color_stop_rgba(1, r, g, b, 0)
            ctx.set_source(gradient)
            ctx.fill()
        else:
            raise ValueError(f"frame {frame['frame']}: unknown drawing op {kind!r}")
    return surface


def work(args):
    """Draws and encodes frames `indices`; returns (draw seconds, encode seconds, bytes) each."""
    indices, out_dir = args
    timings = []
    for i in indices:
        frame = FRAMES[i]
        t0 = time.perf_counter()
        surface = draw(frame)
        surface.flush()
        t1 = time.perf_counter()
        if out_dir:
            path = os.path.join(out_dir, f"frame_{frame['frame']:04d}.png")
            surface.write_to_png(path)
            size = os.path.getsize(path)
        else:
            buffer = io.BytesIO()
            surface.write_to_png(buffer)
            size = buffer.tell()
        t2 = time.perf_counter()
        timings.append((t1 - t0, t2 - t1, size))
    return timings


def main():
    global FRAMES
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("geometry", help="the JSON written by toonbend bench --dump-geometry")
    parser.add_argument("--jobs", type=int, default=1, help="processes (default 1)")
    parser.add_argument("--out", help="write the PNGs into this directory instead of memory")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args()
    if args.jobs < 1:
        parser.error("--jobs must be at least 1")
    with open(args.geometry) as f:
        FRAMES = json.load(f)["frames"]
    if not FRAMES:
        parser.error(f"{args.geometry}: no frames")
    if args.out:
        os.makedirs(args.out, exist_ok=True)
    n = len(FRAMES)
    # Warm up: the first frame once, untimed.
    work(([0], None))
    chunks = [(list(range(j, n, args.jobs)), args.out) for j in range(args.jobs)]
    start = time.perf_counter()
    if args.jobs == 1:
        results = [work(chunks[0])]
    else:
        with multiprocessing.get_context("fork").Pool(args.jobs) as pool:
            results = pool.map(work, chunks)
    wall = time.perf_counter() - start
    timings = [t for r in results for t in r]
    report = {
        "peer": f"pycairo {cairo.version} on cairo {cairo.cairo_version_string()}",
        "frames": n,
        "width": FRAMES[0]["width"],
        "height": FRAMES[0]["height"],
        "jobs": args.jobs,
        "fps": n / wall,
        "wall_s": wall,
        "draw_ms": 1e3 * statistics.median(t[0] for t in timings),
        "encode_ms": 1e3 * statistics.median(t[1] for t in timings),
        "png_kib_mean": statistics.mean(t[2] for t in timings) / 1024,
    }
    if args.json:
        print(json.dumps(report))
    else:
        print(
            f"{report['peer']}: {n} frames {report['width']}x{report['height']}, "
            f"{args.jobs} process(es): {report['fps']:.1f} frames/s; median per frame "
            f"draw {report['draw_ms']:.2f} ms, PNG {report['encode_ms']:.2f} ms "
            f"({report['png_kib_mean']:.1f} KiB)"
        )


if __name__ == "__main__":
    sys.exit(main())
