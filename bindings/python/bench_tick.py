"""The cost of one real-time tick from Python, against the same tick in Rust.

    python bindings/python/bench_tick.py [--rust-ns NS]

Times `RealtimeBender.update` on the walker's walk at 60 ticks a second, three ways: with a
`Pose` sampled beforehand (what `toonbend bench` times in Rust), with the joints as a numpy
array, and as nested lists; the median per tick over many batches. The Rust cost comes from
`cargo run --release -p toonbend-embed --example tick_cost` unless `--rust-ns` gives it. Build
the wheel with `maturin build --release` for numbers worth comparing.
"""

import argparse
import statistics
import subprocess
import time
from pathlib import Path

import toonbend

ROOT = Path(__file__).resolve().parents[2]


def median_ns_per_tick(bender, inputs, batches=200):
    per_tick = []
    dt = 1 / 60
    for _ in range(batches):
        started = time.perf_counter_ns()
        for item in inputs:
            bender.update(item, dt)
        per_tick.append((time.perf_counter_ns() - started) / len(inputs))
    return statistics.median(per_tick)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rust-ns", type=float, help="the Rust cost per tick in ns")
    args = parser.parse_args()
    rig = toonbend.Rig.load(ROOT / "examples" / "walk_cycle" / "walker.json")
    ticks = 240
    poses = [rig.sample("walk", t * rig.fps / 60) for t in range(ticks)]
    ways = {"Pose": poses}
    try:
        import numpy  # noqa: F401

        ways["numpy joints"] = [p.joints() for p in poses]
    except ImportError:
        pass
    toonbend._toonbend._use_numpy(False)
    ways["list joints"] = [p.joints() for p in poses]
    toonbend._toonbend._use_numpy(True)

    rust = args.rust_ns
    if rust is None:
        out = subprocess.run(
            ["cargo", "run", "-q", "--release", "-p", "toonbend-embed", "--example", "tick_cost"],
            cwd=ROOT, check=True, capture_output=True, text=True,
        )
        rust = float(out.stdout.strip())
    print(f"walker, {len(rig.bendable_bones)} bendable bones; Rust RealtimeBender::update: {rust:.0f} ns per tick")
    for name, inputs in ways.items():
        bender = toonbend.RealtimeBender(rig)
        median_ns_per_tick(bender, inputs, batches=5)  # warm up
        ns = median_ns_per_tick(bender, inputs)
        print(f"  Python update({name:13}) {ns:7.0f} ns per tick, {ns - rust:6.0f} ns over Rust")


if __name__ == "__main__":
    main()
