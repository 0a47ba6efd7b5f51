"""Errors are exceptions with the command line's message (the file and the place), never a
crash; bad arguments say what they accept."""

import numpy as np
import pytest

import toonbend

BAD_LENGTH = b'{ "format": "toonbend/1", "fps": 24, "bones": [ { "name": "hip", "length": -1 } ] }'


def test_a_bad_rig_raises_rig_error_naming_the_file_and_the_place(tmp_path):
    path = tmp_path / "bad.json"
    path.write_bytes(BAD_LENGTH)
    with pytest.raises(toonbend.RigError) as caught:
        toonbend.Rig.load(path)
    message = str(caught.value)
    # What `toonbend inspect bad.json` prints: the file, the JSON path, the bone, the range.
    assert message == (
        f"{path}: bones[0].length (bone \"hip\"): length must be greater than 0 and at most 1000000, found -1"
    )
    assert isinstance(caught.value, toonbend.ToonbendError)


def test_a_syntax_error_names_the_line_and_column():
    with pytest.raises(toonbend.RigError, match=r"^broken\.json: line 2, column \d+: "):
        toonbend.Rig.from_bytes('{ "format": "toonbend/1",\n  "bones": [ oops ] }', name="broken.json")


def test_a_missing_file_is_an_os_error():
    with pytest.raises(OSError, match="no/such/rig.json: no such file"):
        toonbend.Rig.load("no/such/rig.json")


def test_bad_options_say_what_they_accept(rig):
    with pytest.raises(ValueError, match='unknown smoothing "wobbly"; possible values: none, paper, gaussian, spring'):
        rig.solve("walk", smoothing="wobbly")
    with pytest.raises(ValueError, match="b_max: expected radians from 0 to pi"):
        rig.solve("walk", b_max=7.0)
    with pytest.raises(TypeError, match="unknown option 'bmax'"):
        rig.solve("walk", bmax=0.5)
    with pytest.raises(ValueError, match=r'unknown clip "wlak" \(did you mean "walk"\?\)'):
        rig.solve("wlak")
    with pytest.raises(ValueError, match="cannot run tick by tick"):
        toonbend.RealtimeBender(rig, smoothing="gaussian")
    with pytest.raises(ValueError, match="causal is an option of a clip's solve"):
        toonbend.RealtimeBender(rig, causal=True)


def test_wrong_shapes_and_ranges_are_value_errors(rig):
    bender = toonbend.RealtimeBender(rig)
    with pytest.raises(ValueError, match="update the bender"):
        bender.deform("thigh_r", [(1.0, 2.0)])
    joints = rig.sample("walk", 0.0).joints()
    with pytest.raises(ValueError, match="pose: expected 15 bones"):
        bender.update(joints[:-1], 1 / 60)
    with pytest.raises(ValueError, match="4 numbers per bone"):
        bender.update(np.zeros(7), 1 / 60)
    with pytest.raises(ValueError, match='unknown bone "thigh"'):
        bender.update(joints, 1 / 60) is not None and bender.deform("thigh", [(0.0, 0.0)])
    with pytest.raises(ValueError, match="pairs"):
        bender.deform("thigh_r", [1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match="outside the clip"):
        rig.clip_bends("walk").deform(rig.clip_frames("walk"), "thigh_r", [(0.0, 0.0)])
    with pytest.raises(ValueError, match="canvas size 0x10"):
        rig.render("walk", 0, (0, 10))
    with pytest.raises(ValueError, match="outside the clip"):
        rig.render("throw", 10_000, (16, 16))
