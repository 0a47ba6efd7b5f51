//! What a BVH import is asked for: the plane to draw in, the frame rate, the scale, where to
//! start and whether to level the floor; and why it can refuse.

use crate::load::Limits;

/// The plane a capture is drawn in. The capture's up is +Y (as in CMU and Mixamo files).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub enum Plane {
    /// The side view: forward (+Z, the CMU walks' direction of travel) drawn as +x, up as +y.
    Sagittal,
    /// The front view: +X (the character's left, when it faces +Z) drawn as +x, up as +y.
    Frontal,
    /// The side view about the principal horizontal direction of the root's travel, drawn
    /// toward +x; +Z when the root barely travels. The default: a capture that walks along
    /// X comes out as a side view too, where `Sagittal` would draw it from the front.
    #[default]
    Auto,
}

// The words of `import-bvh --plane`.
crate::words::words!(Plane, "plane", { Sagittal => "sagittal", Frontal => "frontal", Auto => "auto" });

/// Choices for [`import`](super::import()).
#[derive(Clone, Debug, PartialEq)]
pub struct ImportOptions {
    /// The plane to project onto.
    pub plane: Plane,
    /// Frames per second of the clip written: the capture is resampled to it. Default 24: the
    /// rate cartoon timing is counted in, and over 1/24 s a limb's motion has a direction the
    /// capture's frame-to-frame jitter does not swamp, as it can over 1/120 s.
    pub fps: f32,
    /// Factor from capture units to rig units.
    pub scale: f32,
    /// The first capture frame used (some captures begin with an added T-pose frame).
    pub first_frame: usize,
    /// The character's name in the rig.
    pub name: Option<String>,
    /// Turn the drawing so that the floor the planted feet stand on is level, when it slopes
    /// by a little (a capture whose up axis is not square to its floor makes a walk climb
    /// or sink as it travels). Default `true`.
    pub level_floor: bool,
    /// The limits the rig written must load within: a capture whose resampled clip would
    /// have more frames, or frames x bones, than these allow is refused (naming its
    /// `Frame Time:` line) before anything is allocated. Default [`Limits::default`].
    pub limits: Limits,
}

impl Default for ImportOptions {
    fn default() -> Self {
        ImportOptions {
            plane: Plane::Auto,
            fps: 24.0,
            scale: 1.0,
            first_frame: 0,
            name: None,
            level_floor: true,
            limits: Limits::default(),
        }
    }
}

/// Why a capture could not be imported.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ImportError {
    /// The clip's frame rate is out of range.
    #[error("fps must be above 0 and at most 1000, found {0}")]
    Fps(f32),
    /// The scale is not a positive finite number.
    #[error("scale must be a finite number above 0, found {0}")]
    Scale(f32),
    /// The first frame is past the capture's last.
    #[error("the first frame {first} is past the capture's last frame ({last})")]
    FirstFrame {
        /// The frame asked for.
        first: usize,
        /// The capture's last frame.
        last: usize,
    },
    /// The capture has no frames.
    #[error("the capture has no frames")]
    NoFrames,
    /// Resampled at the clip's rate the capture would make a clip above the rig's limits.
    #[error(
        "line {line}: Frame Time {frame_time} s makes the capture {frames:.0} frames long at the clip's rate, \
         above the {max} a rig takes (max_frames, or max_bone_frames over the bones); a lower fps or a shorter \
         capture gives fewer"
    )]
    TooManyFrames {
        /// The 1-based line of `Frame Time:`.
        line: usize,
        /// Its value.
        frame_time: f32,
        /// The frames the resampling would give (may be infinite).
        frames: f64,
        /// The most allowed.
        max: u64,
    },
    /// Every joint sits on its parent: there is no segment to make a bone of.
    #[error("every joint of the capture sits on its parent: no segment to make a bone of")]
    NoSegments,
}
