"""A solve and a render release the GIL: another Python thread runs while they work."""

import json
import sys
import threading
import time

import toonbend

from conftest import WALKER


def progress_during(call):
    """How far a Python counting thread gets while `call` runs here, and how long it ran."""
    count = [0]
    stop = threading.Event()

    def counter():
        while not stop.is_set():
            count[0] += 1

    thread = threading.Thread(target=counter)
    thread.start()
    time.sleep(0.05)
    before = count[0]
    started = time.perf_counter()
    call()
    elapsed = time.perf_counter() - started
    during = count[0] - before
    stop.set()
    thread.join()
    return during, elapsed


def rate():
    """Counts a second of the same loop makes alone."""
    count, end = 0, time.perf_counter() + 0.1
    while time.perf_counter() < end:
        count += 1
    return count * 10


def long_walk():
    """The walker with a walk of 100000 frames: a solve long enough to time."""
    rig = json.loads(WALKER.read_text())
    rig["clips"]["walk"]["frames"] = 100_000
    return toonbend.Rig.from_bytes(json.dumps(rig))


def check_released(call):
    old = sys.getswitchinterval()
    # With the GIL held, the counter could only run at a switch, before or after the call.
    sys.setswitchinterval(0.001)
    try:
        during, elapsed = progress_during(call)
    finally:
        sys.setswitchinterval(old)
    assert elapsed > 0.05, f"the call took {elapsed:.3f} s, too short to tell"
    # The counter made at least a tenth of its lone rate over the call (sharing the cores).
    expected = rate() * elapsed
    assert during > 0.1 * expected, f"{during} counts over {elapsed:.3f} s, {expected:.0f} alone"


def test_solve_releases_the_gil():
    rig = long_walk()
    check_released(lambda: rig.solve("walk"))


def test_render_releases_the_gil(rig):
    check_released(lambda: rig.render("walk", 5, (1600, 1200)))
