"""toonbend: cartoon limb bending for 2D skeletal animation (Noble & Tang 2006).

Load a rig, solve a clip's bends, bend a character tick by tick in a game loop, carry
bone-local points through a bone's arc, and render frames::

    import toonbend

    rig = toonbend.Rig.load("walker.json")
    bends = rig.solve("walk", smoothing="spring:0.04")   # (frames, bendable bones), radians
    bender = toonbend.RealtimeBender(rig, smoothing="spring")
    for tick in range(60):
        pose = rig.sample("walk", tick * rig.fps / 60)
        now = bender.update(pose, 1 / 60)                # one bend per bendable bone
    knee = bender.deform("thigh_r", [(45.0, 0.0)])        # a point on the thigh, bent
    pixels = rig.render("walk", 5, (320, 240))           # (240, 320, 4) uint8 RGBA

Angles are radians, as in the Rust API. Arrays are numpy arrays when numpy imports, lists (and
bytes for pixels) otherwise. A bad rig raises `RigError` with the message the command line
prints (the file and the place); a solve and a render release the GIL.
"""

from ._toonbend import (
    ClipBends,
    Pose,
    RealtimeBender,
    RenderError,
    Rig,
    RigError,
    ToonbendError,
    __version__,
)

__all__ = [
    "ClipBends",
    "Pose",
    "RealtimeBender",
    "RenderError",
    "Rig",
    "RigError",
    "ToonbendError",
    "__version__",
]
