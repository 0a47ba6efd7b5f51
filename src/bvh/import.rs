//! A BVH capture projected onto a plane and written as a `toonbend/1` rig: one bone per joint
//! segment, a clip whose per-frame keys reproduce the projected joints, the limbs found by
//! name and given the humanoid bend settings, and plain strokes so that it renders at once.

use glam::{Vec2, Vec3};

use super::capture::{Bvh, JointPose};
use super::floor::{MIN_CONTACTS, floor_contacts, floor_tilt};
use super::looks::{front_of, looks};
use super::options::{ImportError, ImportOptions, Plane};
use super::project::{figure_height, keys, plane_right, skeleton, tracks};
use super::segments::{bones_from, merged, segments};
use crate::format::RigFile;
use crate::import::{ClipKeys, Limb, Limbs, RigDraft, Side, file_text, sole_below_joint, tube_art};

/// What the import found and chose.
#[derive(Clone, Debug, PartialEq)]
pub struct ImportReport {
    /// The capture's direction drawn as the rig's +x.
    pub right: Vec3,
    /// The capture's direction drawn as the rig's +y.
    pub up: Vec3,
    /// Frames in the clip written.
    pub frames: usize,
    /// Its frame rate.
    pub fps: f32,
    /// The figure's height in rig units (on the first frame), which sizes the strokes and
    /// `v_max` (one height per second).
    pub height: f32,
    /// The limbs found: side, part, and the rig bone.
    pub limbs: Vec<(Side, Limb, String)>,
    /// Joints that sit on their parent (a zero-length segment), so made no bone.
    pub merged: Vec<String>,
    /// When the first frame used jumps from the next far more than the frames after it move
    /// (an added T-pose frame, say): how many times the usual step it is.
    pub first_frame_jump: Option<f32>,
    /// With [`ImportOptions::level_floor`]: the slope (radians, positive rising toward +x)
    /// of the floor the capture's planted feet stood on, which the drawing was turned by to
    /// make level. `None` when the floor was level or could not be told.
    pub floor_tilt: Option<f32>,
}

/// An imported capture: the rig file and what the import found.
#[derive(Debug)]
pub struct Imported {
    /// The rig, ready to write.
    pub file: RigFile,
    /// What was found and chosen.
    pub report: ImportReport,
}

impl Imported {
    /// The rig as pretty-printed `toonbend/1` JSON.
    #[must_use]
    pub fn to_json(&self) -> String {
        file_text(&self.file)
    }
}

/// The name of the clip written.
pub const CLIP_NAME: &str = "capture";

/// Projects `bvh` onto a plane and builds a `toonbend/1` rig of it; see the module docs.
///
/// # Errors
/// An [`ImportError`] for options out of range or a capture with nothing to import.
pub fn import(bvh: &Bvh, options: &ImportOptions) -> Result<Imported, ImportError> {
    if !(options.fps.is_finite() && options.fps > 0.0 && options.fps <= 1000.0) {
        return Err(ImportError::Fps(options.fps));
    }
    if !(options.scale.is_finite() && options.scale > 0.0) {
        return Err(ImportError::Scale(options.scale));
    }
    let n = bvh.frames();
    if n == 0 {
        return Err(ImportError::NoFrames);
    }
    if options.first_frame >= n {
        return Err(ImportError::FirstFrame {
            first: options.first_frame,
            last: n - 1,
        });
    }
    let segs = segments(bvh, options.scale)?;
    let start = options.first_frame as f32 * bvh.frame_time();
    let frames = resampled_frames(bvh, options, segs.len())?;
    let up = Vec3::Y;
    let right = plane_right(bvh, options);

    // Joints projected on every frame written, in rig units.
    let mut poses: Vec<JointPose> = Vec::new();
    let mut joints2: Vec<Vec<Vec2>> = Vec::with_capacity(frames);
    let mut first3: Vec<Vec3> = Vec::new();
    for i in 0..frames {
        bvh.poses_at(start + i as f32 / options.fps, &mut poses);
        if i == 0 {
            first3 = poses.iter().map(|p| p.position * options.scale).collect();
        }
        let project = |p: &JointPose| Vec2::new(p.position.dot(right), p.position.dot(up)) * options.scale;
        joints2.push(poses.iter().map(project).collect());
    }
    let height = figure_height(&first3, up);
    let mut contacts = floor_contacts(&joints2, height, options.fps);
    let floor_tilt = options
        .level_floor
        .then(|| floor_tilt(&contacts, height))
        .flatten();
    if let Some(angle) = floor_tilt {
        let turn = Vec2::from_angle(-angle);
        for p in joints2.iter_mut().flatten().chain(&mut contacts) {
            *p = turn.rotate(*p);
        }
    }
    // The ground line under the planted shoes (the lowest art over the clip would put it
    // under a toe pressing down at push-off, and every planted foot above it).
    let floor = (contacts.len() >= MIN_CONTACTS).then(|| {
        contacts.iter().map(|p| p.y).sum::<f32>() / contacts.len() as f32 - sole_below_joint(height)
    });

    let tracks = tracks(&segs, &joints2);
    let skeleton = skeleton(bvh, &segs, &tracks, &joints2);
    // Limbs by the joints' names, in the joints' order: the bone a joint starts, if any.
    let from = bones_from(bvh.joints().len(), &segs);
    let names: Vec<(&str, Option<usize>)> = bvh
        .joints()
        .iter()
        .enumerate()
        .filter(|(_, j)| !j.end_site)
        .map(|(i, j)| (j.name.as_str(), from[i]))
        .collect();
    let limbs = Limbs::by_names(&skeleton, &names);
    let plane_outward = options.plane == Plane::Frontal;
    let mut bends = Vec::new();
    for pair in limbs.pairs() {
        for (_, k) in pair.bones() {
            let front = front_of(&tracks[k], pair.side, plane_outward, &segs[k], &joints2, right);
            bends.push((k, pair.bend(&skeleton, k, front)));
        }
    }

    let depth = up.cross(right);
    let looks = looks(&segs, &skeleton, &limbs, &first3, depth, height, !plane_outward);
    let strokes = tube_art(&skeleton, &looks, height);
    let clip = ClipKeys {
        name: CLIP_NAME.to_string(),
        frames: frames as u32,
        looping: false,
        bones: (0..segs.len())
            .map(|k| (k, keys(k, &segs, &tracks, &joints2)))
            .collect(),
    };
    let report = ImportReport {
        right,
        up,
        frames,
        fps: options.fps,
        height,
        limbs: limbs
            .bones()
            .map(|(side, limb, k)| {
                let side = side.expect("a limb found by name has a side");
                (side, limb, segs[k].name.clone())
            })
            .collect(),
        merged: merged(bvh, &segs),
        first_frame_jump: first_frame_jump(bvh, options.first_frame, height / options.scale),
        floor_tilt,
    };
    let draft = RigDraft {
        name: options.name.clone(),
        fps: options.fps,
        skeleton,
        bends,
        v_max: height.max(1e-3),
        strokes,
        clips: vec![clip],
        ground: floor,
    };
    Ok(Imported {
        file: draft.into_file(),
        report,
    })
}

/// Frames of the clip written: the capture's span at `options.fps`, counted in f64 (a huge
/// `Frame Time:` must not wrap) and refused before anything is allocated when the clip would
/// be above [`ImportOptions::limits`] (its frames, or frames x bones), which the rig
/// written must load within.
fn resampled_frames(bvh: &Bvh, options: &ImportOptions, bones: usize) -> Result<usize, ImportError> {
    let limits = &options.limits;
    let span = (bvh.frames() - 1 - options.first_frame) as f64 * f64::from(bvh.frame_time());
    let frames = (span * f64::from(options.fps) + 1e-3).floor() + 1.0;
    let max = (f64::from(limits.max_frames)).min((limits.max_bone_frames / bones.max(1) as u64) as f64);
    // NaN cannot come of finite inputs, but is refused too.
    if frames.is_nan() || frames > max {
        return Err(ImportError::TooManyFrames {
            line: bvh.frame_time_line(),
            frame_time: bvh.frame_time(),
            frames,
            max: max as u64,
        });
    }
    Ok(frames as usize)
}

/// How many times the usual frame-to-frame step the first step is, when far larger.
fn first_frame_jump(bvh: &Bvh, first: usize, height: f32) -> Option<f32> {
    const LOOK: usize = 10;
    if bvh.frames() < first + LOOK + 2 {
        return None;
    }
    let mut a = Vec::new();
    let mut b = Vec::new();
    let step = |f: usize, a: &mut Vec<Vec3>, b: &mut Vec<Vec3>| {
        bvh.positions_at(f as f32 * bvh.frame_time(), a);
        bvh.positions_at((f + 1) as f32 * bvh.frame_time(), b);
        a.iter()
            .zip(b.iter())
            .map(|(p, q)| (*p - *q).length())
            .fold(0.0f32, f32::max)
    };
    let jump = step(first, &mut a, &mut b);
    let mut usual: Vec<f32> = (first + 1..first + 1 + LOOK)
        .map(|f| step(f, &mut a, &mut b))
        .collect();
    usual.sort_by(f32::total_cmp);
    let median = usual[LOOK / 2].max(1e-6 * height);
    (jump > 10.0 * median && jump > 0.02 * height).then_some(jump / median)
}
