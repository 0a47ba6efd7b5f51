//! The validated rig: bones in parents-first order with names resolved to indices, bend
//! settings per bendable bone, strokes, and clips. Built once by [`Rig::from_json`] (see
//! [`crate::load`]); every other part of the crate reads only this.

use glam::Vec2;

use crate::bend::Curve;
use crate::smoothing::Smoothing;

pub mod path;
pub mod ranges;

/// Index of a bone in [`Rig::bones`]; parents always have smaller indices than their children.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct BoneId(pub(crate) u16);

impl BoneId {
    /// The index into [`Rig::bones`].
    #[must_use]
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// Index of a clip in [`Rig::clips`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct ClipId(pub(crate) u16);

impl ClipId {
    /// The index into [`Rig::clips`].
    #[must_use]
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// Which way y points in the rig's axes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum YAxis {
    /// y up: positive rotations turn counter-clockwise on screen.
    #[default]
    Up,
    /// y down (screen axes): positive rotations turn clockwise on screen.
    Down,
}

/// Where bone motion is measured. Its words, `world` and `root`, are the rig file's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum MotionSpace {
    /// World space (the paper's choice): a travelling walk bends from its travel.
    #[default]
    World,
    /// The root bone's translation subtracted: the same walk as on a treadmill.
    Root,
}

// The words of the rig file's `motion_space`.
crate::words::words!(MotionSpace, "motion space", { World => "world", Root => "root" });

/// The global bend settings of a rig. Angles in radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GlobalBend {
    /// Largest bend (central angle). Default 40 degrees.
    pub b_max: f32,
    /// Full-bend speed in rig units per second. Default 300.
    pub v_max: f32,
    /// Child threshold. Default 30 degrees.
    pub alpha: f32,
    /// Smoothing over frames. Default: the paper's rule.
    pub smoothing: Smoothing,
    /// Where motion is measured. Default: world.
    pub motion_space: MotionSpace,
    /// How close to its limit a hinge counts as hyperextended. Default 1 degree.
    pub hinge_tolerance: f32,
    /// The interpolation curve. Default: the paper's.
    pub curve: Curve,
}

/// One bone of the setup pose.
#[derive(Clone, Debug, PartialEq)]
pub struct Bone {
    pub(crate) name: String,
    pub(crate) parent: Option<BoneId>,
    pub(crate) offset: Vec2,
    pub(crate) rotation: f32,
    pub(crate) length: f32,
    pub(crate) bend: Option<BoneBend>,
    pub(crate) hose: Option<Hose>,
    pub(crate) children: Vec<BoneId>,
}

impl Bone {
    /// The bone's name.
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The parent, if any; it has a smaller index.
    #[must_use]
    pub fn parent(&self) -> Option<BoneId> {
        self.parent
    }
    /// The start's offset in the parent's frame (x along the parent's axis).
    #[must_use]
    pub fn offset(&self) -> Vec2 {
        self.offset
    }
    /// Setup rotation relative to the parent, radians.
    #[must_use]
    pub fn rotation(&self) -> f32 {
        self.rotation
    }
    /// Setup length, greater than zero.
    #[must_use]
    pub fn length(&self) -> f32 {
        self.length
    }
    /// The bend settings, for a bendable bone.
    #[must_use]
    pub fn bend(&self) -> Option<&BoneBend> {
        self.bend.as_ref()
    }
    /// The bones whose parent this is.
    #[must_use]
    pub fn children(&self) -> &[BoneId] {
        &self.children
    }
    /// The rubber-hose settings of the two-bone chain this bone starts (its bend's child is
    /// the chain's second bone), if the chain is drawn as a hose.
    #[must_use]
    pub fn hose(&self) -> Option<&Hose> {
        self.hose.as_ref()
    }
}

/// What a hose does when its joints are farther apart than its length.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Overshoot {
    /// The hose gets longer and thinner, keeping its area.
    #[default]
    Stretch,
    /// The hose stays straight at its length; the art at its end follows its end.
    Clamp,
}

// The words of a hose's `overshoot` and of `--hose-overshoot`.
crate::words::words!(Overshoot, "overshoot", { Stretch => "stretch", Clamp => "clamp" });

/// The shape settings of a rubber-hose chain (see [`crate::hose`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HoseSettings {
    /// The hose's length; `None`: the sum of its bones' setup lengths.
    pub length: Option<f32>,
    /// 0: the bones' straight segments with a round joint; 1: one arc.
    pub roundness: f32,
    /// 1: the hose snaps straight as two-bone IK does; lower eases the last part of the
    /// straightening.
    pub realism: f32,
    /// What the hose does past its length.
    pub overshoot: Overshoot,
}

impl Default for HoseSettings {
    fn default() -> Self {
        HoseSettings {
            length: None,
            roundness: 1.0,
            realism: 1.0,
            overshoot: Overshoot::Stretch,
        }
    }
}

/// Which side a hose bends to.
#[derive(Clone, Debug, PartialEq, Default)]
pub enum Flop {
    /// The side of the skeleton's middle joint, on every frame.
    #[default]
    Hinge,
    /// The side of the skeleton's middle joint, turned through straight over
    /// [`Hose::flop_frames`] when it changes, instead of snapping.
    Auto,
    /// Keyed (on the clip's frames): a multiplier on the middle joint's side, 1 as the
    /// skeleton bends, -1 flopped to the other side, values between passing through straight.
    Keyed(Timeline<f32>),
}

/// A two-bone chain drawn as a rubber hose.
#[derive(Clone, Debug, PartialEq)]
pub struct Hose {
    /// Its shape.
    pub settings: HoseSettings,
    /// Its bend side.
    pub flop: Flop,
    /// Frames an automatic flop takes from one side to the other.
    pub flop_frames: f32,
}

impl Default for Hose {
    fn default() -> Self {
        Hose {
            settings: HoseSettings::default(),
            flop: Flop::Hinge,
            flop_frames: 4.0,
        }
    }
}

/// The bend settings of one bendable bone, with the globals already applied. Radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoneBend {
    /// `+1.0` or `-1.0`: the front normal is `front * perp(axis)`.
    pub front: f32,
    /// The child whose end is `j3`.
    pub child: Option<BoneId>,
    /// `+1.0` favours concave, `-1.0` convex.
    pub child_bias: f32,
    /// Child threshold.
    pub alpha: f32,
    /// Largest bend.
    pub b_max: f32,
    /// Full-bend speed.
    pub v_max: f32,
    /// Largest interior angle of the hinge at this bone's start, if it can hyperextend.
    pub hinge_limit: Option<f32>,
}

/// What a stroke draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StrokeKind {
    /// A tapered tube along an open centreline.
    Limb,
    /// A filled closed shape with an ink outline.
    Shape,
    /// An ink line of constant width.
    Line,
}

/// An sRGB colour with straight alpha.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rgba {
    /// Red.
    pub r: u8,
    /// Green.
    pub g: u8,
    /// Blue.
    pub b: u8,
    /// Alpha (255 opaque).
    pub a: u8,
}

impl Rgba {
    /// Parses `#rrggbb` or `#rrggbbaa`.
    #[must_use]
    pub fn parse(s: &str) -> Option<Rgba> {
        let hex = s.strip_prefix('#')?;
        if !(hex.len() == 6 || hex.len() == 8) || !hex.bytes().all(|b| b.is_ascii_hexdigit()) {
            return None;
        }
        let byte = |i: usize| u8::from_str_radix(&hex[i..i + 2], 16).ok();
        Some(Rgba {
            r: byte(0)?,
            g: byte(2)?,
            b: byte(4)?,
            a: if hex.len() == 8 { byte(6)? } else { 255 },
        })
    }

    /// `#rrggbb`, or `#rrggbbaa` when not opaque.
    #[must_use]
    pub fn to_hex(self) -> String {
        if self.a == 255 {
            format!("#{:02x}{:02x}{:02x}", self.r, self.g, self.b)
        } else {
            format!("#{:02x}{:02x}{:02x}{:02x}", self.r, self.g, self.b, self.a)
        }
    }
}

/// A piece of art attached to a bone or a chain of bones.
#[derive(Clone, Debug, PartialEq)]
pub struct Stroke {
    pub(crate) name: String,
    pub(crate) bones: Vec<BoneId>,
    pub(crate) kind: StrokeKind,
    pub(crate) path: String,
    pub(crate) width: [f32; 2],
    pub(crate) fill: Option<Rgba>,
    pub(crate) ink: Option<Rgba>,
    pub(crate) ink_width: f32,
    pub(crate) order: i32,
    /// The path data, read.
    pub(crate) parsed: path::StrokePath,
}

impl Stroke {
    /// The stroke's name.
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The bone, or the chain from parent to child.
    #[must_use]
    pub fn bones(&self) -> &[BoneId] {
        &self.bones
    }
    /// What it draws.
    #[must_use]
    pub fn kind(&self) -> StrokeKind {
        self.kind
    }
    /// SVG path data in the bone's (or chain's) local frame.
    #[must_use]
    pub fn path_data(&self) -> &str {
        &self.path
    }
    /// The path data, read into absolute segments.
    #[must_use]
    pub fn path(&self) -> &path::StrokePath {
        &self.parsed
    }
    /// Limb width at the start and the end of the centreline.
    #[must_use]
    pub fn width(&self) -> [f32; 2] {
        self.width
    }
    /// Fill colour.
    #[must_use]
    pub fn fill(&self) -> Option<Rgba> {
        self.fill
    }
    /// Ink colour.
    #[must_use]
    pub fn ink(&self) -> Option<Rgba> {
        self.ink
    }
    /// Ink width in rig units.
    #[must_use]
    pub fn ink_width(&self) -> f32 {
        self.ink_width
    }
    /// Draw order, lower first.
    #[must_use]
    pub fn order(&self) -> i32 {
        self.order
    }
}

/// How a key's value moves to the next key's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Interpolation {
    /// A straight line.
    Linear,
    /// Hold until the next key.
    Stepped,
    /// A cubic Bezier `(0,0) (cx1,cy1) (cx2,cy2) (1,1)` on normalized time and value.
    Bezier([f32; 4]),
}

/// One key of a timeline.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Key<T> {
    /// The frame, within the clip.
    pub frame: f32,
    /// The value.
    pub value: T,
    /// How to go on to the next key.
    pub interpolation: Interpolation,
}

/// Keys in increasing frame order, at most one per frame. Empty means "no timeline".
pub type Timeline<T> = Vec<Key<T>>;

/// The animation of one bone in one clip.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct BoneTimelines {
    /// Radians added to the setup rotation.
    pub rotate: Timeline<f32>,
    /// Added to the setup offset.
    pub translate: Timeline<Vec2>,
    /// Factor on the bone's length.
    pub stretch: Timeline<f32>,
}

/// Keyed manual control of one bone's bend: `replace`, then `scale`, then `add` (radians).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct BendOverride {
    /// Added to the bend.
    pub add: Timeline<f32>,
    /// Factor on the bend.
    pub scale: Timeline<f32>,
    /// Replaces the bend between its first and last key.
    pub replace: Timeline<f32>,
}

impl BendOverride {
    /// Whether the override changes nothing.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.add.is_empty() && self.scale.is_empty() && self.replace.is_empty()
    }
}

/// One animation.
#[derive(Clone, Debug, PartialEq)]
pub struct Clip {
    pub(crate) name: String,
    pub(crate) frames: u32,
    pub(crate) looping: bool,
    /// The timelines of the bones the clip animates, sorted by bone; the others have none.
    /// (Sparse, so that many clips of a large rig cost what their keys cost.)
    pub(crate) timelines: Vec<(BoneId, BoneTimelines)>,
    /// The overrides of the bones that have one, sorted by bone.
    pub(crate) overrides: Vec<(BoneId, BendOverride)>,
}

/// The timelines of a bone a clip does not animate.
static NO_TIMELINES: BoneTimelines = BoneTimelines {
    rotate: Vec::new(),
    translate: Vec::new(),
    stretch: Vec::new(),
};

/// The override of a bone that has none.
static NO_OVERRIDE: BendOverride = BendOverride {
    add: Vec::new(),
    scale: Vec::new(),
    replace: Vec::new(),
};

impl Clip {
    /// The clip's name.
    #[must_use]
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Length in frames; frames `0..frames` are the clip's own.
    #[must_use]
    pub fn frames(&self) -> u32 {
        self.frames
    }
    /// Whether frame `frames` is the next cycle's frame 0.
    #[must_use]
    pub fn looping(&self) -> bool {
        self.looping
    }
    /// The timelines of one bone.
    #[must_use]
    pub fn timelines(&self, bone: BoneId) -> &BoneTimelines {
        match self.timelines.binary_search_by_key(&bone, |(b, _)| *b) {
            Ok(i) => &self.timelines[i].1,
            Err(_) => &NO_TIMELINES,
        }
    }
    /// The bones the clip animates with their timelines, in bone order.
    #[must_use]
    pub fn animated(&self) -> &[(BoneId, BoneTimelines)] {
        &self.timelines
    }
    /// The bend override of one bone.
    #[must_use]
    pub fn bend_override(&self, bone: BoneId) -> &BendOverride {
        match self.overrides.binary_search_by_key(&bone, |(b, _)| *b) {
            Ok(i) => &self.overrides[i].1,
            Err(_) => &NO_OVERRIDE,
        }
    }
}

/// Where a renderer puts the ground and what casts contact shadows: the file's `stage`.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Stage {
    pub(crate) ground: Option<f32>,
    pub(crate) shadows: Option<Vec<BoneId>>,
}

impl Stage {
    /// The y of the ground line in world axes; `None`: the renderer finds the lowest point.
    #[must_use]
    pub fn ground(&self) -> Option<f32> {
        self.ground
    }
    /// The bones that cast contact shadows; `None`: the renderer chooses (the bones without
    /// children that reach the ground).
    #[must_use]
    pub fn shadows(&self) -> Option<&[BoneId]> {
        self.shadows.as_deref()
    }
}

/// A validated rig.
#[derive(Clone, Debug, PartialEq)]
pub struct Rig {
    pub(crate) name: Option<String>,
    pub(crate) fps: f32,
    pub(crate) y_axis: YAxis,
    pub(crate) bend: GlobalBend,
    pub(crate) bones: Vec<Bone>,
    pub(crate) strokes: Vec<Stroke>,
    pub(crate) clips: Vec<Clip>,
    pub(crate) stage: Stage,
}

impl Rig {
    /// The character's name, if the file gives one.
    #[must_use]
    pub fn name(&self) -> Option<&str> {
        self.name.as_deref()
    }
    /// Where a renderer puts the ground and what casts shadows.
    #[must_use]
    pub fn stage(&self) -> &Stage {
        &self.stage
    }
    /// Frames per second of every clip.
    #[must_use]
    pub fn fps(&self) -> f32 {
        self.fps
    }
    /// The rig's y-axis direction.
    #[must_use]
    pub fn y_axis(&self) -> YAxis {
        self.y_axis
    }
    /// The global bend settings.
    #[must_use]
    pub fn global_bend(&self) -> &GlobalBend {
        &self.bend
    }
    /// Bones, parents first.
    #[must_use]
    pub fn bones(&self) -> &[Bone] {
        &self.bones
    }
    /// One bone.
    #[must_use]
    pub fn bone(&self, id: BoneId) -> &Bone {
        &self.bones[id.index()]
    }
    /// Looks a bone up by name.
    #[must_use]
    pub fn bone_id(&self, name: &str) -> Option<BoneId> {
        self.bones
            .iter()
            .position(|b| b.name == name)
            .map(|i| BoneId(i as u16))
    }
    /// All bone ids, parents first.
    pub fn bone_ids(&self) -> impl Iterator<Item = BoneId> + '_ {
        (0..self.bones.len()).map(|i| BoneId(i as u16))
    }
    /// The bones that bend, parents first.
    pub fn bendable_bones(&self) -> impl Iterator<Item = BoneId> + '_ {
        self.bone_ids().filter(|&b| self.bone(b).bend.is_some())
    }
    /// Strokes in file order (see [`Stroke::order`] for drawing).
    #[must_use]
    pub fn strokes(&self) -> &[Stroke] {
        &self.strokes
    }
    /// Clips in file order; the first is the default.
    #[must_use]
    pub fn clips(&self) -> &[Clip] {
        &self.clips
    }
    /// One clip.
    #[must_use]
    pub fn clip(&self, id: ClipId) -> &Clip {
        &self.clips[id.index()]
    }
    /// Looks a clip up by name.
    #[must_use]
    pub fn clip_id(&self, name: &str) -> Option<ClipId> {
        self.clips
            .iter()
            .position(|c| c.name == name)
            .map(|i| ClipId(i as u16))
    }
    /// The first clip, if the rig has any.
    #[must_use]
    pub fn default_clip(&self) -> Option<ClipId> {
        (!self.clips.is_empty()).then_some(ClipId(0))
    }
    /// The stroke indices in drawing order (by `order`, ties in file order).
    #[must_use]
    pub fn draw_order(&self) -> Vec<usize> {
        let mut idx: Vec<usize> = (0..self.strokes.len()).collect();
        idx.sort_by_key(|&i| self.strokes[i].order);
        idx
    }
}
