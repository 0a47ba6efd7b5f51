"""Baking toonbend's bends into Grease Pencil frames, with no UI: what the add-on's operators
call, and what the tests call headless.

A figure is a Grease Pencil object whose stroke points belong to bones: each point's bone is
the vertex group (named after a bone of the toonbend rig) that weighs most on it, or else the
bone its layer is named after. The layer's first keyframe is the rest drawing, in the rig's
setup pose, in the object's XZ plane (Blender's front view): rig x is Blender x, rig y
(upward) is Blender z, times `scale`. `bake` writes one keyframe per frame of the clip, every
point bent along its bone's arc as toonbend bends it.
"""

import bpy

INK = "toonbend ink"
FILL = "toonbend fill"


def _to_blender(rig, points, scale):
    """Rig points (x, y) to the object's (x, 0, z)."""
    up = 1.0 if rig.y_up else -1.0
    return [(x * scale, 0.0, up * y * scale) for x, y in points]


def _to_rig(rig, cos, scale):
    """The object's (x, y, z) back to rig points (x, y)."""
    up = 1.0 if rig.y_up else -1.0
    return [(co[0] / scale, up * co[2] / scale) for co in cos]


def _material(name, fill):
    material = bpy.data.materials.get(name)
    if material is None:
        material = bpy.data.materials.new(name)
        bpy.data.materials.create_gpencil_data(material)
        material.grease_pencil.color = (0.11, 0.10, 0.12, 1.0)
        material.grease_pencil.show_fill = fill
        material.grease_pencil.fill_color = (0.93, 0.86, 0.74, 1.0)
    return material


def build_figure(rig, name="toonbend figure", scale=0.01, spacing=2.0, tolerance=0.25, rest_frame=0):
    """A Grease Pencil object drawing `rig` in its setup pose at keyframe `rest_frame`: one
    layer per stroke, one vertex group per bone, each point weighted 1 on its bone. Limb and
    shape paths are cut every `spacing` rig units, so that straight lines have points to bend.
    Returns the object, linked to the scene's collection."""
    data = bpy.data.grease_pencils.new(name)
    obj = bpy.data.objects.new(name, data)
    bpy.context.scene.collection.objects.link(obj)
    groups = {bone: obj.vertex_groups.new(name=bone).index for bone in rig.bones}
    obj.data.materials.append(_material(INK, fill=False))
    obj.data.materials.append(_material(FILL, fill=True))
    setup = rig.setup_pose()
    for stroke in rig.strokes:
        layer = data.layers.new(stroke["name"], set_active=False)
        frame = layer.frames.new(rest_frame)
        for run in rig.stroke_runs(stroke["name"], tolerance=tolerance, spacing=spacing):
            world = [tuple(setup.to_world(bone, [point])[0]) for bone, point in zip(run["bones"], run["points"])]
            gp_stroke = frame.strokes.new()
            gp_stroke.points.add(len(world))
            gp_stroke.points.foreach_set("co", [c for co in _to_blender(rig, world, scale) for c in co])
            for i, bone in enumerate(run["bones"]):
                gp_stroke.points.weight_set(vertex_group_index=groups[bone], point_index=i, weight=1.0)
            gp_stroke.use_cyclic = run["closed"]
            gp_stroke.line_width = 12 if stroke["kind"] == "limb" else 6
            gp_stroke.material_index = 1 if stroke["kind"] == "shape" else 0
    return obj


def _bones_of(obj, layer, gp_stroke, rig_bones):
    """Each point's bone: its heaviest vertex group that names a rig bone, else the layer's
    name if it names one, else None (the point is carried rigidly: left where it is)."""
    named = [(g.index, g.name) for g in obj.vertex_groups if g.name in rig_bones]
    fallback = layer.info if layer.info in rig_bones else None
    bones = []
    for i in range(len(gp_stroke.points)):
        best, weight = fallback, 0.0
        for index, bone in named:
            w = gp_stroke.points.weight_get(vertex_group_index=index, point_index=i)
            if w > weight:
                best, weight = bone, w
        bones.append(best)
    return bones


def bake(obj, rig, clip=None, scale=0.01, frame_start=1, **options):
    """Bakes `clip` of `rig` (the first clip for None) into `obj`'s layers: keyframes
    `frame_start` to `frame_start + frames - 1`, each a copy of the layer's rest drawing (its
    first keyframe) with every point bent along its bone's arc on that frame. Keyframes other
    than the rest drawing are replaced. `options` are those of `toonbend.Rig.solve` (b_max,
    v_max, smoothing, curve, motion_space, causal, ...). Returns the number of frames baked."""
    if obj is None or obj.type != "GPENCIL":
        raise ValueError("bake needs a Grease Pencil object")
    solved = rig.clip_bends(clip, **options)
    setup = rig.setup_pose()
    rig_bones = set(rig.bones)
    for layer in obj.data.layers:
        if not layer.frames:
            continue
        rest = min(layer.frames, key=lambda f: f.frame_number)
        if rest.frame_number >= frame_start:
            raise ValueError(
                f"layer {layer.info!r}: its rest drawing is keyframe {rest.frame_number}, "
                f"which the bake from keyframe {frame_start} would cover; move it before"
            )
        # Every point of the rest drawing, as (bone, bone-local point) once for all frames.
        strokes = []
        for gp_stroke in rest.strokes:
            cos = [0.0] * (3 * len(gp_stroke.points))
            gp_stroke.points.foreach_get("co", cos)
            world = _to_rig(rig, [cos[i : i + 3] for i in range(0, len(cos), 3)], scale)
            bones = _bones_of(obj, layer, gp_stroke, rig_bones)
            groups = {}
            for i, bone in enumerate(bones):
                if bone is not None:
                    groups.setdefault(bone, []).append(i)
            local = {bone: setup.to_local(bone, [world[i] for i in idx]) for bone, idx in groups.items()}
            strokes.append((gp_stroke, cos, groups, local))
        for old in [f for f in layer.frames if f != rest]:
            layer.frames.remove(old)
        for t in range(solved.frames):
            frame = layer.frames.new(frame_start + t)
            for gp_stroke, cos, groups, local in strokes:
                bent = list(cos)
                for bone, idx in groups.items():
                    mapped = _to_blender(rig, solved.deform(t, bone, local[bone]), scale)
                    for i, co in zip(idx, mapped):
                        bent[3 * i] = co[0]
                        bent[3 * i + 2] = co[2]
                out = frame.strokes.new()
                out.points.add(len(gp_stroke.points))
                out.points.foreach_set("co", bent)
                for attribute in ("pressure", "strength"):
                    values = [0.0] * len(gp_stroke.points)
                    gp_stroke.points.foreach_get(attribute, values)
                    out.points.foreach_set(attribute, values)
                out.line_width = gp_stroke.line_width
                out.material_index = gp_stroke.material_index
                out.use_cyclic = gp_stroke.use_cyclic
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = frame_start, frame_start + solved.frames - 1
    scene.render.fps = round(rig.fps)
    return solved.frames
