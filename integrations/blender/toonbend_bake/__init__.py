"""toonbend for Blender: bakes toonbend's cartoon limb bends (Noble & Tang 2006) into a
Grease Pencil figure's frames. Needs the `toonbend` Python package in Blender's Python (see
docs/embedding.md, "Blender")."""

bl_info = {
    "name": "toonbend bake",
    "author": "toonbend",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "View3D > Sidebar > toonbend",
    "description": "Bake toonbend's limb bends into Grease Pencil frames",
    "category": "Animation",
}

import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, IntProperty, StringProperty

from . import bake as baking

SMOOTHING = [
    ("RIG", "Rig's", "The rig file's smoothing"),
    ("none", "None", "The raw bends"),
    ("paper", "Paper", "The paper's rule: opposite signs on neighbouring frames summed"),
    ("gaussian", "Gaussian", "A Gaussian window over the frames (sigma below, in frames)"),
    ("spring", "Spring", "A critically damped spring (half-life below, in seconds)"),
]
CURVE = [("RIG", "Rig's", ""), ("paper", "Paper", ""), ("sin2", "sin²", ""), ("smoothstep", "Smoothstep", "")]
SPACE = [("RIG", "Rig's", ""), ("world", "World", ""), ("root", "Root", "As on a treadmill")]


def _rig(path):
    import toonbend

    return toonbend.Rig.load(bpy.path.abspath(path))


class TOONBEND_OT_build_figure(bpy.types.Operator):
    """Draw a toonbend rig as a Grease Pencil figure in its setup pose, its points weighted to the bones"""

    bl_idname = "toonbend.build_figure"
    bl_label = "Build figure from rig"
    bl_options = {"REGISTER", "UNDO"}

    rig_path: StringProperty(name="Rig", subtype="FILE_PATH")
    scale: FloatProperty(name="Scale", default=0.01, min=1e-6, description="Blender units per rig unit")

    def execute(self, context):
        path = self.rig_path or context.scene.toonbend_rig_path
        try:
            obj = baking.build_figure(_rig(path), scale=self.scale)
        except Exception as e:  # the toonbend message names the file and the place
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        context.view_layer.objects.active = obj
        return {"FINISHED"}


class TOONBEND_OT_bake(bpy.types.Operator):
    """Bake a toonbend clip's bends into the active Grease Pencil object's frames"""

    bl_idname = "toonbend.bake"
    bl_label = "Bake bends"
    bl_options = {"REGISTER", "UNDO"}

    rig_path: StringProperty(name="Rig", subtype="FILE_PATH")
    clip: StringProperty(name="Clip", description="The clip to bake; empty for the rig's first")
    scale: FloatProperty(name="Scale", default=0.01, min=1e-6, description="Blender units per rig unit")
    frame_start: IntProperty(name="First frame", default=1)
    use_b_max: BoolProperty(name="Replace b_max", default=False)
    b_max: FloatProperty(name="b_max", subtype="ANGLE", default=0.6981, min=0.0, max=3.14159)
    use_v_max: BoolProperty(name="Replace v_max", default=False)
    v_max: FloatProperty(name="v_max", default=300.0, min=1e-3, description="Full-bend speed, rig units per second")
    smoothing: EnumProperty(name="Smoothing", items=SMOOTHING, default="RIG")
    smoothing_parameter: FloatProperty(
        name="Sigma / half-life", default=0.0, min=0.0, description="0 for the default (1.5 frames, 40 ms)"
    )
    curve: EnumProperty(name="Curve", items=CURVE, default="RIG")
    motion_space: EnumProperty(name="Motion space", items=SPACE, default="RIG")
    causal: BoolProperty(name="Causal", default=False, description="Motion from the previous frame, as a game")

    def solve_options(self):
        options = {"causal": self.causal}
        if self.use_b_max:
            options["b_max"] = self.b_max
        if self.use_v_max:
            options["v_max"] = self.v_max
        if self.smoothing != "RIG":
            word = self.smoothing
            if self.smoothing in ("gaussian", "spring") and self.smoothing_parameter > 0:
                word = f"{word}:{self.smoothing_parameter}"
            options["smoothing"] = word
        if self.curve != "RIG":
            options["curve"] = self.curve
        if self.motion_space != "RIG":
            options["motion_space"] = self.motion_space
        return options

    def invoke(self, context, event):
        return context.window_manager.invoke_props_dialog(self)

    def execute(self, context):
        path = self.rig_path or context.scene.toonbend_rig_path
        try:
            rig = _rig(path)
            frames = baking.bake(
                context.active_object, rig, self.clip or None, self.scale, self.frame_start, **self.solve_options()
            )
        except Exception as e:  # the toonbend message names the file and the place
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        self.report({"INFO"}, f"baked {frames} frames")
        return {"FINISHED"}


class TOONBEND_PT_panel(bpy.types.Panel):
    bl_label = "toonbend"
    bl_space_type = "VIEW_3D"
    bl_region_type = "UI"
    bl_category = "toonbend"

    def draw(self, context):
        layout = self.layout
        layout.prop(context.scene, "toonbend_rig_path")
        layout.operator(TOONBEND_OT_build_figure.bl_idname)
        layout.operator(TOONBEND_OT_bake.bl_idname)


CLASSES = (TOONBEND_OT_build_figure, TOONBEND_OT_bake, TOONBEND_PT_panel)


def register():
    bpy.types.Scene.toonbend_rig_path = StringProperty(name="Rig", subtype="FILE_PATH")
    for cls in CLASSES:
        bpy.utils.register_class(cls)


def unregister():
    for cls in reversed(CLASSES):
        bpy.utils.unregister_class(cls)
    del bpy.types.Scene.toonbend_rig_path
