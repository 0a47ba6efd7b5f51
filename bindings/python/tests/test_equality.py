"""The Python package gives the Rust API's bends, poses, ticks, deformed points and pixels,
bit for bit (the C test program checks the same for the C ABI)."""

from array import array

import numpy as np
import pytest

import toonbend

TICKS = 1000
LOCAL_POINTS = [(0.0, 0.0), (10.0, 2.0), (22.5, 0.0), (40.0, -3.0)]


def as_f32(values):
    return np.asarray(values, dtype=np.float32).ravel()


def same(got, want):
    got, want = as_f32(got), as_f32(want)
    assert got.shape == want.shape
    # Bit for bit: equal floats, and the same bits (so -0.0 and NaN count too).
    assert got.tobytes() == want.tobytes(), f"first difference at {np.flatnonzero(got != want)[:5]}"


def test_the_walk_solves_to_the_rust_bends(rig, reference):
    table = rig.solve("walk")
    assert table.dtype == np.float32
    assert table.shape == (rig.clip_frames("walk"), len(rig.bendable_bones))
    same(table, reference("walk.f32"))


def test_options_are_read_as_the_rust_api_takes_them(rig, reference):
    table = rig.solve("walk", smoothing="spring:0.05", curve="sin2", motion_space="root", b_max=0.5, causal=True)
    same(table, reference("walk_options.f32"))
    assert not np.array_equal(table, rig.solve("walk")), "the options change the bends"


def test_a_sampled_pose_is_the_rust_pose(rig, reference):
    pose = rig.sample("walk", 3.5)
    joints, angles = pose.joints(), pose.angles()
    cells = np.concatenate([joints.reshape(-1, 4), angles], axis=1)
    same(cells, reference("pose.f32"))


def test_a_thousand_ticks_give_the_rust_benders_bends(rig, reference):
    dts, frames = reference("ticks_dt.f32"), reference("ticks_frame.f32")
    assert len(dts) == TICKS
    by_pose = toonbend.RealtimeBender(rig)
    by_joints = toonbend.RealtimeBender(rig, smoothing="paper", v_max=300.0)
    assert (by_pose.latency, by_joints.latency) == (0, 1)
    rows_pose, rows_joints = [], []
    for dt, frame in zip(dts, frames):
        pose = rig.sample("walk", frame)
        rows_pose.append(by_pose.update(pose, dt))
        rows_joints.append(by_joints.update(pose.joints(), dt))
    same(rows_pose, reference("ticks_pose.f32"))
    same(rows_joints, reference("ticks_joints.f32"))
    mapped = [by_pose.deform(bone, LOCAL_POINTS) for bone in range(len(rig.bones))]
    same(mapped, reference("ticks_deform.f32"))


def test_a_frames_arcs_carry_points_as_in_rust(rig, reference):
    bends = rig.clip_bends("walk")
    same(bends.table(), reference("walk.f32"))
    mapped = [bends.deform(7, name, np.array(LOCAL_POINTS)) for name in rig.bones]
    same(mapped, reference("clip_deform.f32"))


def test_a_rendered_frame_has_the_rust_pixels(rig, reference):
    pixels = rig.render("walk", 5, (160, 120))
    assert pixels.shape == (120, 160, 4) and pixels.dtype == np.uint8
    assert pixels.tobytes() == reference("frame.rgba")


def test_without_numpy_the_same_values_come_as_lists_and_bytes(rig, reference, lists):
    table = rig.solve("walk")
    assert isinstance(table, list) and isinstance(table[0], list)
    same(table, reference("walk.f32"))
    pixels = rig.render("walk", 5, (160, 120))
    assert isinstance(pixels, bytes) and pixels == reference("frame.rgba")
    bender = toonbend.RealtimeBender(rig)
    bends = bender.update([[list(j) for j in bone] for bone in rig.sample("walk", 1.0).joints()], 1 / 60)
    assert isinstance(bends, list) and len(bends) == len(rig.bendable_bones)
    points = bender.deform("thigh_r", [(10.0, 2.0)])
    assert isinstance(points, list) and len(points[0]) == 2


def test_stroke_runs_are_the_paths_in_their_bones_frames(rig):
    runs = rig.stroke_runs("leg_r", spacing=2.0)
    assert len(runs) == 1 and not runs[0]["closed"]
    bones, points = runs[0]["bones"], runs[0]["points"]
    assert set(bones) == {"thigh_r", "shin_r"} and len(points) > 20
    # Along the chain, each point is in its own bone's frame: x restarts at the knee.
    knee = bones.index("shin_r")
    assert points[knee - 1][0] > points[knee][0]
    # A closed shape stays closed.
    assert all(run["closed"] for run in rig.stroke_runs("head"))
    # Rigidly, a bone-local point lands where the bone's frame puts it.
    setup = rig.setup_pose()
    world = setup.to_world("thigh_r", [points[0]])
    back = setup.to_local("thigh_r", world)
    assert np.allclose(back, [points[0]], atol=1e-4)
