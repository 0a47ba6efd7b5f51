"""Fixtures: the walker, and the Rust API's results on it (toonbend_embed::reference), which
these tests compare with bit for bit.

The reference is written by `cargo run -p toonbend-embed --example reference`, run here unless
TOONBEND_REFERENCE names a directory that already holds it.
"""

import os
import subprocess
from array import array
from pathlib import Path

import pytest

import toonbend

ROOT = Path(__file__).resolve().parents[3]
WALKER = ROOT / "examples" / "walk_cycle" / "walker.json"


@pytest.fixture(scope="session")
def reference_dir():
    given = os.environ.get("TOONBEND_REFERENCE")
    if given:
        return Path(given)
    out = ROOT / "target" / "toonbend-reference"
    subprocess.run(
        ["cargo", "run", "-q", "-p", "toonbend-embed", "--example", "reference", "--", str(WALKER), str(out)],
        cwd=ROOT,
        check=True,
    )
    return out


@pytest.fixture(scope="session")
def reference(reference_dir):
    """name -> the file's little-endian floats (or bytes, for `frame.rgba`)."""

    def read(name):
        data = (reference_dir / name).read_bytes()
        if name.endswith(".rgba"):
            return data
        values = array("f")
        values.frombytes(data)
        return values

    return read


@pytest.fixture(scope="session")
def rig():
    return toonbend.Rig.load(WALKER)


@pytest.fixture
def lists():
    """Arrays as lists and bytes, as where numpy is absent (Blender's Python, say)."""
    toonbend._toonbend._use_numpy(False)
    yield
    toonbend._toonbend._use_numpy(True)
