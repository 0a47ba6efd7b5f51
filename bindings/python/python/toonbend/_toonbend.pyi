"""Type stubs of toonbend's extension module (re-exported by `toonbend`)."""

import os
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

__version__: str

# A float32 numpy array when numpy imports, else nested lists of floats.
FloatArray = Any
# A uint8 numpy array (height, width, 4) when numpy imports, else bytes.
Pixels = Any
# A bone by name or by index in Rig.bones.
BoneRef = Union[str, int]
# Points (x, y): an (n, 2) array or a sequence of pairs.
Points = Union[Sequence[Sequence[float]], Any]

class ToonbendError(Exception):
    """The base of toonbend's own exceptions."""

class RigError(ToonbendError):
    """The rig is not a valid toonbend/1 file: the message names the file and the place."""

class RenderError(ToonbendError):
    """A frame could not be rendered."""

class Rig:
    """A toonbend/1 rig, loaded and validated. Immutable, and safe to share between threads."""

    @staticmethod
    def load(path: Union[str, "os.PathLike[str]"]) -> "Rig":
        """Loads the rig at `path`: `RigError` for a bad rig, `OSError` for an unreadable file."""
    @staticmethod
    def from_bytes(data: Union[bytes, str], name: str = "<bytes>") -> "Rig":
        """Reads a rig from UTF-8 JSON; `name` stands for the file in error messages."""
    @property
    def name(self) -> Optional[str]: ...
    @property
    def fps(self) -> float: ...
    @property
    def y_up(self) -> bool:
        """Whether the rig's y axis points up (else down, as on a screen)."""
    @property
    def bones(self) -> List[str]:
        """Every bone's name, parents first: the index of a bone everywhere."""
    @property
    def parents(self) -> List[Optional[int]]:
        """Each bone's parent's index in `bones`, or None for a root."""
    @property
    def bendable_bones(self) -> List[str]:
        """The bones that bend: the columns of `solve` and of a bender's bends."""
    @property
    def clips(self) -> List[str]: ...
    @property
    def strokes(self) -> List[Dict[str, Any]]:
        """Every stroke: {"name", "kind" ("limb", "shape", "line"), "bones"}."""
    def clip_frames(self, clip: Optional[str] = None) -> int: ...
    def clip_loops(self, clip: Optional[str] = None) -> bool: ...
    def solve(
        self,
        clip: Optional[str] = None,
        *,
        b_max: Optional[float] = None,
        v_max: Optional[float] = None,
        hyper_blend: Optional[float] = None,
        smoothing: Optional[str] = None,
        curve: Optional[str] = None,
        motion_space: Optional[str] = None,
        causal: bool = False,
        straight: bool = False,
        sbend: bool = False,
        bend_torso: bool = False,
    ) -> FloatArray:
        """Every drawn bend of `clip`, radians: (frames, len(bendable_bones)). Releases the GIL."""
    def clip_bends(self, clip: Optional[str] = None, **options: Any) -> "ClipBends":
        """As `solve`, keeping the solved clip (its table and `deform`)."""
    def render(
        self, clip: Optional[str], frame: int, size: Tuple[int, int], **options: Any
    ) -> Pixels:
        """Frame `frame` of `clip` at size (width, height): RGBA8 rows from the top. Releases the GIL."""
    def sample(self, clip: Optional[str], frame: float) -> "Pose":
        """The pose of `clip` at a (fractional) frame: what `RealtimeBender.update` takes."""
    def setup_pose(self) -> "Pose":
        """The pose the rig is drawn in, with no clip."""
    def stroke_runs(
        self, stroke: Union[str, int], tolerance: float = 0.25, spacing: Optional[float] = None
    ) -> List[Dict[str, Any]]:
        """A stroke's path flattened in its bones' frames: [{"closed", "bones", "points"}];
        with `spacing`, lines cut into pieces at most that long."""

class Pose:
    """Every bone of a rig in world space on one frame."""

    def joints(self) -> FloatArray:
        """Each bone's start and end joint: (bones, 2, 2)."""
    def angles(self) -> FloatArray:
        """Each bone's world angle (radians) and stretch: (bones, 2)."""
    def to_world(self, bone: BoneRef, points: Points) -> FloatArray:
        """Bone-local points to world, rigidly (unbent): (n, 2)."""
    def to_local(self, bone: BoneRef, points: Points) -> FloatArray:
        """World points to the bone's frame, rigidly: the inverse of `to_world`."""

class ClipBends:
    """A clip's solved bends, from `Rig.clip_bends`."""

    @property
    def frames(self) -> int: ...
    @property
    def bones(self) -> List[str]:
        """The bendable bones: the columns of `table`."""
    def table(self) -> FloatArray:
        """Every drawn bend, radians: (frames, len(bones))."""
    def deform(self, frame: int, bone: BoneRef, points: Points) -> FloatArray:
        """Bone-local points (x along the bone, y across) to world on `frame`, bent: (n, 2)."""

class RealtimeBender:
    """The bends of one character tick by tick. Used by one thread at a time."""

    def __init__(
        self,
        rig: Rig,
        *,
        smoothing: Optional[str] = None,
        b_max: Optional[float] = None,
        v_max: Optional[float] = None,
        hyper_blend: Optional[float] = None,
        curve: Optional[str] = None,
        motion_space: Optional[str] = None,
    ) -> None:
        """`smoothing`: "spring" (default), "spring:HALF_LIFE_S", "paper" (one tick late), "none"."""
    @property
    def bones(self) -> List[str]:
        """The bendable bones: the order of the bends `update` returns."""
    @property
    def latency(self) -> int:
        """Ticks between a pose and its bends: 1 with "paper" smoothing, else 0."""
    def update(self, pose: Union[Pose, Any], dt: float) -> List[float]:
        """A tick `dt` seconds after the last, from a Pose or joints (bones, 2, 2): the bends,
        one per bendable bone, as a list (cheaper than an array for a handful of floats)."""
    def reset(self) -> None:
        """Forgets the past: the next tick is a first one."""
    def deform(self, bone: BoneRef, points: Points) -> FloatArray:
        """Bone-local points to world through the bone's arc as of the last bends: (n, 2)."""
