//! A Spine skeleton as read: its bones' setup pose, the slots that hang art on them, the
//! constraints it declares, and every animation's bone timelines.

use super::timeline::Channel;

/// How a bone takes its parent's transform (the bone's `inherit`, `transform` before 4.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Inherit {
    /// Translation, rotation, scale, shear and reflection: the parent's whole transform.
    #[default]
    Normal,
    /// Only where the bone starts: its rotation and scale are its own.
    OnlyTranslation,
    /// Not the parent's rotation (nor its reflection).
    NoRotationOrReflection,
    /// Not the parent's scale.
    NoScale,
    /// Not the parent's scale, nor its reflection.
    NoScaleOrReflection,
}

impl Inherit {
    /// The word Spine writes.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Inherit::Normal => "normal",
            Inherit::OnlyTranslation => "onlyTranslation",
            Inherit::NoRotationOrReflection => "noRotationOrReflection",
            Inherit::NoScale => "noScale",
            Inherit::NoScaleOrReflection => "noScaleOrReflection",
        }
    }

    /// The mode a word names.
    #[must_use]
    pub fn from_name(word: &str) -> Option<Inherit> {
        [
            Inherit::Normal,
            Inherit::OnlyTranslation,
            Inherit::NoRotationOrReflection,
            Inherit::NoScale,
            Inherit::NoScaleOrReflection,
        ]
        .into_iter()
        .find(|i| i.name() == word)
    }
}

/// A bone's local transform: where it starts in its parent's axes, and its own rotation,
/// scale and shear (degrees).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Local {
    /// Start, along the parent's x.
    pub x: f64,
    /// Start, along the parent's y.
    pub y: f64,
    /// Degrees, counter-clockwise.
    pub rotation: f64,
    /// Scale along the bone's x.
    pub scale_x: f64,
    /// Scale along the bone's y.
    pub scale_y: f64,
    /// Degrees the x axis turns by.
    pub shear_x: f64,
    /// Degrees the y axis turns by.
    pub shear_y: f64,
}

/// One bone of the setup pose.
#[derive(Clone, Debug, PartialEq)]
pub struct SpineBone {
    /// Its unique name.
    pub name: String,
    /// Its parent's index (always smaller); `None` for the root.
    pub parent: Option<usize>,
    /// Its length (0 for a bone that is only a handle).
    pub length: f64,
    /// Its setup transform.
    pub setup: Local,
    /// How it takes its parent's transform in the setup pose.
    pub inherit: Inherit,
}

/// A slot: art hung on a bone, drawn in the slots' order.
#[derive(Clone, Debug, PartialEq)]
pub struct SpineSlot {
    /// Its name.
    pub name: String,
    /// The bone it hangs on.
    pub bone: usize,
}

/// What a constraint does to the pose.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConstraintKind {
    /// Inverse kinematics (`ik`).
    Ik,
    /// A transform constraint (`transform`).
    Transform,
    /// A path constraint (`path`).
    Path,
    /// Physics (`physics`).
    Physics,
}

impl ConstraintKind {
    /// The section of the file that lists them.
    #[must_use]
    pub fn section(self) -> &'static str {
        match self {
            ConstraintKind::Ik => "ik",
            ConstraintKind::Transform => "transform",
            ConstraintKind::Path => "path",
            ConstraintKind::Physics => "physics",
        }
    }

    /// What to call one, in a sentence.
    #[must_use]
    pub fn noun(self) -> &'static str {
        match self {
            ConstraintKind::Ik => "an IK constraint",
            ConstraintKind::Transform => "a transform constraint",
            ConstraintKind::Path => "a path constraint",
            ConstraintKind::Physics => "a physics constraint",
        }
    }
}

/// A constraint the skeleton declares.
#[derive(Clone, Debug, PartialEq)]
pub struct Constraint {
    /// What it does.
    pub kind: ConstraintKind,
    /// Its name.
    pub name: String,
    /// Where it is in the file (`ik[0]`).
    pub place: String,
}

/// The channels a bone's timelines key, in [`BoneTimelines::channels`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ChannelKind {
    /// Degrees added to the setup rotation.
    Rotate,
    /// Added to the setup x.
    TranslateX,
    /// Added to the setup y.
    TranslateY,
    /// A factor on the setup scale x.
    ScaleX,
    /// A factor on the setup scale y.
    ScaleY,
    /// Degrees added to the setup shear x.
    ShearX,
    /// Degrees added to the setup shear y.
    ShearY,
}

/// Every channel, in the order [`BoneTimelines::channels`] holds them.
pub const CHANNELS: [ChannelKind; 7] = [
    ChannelKind::Rotate,
    ChannelKind::TranslateX,
    ChannelKind::TranslateY,
    ChannelKind::ScaleX,
    ChannelKind::ScaleY,
    ChannelKind::ShearX,
    ChannelKind::ShearY,
];

/// The timelines of one bone in one animation.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct BoneTimelines {
    /// One channel per [`ChannelKind`], in [`CHANNELS`] order; `None` where nothing is keyed.
    pub channels: [Option<Channel>; 7],
    /// Keys of the inherit mode (Spine 4.2's `inherit` timeline): from each key's time on.
    pub inherit: Vec<(f64, Inherit)>,
}

/// One animation.
#[derive(Clone, Debug, PartialEq)]
pub struct SpineAnimation {
    /// Its name.
    pub name: String,
    /// Its length in seconds: the time of its last key of any kind.
    pub duration: f64,
    /// The bones it moves (a bone index and its timelines), in bone order.
    pub bones: Vec<(usize, BoneTimelines)>,
    /// The constraint timelines it keys, by place (`animations.aim.ik.aim`).
    pub constraint_timelines: Vec<String>,
}

/// A Spine skeleton, read.
#[derive(Clone, Debug, PartialEq)]
pub struct SpineSkeleton {
    /// The Spine version that wrote it (`skeleton.spine`).
    pub version: String,
    /// The dopesheet's frame rate, if the file gives it (`skeleton.fps`, nonessential).
    pub fps: Option<f64>,
    /// Bones, parents first.
    pub bones: Vec<SpineBone>,
    /// Slots, in drawing order.
    pub slots: Vec<SpineSlot>,
    /// Every constraint it declares.
    pub constraints: Vec<Constraint>,
    /// The animations, in file order.
    pub animations: Vec<SpineAnimation>,
}

impl SpineSkeleton {
    /// The index of the bone named `name`.
    #[must_use]
    pub fn bone_index(&self, name: &str) -> Option<usize> {
        self.bones.iter().position(|b| b.name == name)
    }
}
