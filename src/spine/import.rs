//! A Spine skeleton written as a `toonbend/1` rig: one bone per Spine bone with the setup
//! pose's joints, one clip per animation whose per-frame keys put every joint where Spine's
//! world transforms put it, the limbs found by name (or given by hand) with the humanoid bend
//! settings, and tapered tube art so that it renders at once.
//!
//! Each toonbend bone runs from the Spine bone's start along its world x axis for its length
//! times its scale along that axis; per frame, its rotation is its x axis's turn from its
//! parent's, its start is keyed as a translation in its parent's frame, and a change of scale
//! along the bone is a stretch. Shear, non-uniform scale and the inherit modes change only
//! where joints go, which the keys carry exactly (on every frame written).

use glam::Vec2;

use super::error::SpineError;
use super::pose::{At, World, pose_into};
use super::skeleton::{ConstraintKind, SpineAnimation, SpineSkeleton};
use crate::format::{BoneTimelinesFile, RigFile};
use crate::import::{
    BoneLook, ClipKeys, Layer, LimbSpec, Limbs, RigDraft, Role, Side, Skeleton, SkeletonBone, file_text,
    front_toward, linear_key, sides, tube_art,
};

/// What to do with the constraints a skeleton declares.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Constraints {
    /// Refuse the skeleton, naming them (the default): they change the pose, and toonbend
    /// does not pose them.
    #[default]
    Refuse,
    /// Import the bones' own motion without them.
    Ignore,
}

/// Choices for [`import`].
#[derive(Clone, Debug, PartialEq, Default)]
pub struct SpineImportOptions {
    /// The animations to import, in this order (empty: every one, in file order).
    pub animations: Vec<String>,
    /// Frames per second of the clips written: the animations are sampled at it. `None`: the
    /// file's `fps`, else 30 (Spine's own default).
    pub fps: Option<f32>,
    /// The limbs given by hand (empty: found by the bones' names).
    pub limbs: Vec<LimbSpec>,
    /// What to do with constraints.
    pub constraints: Constraints,
    /// The character's name in the rig.
    pub name: Option<String>,
}

/// What the import found and chose.
#[derive(Clone, Debug, PartialEq)]
pub struct SpineImportReport {
    /// Frames per second of the clips written.
    pub fps: f32,
    /// Each clip: its name, its frames, and whether it loops.
    pub clips: Vec<(String, u32, bool)>,
    /// The figure's height in rig units (in the setup pose), which sizes the art and
    /// `v_max` (one height per second).
    pub height: f32,
    /// The limbs: their side (if the names give it), part, and bone.
    pub limbs: Vec<(Option<Side>, crate::import::Limb, String)>,
    /// The constraints left out (with [`Constraints::Ignore`]), by place and name.
    pub ignored_constraints: Vec<String>,
}

/// An imported skeleton: the rig file and what the import found.
#[derive(Debug)]
pub struct SpineImported {
    /// The rig, ready to write.
    pub file: RigFile,
    /// What was found and chosen.
    pub report: SpineImportReport,
}

impl SpineImported {
    /// The rig as pretty-printed `toonbend/1` JSON.
    #[must_use]
    pub fn to_json(&self) -> String {
        file_text(&self.file)
    }
}

/// Spine's dopesheet rate when a file gives none.
pub const DEFAULT_FPS: f32 = 30.0;

/// The least stretch written (a stretch must be above 0): a bone scaled to nothing.
const MIN_STRETCH: f64 = 1e-3;

/// Two poses this close (degrees, rig units, stretch) are the same: a clip whose last pose is
/// its first loops.
const SAME_POSE: f64 = 1e-4;

/// Builds a `toonbend/1` rig of `skeleton`; see the module docs.
///
/// # Errors
/// A [`SpineError`] for a constraint (unless ignored), an animation asked for that the file
/// does not have, a frame rate out of range, a limb given by hand that is not one, or an
/// inherit mode that cannot be posed exactly.
pub fn import(skeleton: &SpineSkeleton, options: &SpineImportOptions) -> Result<SpineImported, SpineError> {
    let fps = options
        .fps
        .unwrap_or(skeleton.fps.map_or(DEFAULT_FPS, |f| f as f32));
    if !(fps.is_finite() && fps > 0.0 && fps <= 1000.0) {
        return Err(SpineError::at(
            "--fps",
            format!("must be above 0 and at most 1000, found {fps}"),
        ));
    }
    let mut ignored_constraints = Vec::new();
    if let Some(c) = skeleton.constraints.first() {
        match options.constraints {
            Constraints::Refuse => {
                let names: Vec<String> = skeleton
                    .constraints
                    .iter()
                    .map(|c| format!("\"{}\" ({})", c.name, c.kind.section()))
                    .collect();
                let what = match c.kind {
                    ConstraintKind::Ik => "bends a chain to reach a target",
                    ConstraintKind::Transform => "copies another bone's transform",
                    ConstraintKind::Path => "moves bones along a path",
                    ConstraintKind::Physics => "moves bones by a simulation",
                };
                return Err(SpineError::at(
                    c.place.clone(),
                    format!(
                        "\"{}\" is {}: it {what}, which toonbend does not pose (constraints here: {}); \
                         --ignore-constraints imports the bones' own keyed motion without them",
                        c.name,
                        c.kind.noun(),
                        names.join(", ")
                    ),
                ));
            }
            Constraints::Ignore => {
                ignored_constraints = skeleton
                    .constraints
                    .iter()
                    .map(|c| format!("{} \"{}\"", c.place, c.name))
                    .collect();
            }
        }
    }
    let animations = chosen(skeleton, &options.animations)?;

    let mut setup = Vec::new();
    pose_into(skeleton, None, &mut setup)?;
    let bones = &skeleton.bones;
    let height = figure_height(skeleton, &setup);
    let min_length = 1e-3 * f64::from(height.max(1.0));
    // The setup pose in the rig's terms.
    let joints0 = Joints::of(skeleton, &setup);
    let mut rig_skeleton = Skeleton::default();
    for (k, b) in bones.iter().enumerate() {
        let (offset, rotation) = joints0.local(skeleton, k, None);
        rig_skeleton.push(SkeletonBone {
            name: b.name.clone(),
            reads_as: None,
            parent: b.parent,
            offset: offset.as_vec2(),
            rotation: rotation.to_degrees() as f32,
            length: (b.length * joints0.scale[k]).max(min_length) as f32,
        });
    }

    // Every clip, sampled frame by frame; the mean direction of each bone over all of them
    // turns the limbs' fronts forward.
    let mut clips = Vec::new();
    let mut report_clips = Vec::new();
    let mut mean_axis = vec![glam::DVec2::ZERO; bones.len()];
    let mut world = Vec::new();
    for anim in &animations {
        let frames = ((anim.duration * f64::from(fps)) - 1e-6).ceil().max(1.0) as u32;
        let mut per_frame: Vec<Joints> = Vec::with_capacity(frames as usize + 1);
        for i in 0..=frames {
            let time = (f64::from(i) / f64::from(fps)).min(anim.duration);
            pose_into(
                skeleton,
                Some(At {
                    animation: anim,
                    time,
                }),
                &mut world,
            )?;
            let j = Joints::of(skeleton, &world);
            for (m, a) in mean_axis.iter_mut().zip(&j.angle) {
                *m += glam::DVec2::from_angle(*a);
            }
            per_frame.push(j);
        }
        let keys = clip_keys(skeleton, &joints0, &per_frame);
        let looping = loops(&keys);
        report_clips.push((anim.name.clone(), frames, looping));
        clips.push(ClipKeys {
            name: anim.name.clone(),
            frames,
            looping,
            bones: keys
                .into_iter()
                .enumerate()
                .filter(|(_, t)| !is_empty(t))
                .collect(),
        });
    }
    if animations.is_empty() {
        mean_axis = joints0
            .angle
            .iter()
            .map(|a| glam::DVec2::from_angle(*a))
            .collect();
    }

    let limbs = if options.limbs.is_empty() {
        Limbs::by_name(&rig_skeleton)
    } else {
        Limbs::given(&rig_skeleton, &options.limbs).map_err(|e| SpineError::at("--limb", e.to_string()))?
    };
    let mut bends = Vec::new();
    for pair in limbs.pairs() {
        for (_, k) in pair.bones() {
            let front = front_toward(mean_axis[k].as_vec2(), 1.0);
            bends.push((k, pair.bend(&rig_skeleton, k, front)));
        }
    }
    let far = far_side(skeleton, &rig_skeleton);
    let looks: Vec<BoneLook> = Role::all(&rig_skeleton, &limbs)
        .into_iter()
        .map(|(role, side)| BoneLook {
            role,
            layer: Layer::of(side, far),
            toward: None,
        })
        .collect();
    let strokes = tube_art(&rig_skeleton, &looks, height);
    let report = SpineImportReport {
        fps,
        clips: report_clips,
        height,
        limbs: limbs
            .bones()
            .map(|(side, limb, k)| (side, limb, rig_skeleton.bones()[k].name.clone()))
            .collect(),
        ignored_constraints,
    };
    let draft = RigDraft {
        name: options.name.clone(),
        fps,
        skeleton: rig_skeleton,
        bends,
        v_max: height.max(1e-3),
        strokes,
        clips,
        ground: None,
    };
    Ok(SpineImported {
        file: draft.into_file(),
        report,
    })
}

/// The animations asked for, in the order asked (every one by default).
fn chosen<'s>(skeleton: &'s SpineSkeleton, names: &[String]) -> Result<Vec<&'s SpineAnimation>, SpineError> {
    if names.is_empty() {
        return Ok(skeleton.animations.iter().collect());
    }
    names
        .iter()
        .map(|name| {
            skeleton
                .animations
                .iter()
                .find(|a| a.name == *name)
                .ok_or_else(|| {
                    let known: Vec<&str> = skeleton.animations.iter().map(|a| a.name.as_str()).collect();
                    let hint = crate::load::nearest(name, known.iter().copied())
                        .map_or(String::new(), |n| format!(" (did you mean \"{n}\"?)"));
                    SpineError::at(
                        "--animation",
                        format!(
                            "the file has no animation \"{name}\"{hint}; it has: {}",
                            if known.is_empty() {
                                "none".to_string()
                            } else {
                                known.join(", ")
                            }
                        ),
                    )
                })
        })
        .collect()
}

/// Every bone's start, direction and scale along its x axis on one frame.
struct Joints {
    start: Vec<glam::DVec2>,
    angle: Vec<f64>,
    scale: Vec<f64>,
}

impl Joints {
    fn of(skeleton: &SpineSkeleton, world: &[World]) -> Joints {
        let mut j = Joints {
            start: Vec::with_capacity(world.len()),
            angle: Vec::with_capacity(world.len()),
            scale: Vec::with_capacity(world.len()),
        };
        for (k, w) in world.iter().enumerate() {
            let (ax, ay) = w.x_axis();
            let scale = ax.hypot(ay);
            // A bone scaled to nothing keeps its parent's direction.
            let angle = if scale > 1e-12 {
                ay.atan2(ax)
            } else {
                skeleton.bones[k].parent.map_or(0.0, |p| j.angle[p])
            };
            j.start.push(glam::DVec2::new(w.x, w.y));
            j.angle.push(angle);
            j.scale.push(scale);
        }
        j
    }

    /// Bone `k`'s start in its parent's rig frame and its rotation from its parent (radians),
    /// the parent's length stretched by `parent_stretch` (setup: 1).
    fn local(&self, skeleton: &SpineSkeleton, k: usize, parent_stretch: Option<f64>) -> (glam::DVec2, f64) {
        match skeleton.bones[k].parent {
            None => (self.start[k], self.angle[k]),
            Some(p) => {
                let d = glam::DVec2::from_angle(-self.angle[p]).rotate(self.start[k] - self.start[p]);
                let s = parent_stretch.unwrap_or(1.0);
                (glam::DVec2::new(d.x / s, d.y), self.angle[k] - self.angle[p])
            }
        }
    }
}

/// The per-frame keys of every bone that put each joint where `frames` has it.
fn clip_keys(skeleton: &SpineSkeleton, setup: &Joints, frames: &[Joints]) -> Vec<BoneTimelinesFile> {
    let n = skeleton.bones.len();
    // A bone's stretch on each frame: its scale along x against the setup's (a handle of
    // length 0 has no end to move, and stays at 1).
    let stretch = |f: &Joints, k: usize| {
        if skeleton.bones[k].length > 0.0 && setup.scale[k] > 1e-12 {
            (f.scale[k] / setup.scale[k]).max(MIN_STRETCH)
        } else {
            1.0
        }
    };
    (0..n)
        .map(|k| {
            let (offset0, rotation0) = setup.local(skeleton, k, None);
            let mut t = BoneTimelinesFile::default();
            let mut last: Option<f64> = None;
            for (i, f) in frames.iter().enumerate() {
                let parent_stretch = skeleton.bones[k].parent.map(|p| stretch(f, p));
                let (offset, rotation) = f.local(skeleton, k, parent_stretch);
                // Unwrapped: within half a turn of the last frame's key.
                let mut r = wrap(rotation - rotation0);
                if let Some(l) = last {
                    r = l + wrap(r - l);
                }
                last = Some(r);
                t.rotate.push(linear_key(i, r.to_degrees() as f32));
                let d = offset - offset0;
                t.translate.push(linear_key(i, [d.x as f32, d.y as f32]));
                t.stretch.push(linear_key(i, stretch(f, k) as f32));
            }
            // Channels that never leave the setup pose are not written.
            if t.rotate.iter().all(|k| f64::from(k.value).abs() < SAME_POSE) {
                t.rotate.clear();
            }
            if t.translate
                .iter()
                .all(|k| k.value.iter().all(|v| f64::from(*v).abs() < SAME_POSE))
            {
                t.translate.clear();
            }
            if t.stretch
                .iter()
                .all(|k| (f64::from(k.value) - 1.0).abs() < SAME_POSE)
            {
                t.stretch.clear();
            }
            t
        })
        .collect()
}

fn is_empty(t: &BoneTimelinesFile) -> bool {
    t.rotate.is_empty() && t.translate.is_empty() && t.stretch.is_empty()
}

/// Whether a clip's last frame is its first again, so it loops: every rotation and stretch
/// back where it started. Translations may have moved on: a looping clip's next cycle goes on
/// from where the last left off (a walk travels).
fn loops(keys: &[BoneTimelinesFile]) -> bool {
    let same = |a: f32, b: f32| f64::from((a - b).abs()) < 10.0 * SAME_POSE;
    let ends = |v: &[crate::format::KeyFile<f32>]| {
        v.first()
            .zip(v.last())
            .is_none_or(|(a, b)| same(a.value, b.value))
    };
    keys.iter().all(|t| ends(&t.rotate) && ends(&t.stretch))
}

/// An angle into `(-pi, pi]`.
fn wrap(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    let w = a.rem_euclid(t);
    if w > std::f64::consts::PI { w - t } else { w }
}

/// The figure's height in the setup pose: the vertical extent of its joints, or its largest
/// extent when it lies down.
fn figure_height(skeleton: &SpineSkeleton, setup: &[World]) -> f32 {
    let (mut lo, mut hi) = (Vec2::splat(f32::INFINITY), Vec2::splat(f32::NEG_INFINITY));
    for (b, w) in skeleton.bones.iter().zip(setup) {
        let start = Vec2::new(w.x as f32, w.y as f32);
        let end = start + Vec2::new(w.a as f32, w.c as f32) * b.length as f32;
        for p in [start, end] {
            lo = lo.min(p);
            hi = hi.max(p);
        }
    }
    let extent = hi - lo;
    if extent.y > 0.25 * extent.max_element() {
        extent.y
    } else {
        extent.max_element().max(1e-3)
    }
}

/// The side drawn first (its slots come earlier in the draw order), which is away from the
/// viewer; `None` when the slots do not tell.
fn far_side(skeleton: &SpineSkeleton, rig: &Skeleton) -> Option<Side> {
    let side = sides(rig);
    let mean = |s: Side| {
        let at: Vec<f32> = skeleton
            .slots
            .iter()
            .enumerate()
            .filter(|(_, slot)| side[slot.bone] == Some(s))
            .map(|(i, _)| i as f32)
            .collect();
        (!at.is_empty()).then(|| at.iter().sum::<f32>() / at.len() as f32)
    };
    match (mean(Side::Left), mean(Side::Right)) {
        (Some(l), Some(r)) if l < r => Some(Side::Left),
        (Some(l), Some(r)) if r < l => Some(Side::Right),
        _ => None,
    }
}
