//! A parsed capture ([`Bvh`]): its joints and channels, its frames, and the 3D forward
//! kinematics that pose it at any time.

use glam::{Quat, Vec3};
use std::fmt;

/// One channel of a joint, in the order its `CHANNELS` line lists them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Channel {
    /// Translation along x.
    Xposition,
    /// Translation along y.
    Yposition,
    /// Translation along z.
    Zposition,
    /// Rotation about x, degrees.
    Xrotation,
    /// Rotation about y, degrees.
    Yrotation,
    /// Rotation about z, degrees.
    Zrotation,
}

/// A joint of the hierarchy, or an `End Site` (a joint with no channels and no children).
#[derive(Clone, Debug, PartialEq)]
pub struct Joint {
    /// The name; an end site is named after its parent with `_end` added.
    pub name: String,
    /// The parent's index in [`Bvh::joints`] (always smaller), `None` for the root.
    pub parent: Option<usize>,
    /// The joint's place in its parent's frame in the rest pose.
    pub offset: Vec3,
    /// The joint's channels, in file order.
    pub channels: Vec<Channel>,
    /// Index of the joint's first channel in a frame's values.
    pub first_channel: usize,
    /// Whether this is an `End Site`.
    pub end_site: bool,
}

/// A parsed BVH file: the hierarchy, parents first, and the frames of channel values.
#[derive(Clone, Debug, PartialEq)]
pub struct Bvh {
    pub(super) joints: Vec<Joint>,
    pub(super) channels: usize,
    pub(super) frame_time: f32,
    /// The 1-based line of `Frame Time:`, which a refused resampling names.
    pub(super) frame_time_line: usize,
    /// `frames * channels` values, frame after frame.
    pub(super) values: Vec<f32>,
}

/// Why a BVH file could not be read: the 1-based line, and the problem there.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("line {line}: {problem}")]
pub struct BvhError {
    /// The 1-based line of the fault.
    pub line: usize,
    /// What is wrong.
    pub problem: BvhProblem,
}

/// The problems the BVH parser finds.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum BvhProblem {
    /// Something else stands where a keyword or value was expected.
    #[error("expected {expected}, found {found}")]
    Expected {
        /// What the grammar allows here.
        expected: &'static str,
        /// What the file has (`end of file` at the end).
        found: String,
    },
    /// A number that does not parse or is not finite.
    #[error("{what} must be a finite number, found \"{found}\"")]
    BadNumber {
        /// The field.
        what: &'static str,
        /// The text.
        found: String,
    },
    /// A channel name other than `[XYZ]position` or `[XYZ]rotation`.
    #[error(
        "unknown channel \"{0}\" (expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation)"
    )]
    UnknownChannel(String),
    /// A joint gives `OFFSET` or `CHANNELS` twice.
    #[error("{0} given twice for one joint")]
    Twice(&'static str),
    /// A frame line with the wrong number of values.
    #[error("frame {frame} has {found} values, expected {expected} (one per channel)")]
    FrameLength {
        /// The 0-based frame.
        frame: usize,
        /// Values on the line.
        found: usize,
        /// Channels in the hierarchy.
        expected: usize,
    },
    /// Fewer or more frame lines than `Frames:` says.
    #[error("the file has {found} frame lines, but Frames: says {expected}")]
    FrameCount {
        /// What `Frames:` says.
        expected: usize,
        /// Lines found.
        found: usize,
    },
    /// `Frame Time:` is not above zero.
    #[error("Frame Time must be above 0 seconds, found {0}")]
    FrameTime(f32),
    /// Two joints share a name.
    #[error("duplicate joint name \"{0}\"")]
    DuplicateName(String),
    /// More joints or frames than this reader takes.
    #[error("{what} is above the limit of {max}")]
    TooMany {
        /// `joints` or `frames`.
        what: &'static str,
        /// The limit.
        max: usize,
    },
}

impl BvhError {
    pub(super) fn new(line: usize, problem: BvhProblem) -> BvhError {
        BvhError { line, problem }
    }
}

/// The world position and rotation of one joint on one frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointPose {
    /// Where the joint is.
    pub position: Vec3,
    /// The joint's frame: its children's offsets are turned by this.
    pub rotation: Quat,
}

impl Bvh {
    /// The joints and end sites, parents first.
    #[must_use]
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// Looks a joint up by name.
    #[must_use]
    pub fn joint(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }

    /// Channels per frame.
    #[must_use]
    pub fn channel_count(&self) -> usize {
        self.channels
    }

    /// Frames in the capture.
    #[must_use]
    pub fn frames(&self) -> usize {
        self.values.len().checked_div(self.channels).unwrap_or(0)
    }

    /// Seconds from one frame to the next.
    #[must_use]
    pub fn frame_time(&self) -> f32 {
        self.frame_time
    }

    /// The channel values of one frame.
    ///
    /// # Panics
    /// If `frame >= self.frames()`.
    #[must_use]
    pub fn frame(&self, frame: usize) -> &[f32] {
        &self.values[frame * self.channels..(frame + 1) * self.channels]
    }

    /// The 1-based line of the file's `Frame Time:`.
    #[must_use]
    pub fn frame_time_line(&self) -> usize {
        self.frame_time_line
    }

    /// Seconds from the first frame to the last.
    #[must_use]
    pub fn duration(&self) -> f32 {
        self.frames().saturating_sub(1) as f32 * self.frame_time
    }

    /// A joint's local translation and rotation on one frame: its offset plus its position
    /// channels, and its rotation channels composed in the order the file lists them.
    fn local(&self, joint: &Joint, values: &[f32]) -> (Vec3, Quat) {
        let (mut t, mut r) = (joint.offset, Quat::IDENTITY);
        for (i, c) in joint.channels.iter().enumerate() {
            let v = values[joint.first_channel + i];
            match c {
                Channel::Xposition => t.x += v,
                Channel::Yposition => t.y += v,
                Channel::Zposition => t.z += v,
                Channel::Xrotation => r *= Quat::from_rotation_x(v.to_radians()),
                Channel::Yrotation => r *= Quat::from_rotation_y(v.to_radians()),
                Channel::Zrotation => r *= Quat::from_rotation_z(v.to_radians()),
            }
        }
        (t, r)
    }

    /// Forward kinematics at `time` seconds from the first frame, into `out` (one entry per
    /// joint): between two frames, translations are blended linearly and rotations by slerp.
    /// Times outside the capture hold its ends.
    pub fn poses_at(&self, time: f32, out: &mut Vec<JointPose>) {
        out.clear();
        let n = self.frames();
        if n == 0 {
            return;
        }
        let f = (time / self.frame_time).clamp(0.0, (n - 1) as f32);
        let a = (f.floor() as usize).min(n - 1);
        let b = (a + 1).min(n - 1);
        let s = f - a as f32;
        let (va, vb) = (self.frame(a), self.frame(b));
        for joint in &self.joints {
            let (ta, ra) = self.local(joint, va);
            let (t, r) = if s > 0.0 && a != b {
                let (tb, rb) = self.local(joint, vb);
                (ta.lerp(tb, s), ra.slerp(rb, s))
            } else {
                (ta, ra)
            };
            let pose = match joint.parent {
                None => JointPose {
                    position: t,
                    rotation: r,
                },
                Some(p) => {
                    let parent = out[p];
                    JointPose {
                        position: parent.position + parent.rotation * t,
                        rotation: parent.rotation * r,
                    }
                }
            };
            out.push(pose);
        }
    }

    /// The world position of every joint at `time` seconds, into `out`; see [`Bvh::poses_at`].
    pub fn positions_at(&self, time: f32, out: &mut Vec<Vec3>) {
        let mut poses = Vec::with_capacity(self.joints.len());
        self.poses_at(time, &mut poses);
        out.clear();
        out.extend(poses.iter().map(|p| p.position));
    }
}

impl fmt::Display for Channel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Channel::Xposition => "Xposition",
            Channel::Yposition => "Yposition",
            Channel::Zposition => "Zposition",
            Channel::Xrotation => "Xrotation",
            Channel::Yrotation => "Yrotation",
            Channel::Zrotation => "Zrotation",
        })
    }
}
