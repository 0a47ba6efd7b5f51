"""The add-on in Blender, headless: build a Grease Pencil figure from the walker, bake the
walk, and check that every baked point is toonbend's own bent point for that frame (the
package's `ClipBends.deform` of the stroke's bone-local points) within 1e-3 rig units.

    blender -b --factory-startup --python-exit-code 1 --python integrations/blender/tests/test_bake.py -- SITE_DIR

SITE_DIR holds the toonbend package (the wheel unpacked). Exits non-zero on any failure.
"""

import math
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]
sys.path.insert(0, sys.argv[sys.argv.index("--") + 1])
sys.path.insert(0, str(HERE.parent))

import bpy  # noqa: E402

import toonbend  # noqa: E402
import toonbend_bake  # noqa: E402
from toonbend_bake import bake as baking  # noqa: E402

SCALE = 0.01
SPACING = 2.0
passed = 0


def check(condition, message):
    global passed
    if not condition:
        raise AssertionError(message)
    passed += 1


def points_of(gp_stroke):
    cos = [0.0] * (3 * len(gp_stroke.points))
    gp_stroke.points.foreach_get("co", cos)
    return [(cos[i] / SCALE, cos[i + 2] / SCALE) for i in range(0, len(cos), 3)]


def main():
    print(f"Blender {bpy.app.version_string}, Python {sys.version.split()[0]}, toonbend {toonbend.__version__}")
    bpy.ops.wm.read_factory_settings(use_empty=True)
    toonbend_bake.register()
    rig = toonbend.Rig.load(ROOT / "examples" / "walk_cycle" / "walker.json")
    obj = baking.build_figure(rig, scale=SCALE, spacing=SPACING)
    check(obj.type == "GPENCIL" and len(obj.data.layers) == len(rig.strokes), "a layer per stroke")

    frames = baking.bake(obj, rig, "walk", scale=SCALE)
    check(frames == rig.clip_frames("walk") == 28, f"{frames} frames baked")

    solved = rig.clip_bends("walk")
    worst, moved, points = 0.0, 0.0, 0
    for stroke in rig.strokes:
        layer = obj.data.layers[stroke["name"]]
        check(len(layer.frames) == frames + 1, f"{stroke['name']}: the rest drawing and {frames} keyframes")
        runs = rig.stroke_runs(stroke["name"], spacing=SPACING)
        for t in range(frames):
            frame = next(f for f in layer.frames if f.frame_number == 1 + t)
            check(len(frame.strokes) == len(runs), f"{stroke['name']} frame {t}: a stroke per run")
            pose = rig.sample("walk", t)
            for run, gp_stroke in zip(runs, frame.strokes):
                baked = points_of(gp_stroke)
                for (x, y), bone, local in zip(baked, run["bones"], run["points"]):
                    want = solved.deform(t, bone, [local])[0]
                    worst = max(worst, math.hypot(x - want[0], y - want[1]))
                    rigid = pose.to_world(bone, [local])[0]
                    moved = max(moved, math.hypot(want[0] - rigid[0], want[1] - rigid[1]))
                    points += 1
    check(worst < 1e-3, f"a baked point is {worst} rig units from toonbend's bent point")
    check(moved > 1.0, f"the limbs bend: a point leaves its rigid place by {moved}")
    print(f"{points} baked points match toonbend's bent geometry, worst {worst:.2e} rig units")

    # The operator, as the UI runs it, bakes with the settings it is given.
    bpy.context.view_layer.objects.active = obj
    result = bpy.ops.toonbend.bake(
        rig_path=str(ROOT / "examples" / "walk_cycle" / "walker.json"),
        clip="walk",
        scale=SCALE,
        use_b_max=True,
        b_max=0.0,
    )
    check(result == {"FINISHED"}, f"the operator returned {result}")
    straight = rig.clip_bends("walk", b_max=0.0)
    layer = obj.data.layers["leg_r"]
    frame = next(f for f in layer.frames if f.frame_number == 8)
    run = rig.stroke_runs("leg_r", spacing=SPACING)[0]
    for (x, y), bone, local in zip(points_of(frame.strokes[0]), run["bones"], run["points"]):
        want = straight.deform(7, bone, [local])[0]
        check(math.hypot(x - want[0], y - want[1]) < 1e-3, "the operator's b_max = 0 bakes the limbs straight")

    # Headless, an operator's error report is raised: toonbend's message names the file.
    try:
        bpy.ops.toonbend.bake(rig_path=str(ROOT / "no" / "rig.json"), clip="walk")
        check(False, "a missing rig cancels the operator")
    except RuntimeError as e:
        check("no/rig.json: no such file" in str(e), f"the operator reports {e}")
    toonbend_bake.unregister()
    print(f"blender bake: {passed} passed, 0 failed")


main()
