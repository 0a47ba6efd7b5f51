//! A BVH capture projected onto a plane and written as a `toonbend/1` rig: one bone per joint
//! segment, a clip whose per-frame keys reproduce the projected joints, the limbs found by
//! name and given the humanoid bend settings, and plain strokes so that it renders at once.

use glam::{Vec2, Vec3};

use super::art::{self, BoneArt, Role};
use super::floor::{MIN_CONTACTS, floor_contacts, floor_tilt};
use super::names::{Limb, Side, limb_of, side_of_name};
use super::{Bvh, JointPose};
use crate::format::{
    BoneBendFile, BoneFile, BoneTimelinesFile, ClipFile, CurveFile, GlobalBendFile, KeyFile, LimitsFile,
    OrderedMap, RigFile, StageFile, YAxisFile,
};
use crate::load::Limits;

/// The plane a capture is drawn in. The capture's up is +Y (as in CMU and Mixamo files).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub enum Plane {
    /// The side view: forward (+Z, the CMU walks' direction of travel) drawn as +x, up as +y.
    #[default]
    Sagittal,
    /// The front view: +X (the character's left, when it faces +Z) drawn as +x, up as +y.
    Frontal,
    /// The side view about the principal horizontal direction of the root's travel, drawn
    /// toward +x; +Z when the root barely travels.
    Auto,
}

// The words of `import-bvh --plane`.
crate::words::words!(Plane, "plane", { Sagittal => "sagittal", Frontal => "frontal", Auto => "auto" });

/// Choices for [`import`].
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
}

impl Default for ImportOptions {
    fn default() -> Self {
        ImportOptions {
            plane: Plane::Sagittal,
            fps: 24.0,
            scale: 1.0,
            first_frame: 0,
            name: None,
            level_floor: true,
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
    /// Every joint sits on its parent: there is no segment to make a bone of.
    #[error("every joint of the capture sits on its parent: no segment to make a bone of")]
    NoSegments,
}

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
        let mut s = serde_json::to_string_pretty(&self.file).expect("a rig file is plain data");
        s.push('\n');
        s
    }
}

/// Interior-angle limit of the knees and elbows written, degrees: a hinge this straight (less
/// the rig's 1 degree tolerance) bends with its parent as one bone.
pub const HINGE_LIMIT_DEG: f32 = 178.0;

/// The name of the clip written.
pub const CLIP_NAME: &str = "capture";

/// Below this fraction of its 3D length a projected bone keeps its last direction.
const DEGENERATE: f32 = 1e-6;
/// The least stretch written (a stretch must be above 0).
const MIN_STRETCH: f32 = 1e-3;

/// Where a rig bone starts: at the root bone's start, or at another bone's end.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Attach {
    Root,
    End(usize),
}

/// One rig bone: the root handle (index 0) or a segment from joint `from` to joint `to`.
#[derive(Clone, Debug)]
struct Seg {
    from: usize,
    to: usize,
    parent: Attach,
    /// Setup length in rig units: the segment's length in 3D.
    length: f32,
    name: String,
}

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
    let span = (n - 1 - options.first_frame) as f32 * bvh.frame_time();
    let frames = (span * options.fps + 1e-3).floor() as usize + 1;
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
        contacts.iter().map(|p| p.y).sum::<f32>() / contacts.len() as f32 - art::sole_below_joint(height)
    });

    let tracks = tracks(&segs, &joints2);
    let mut bones = rig_bones(&segs, &tracks, &joints2);
    let limbs = find_limbs(bvh, &segs);
    let plane_outward = options.plane == Plane::Frontal;
    for (side, limb, k) in &limbs {
        let front = front_of(&tracks[*k], *side, plane_outward, &segs[*k], &joints2, right);
        bones[*k].bend = Some(bend_settings(*limb, front, &segs, &limbs, *k, *side));
    }

    let depth = up.cross(right);
    let roles = roles(bvh, &segs, &limbs, &first3, depth, height, !plane_outward);
    let strokes = art::strokes(&roles, height);

    let mut timelines = OrderedMap::default();
    for (k, seg) in segs.iter().enumerate() {
        timelines
            .0
            .push((seg.name.clone(), timeline(k, &segs, &tracks, &joints2)));
    }
    let keys: usize = timelines
        .0
        .iter()
        .map(|(_, t): &(String, BoneTimelinesFile)| t.rotate.len() + t.translate.len() + t.stretch.len())
        .sum();
    let file = RigFile {
        format: "toonbend/1".into(),
        name: options.name.clone(),
        fps: options.fps,
        y: YAxisFile::Up,
        bend: GlobalBendFile {
            v_max: height.max(1e-3),
            ..GlobalBendFile::default()
        },
        bones,
        strokes,
        clips: OrderedMap(vec![(
            CLIP_NAME.to_string(),
            ClipFile {
                frames: frames as u32,
                looping: false,
                timelines,
                overrides: OrderedMap::default(),
            },
        )]),
        limits: limits_for(segs.len(), keys, frames),
        stage: floor.map(|ground| StageFile {
            ground: Some(ground),
            shadows: None,
        }),
    };
    let report = ImportReport {
        right,
        up,
        frames,
        fps: options.fps,
        height,
        limbs: limbs
            .iter()
            .map(|&(side, limb, k)| (side, limb, segs[k].name.clone()))
            .collect(),
        merged: merged(bvh, &segs),
        first_frame_jump: first_frame_jump(bvh, options.first_frame, height / options.scale),
        floor_tilt,
    };
    Ok(Imported { file, report })
}

/// The rig bones of a capture: the root handle, then one per segment of nonzero length.
fn segments(bvh: &Bvh, scale: f32) -> Result<Vec<Seg>, ImportError> {
    let joints = bvh.joints();
    let longest = joints.iter().map(|j| j.offset.length()).fold(0.0f32, f32::max);
    let mut attach = vec![Attach::Root; joints.len()];
    let mut segs = vec![Seg {
        from: 0,
        to: 0,
        parent: Attach::Root,
        length: 0.0,
        name: joints[0].name.clone(),
    }];
    for (j, joint) in joints.iter().enumerate().skip(1) {
        let p = joint.parent.expect("only the root has no parent");
        let length = joint.offset.length();
        if length <= DEGENERATE * longest || length == 0.0 {
            // On its parent: its children start where the parent's do.
            attach[j] = attach[p];
            continue;
        }
        segs.push(Seg {
            from: p,
            to: j,
            parent: attach[p],
            length: length * scale,
            name: String::new(),
        });
        attach[j] = Attach::End(segs.len() - 1);
    }
    if segs.len() == 1 {
        return Err(ImportError::NoSegments);
    }
    // The handle at the root only carries the pelvis shape; its length moves no joint.
    segs[0].length = (0.25 * segs.iter().map(|s| s.length).fold(0.0, f32::max)).max(1e-3);
    name_segments(bvh, &mut segs);
    Ok(segs)
}

/// A segment is named after the joint it starts at (whose rotation turns it), or
/// `from>to` when that joint starts several.
fn name_segments(bvh: &Bvh, segs: &mut [Seg]) {
    let joints = bvh.joints();
    let mut taken: Vec<String> = vec![segs[0].name.clone()];
    for k in 1..segs.len() {
        let from = segs[k].from;
        let siblings = segs.iter().skip(1).filter(|s| s.from == from).count();
        let plain = joints[from].name.clone();
        let mut name = if siblings == 1 && !taken.contains(&plain) {
            plain
        } else {
            format!("{}>{}", joints[from].name, joints[segs[k].to].name)
        };
        let base = name.clone();
        let mut i = 2;
        while taken.contains(&name) {
            name = format!("{base}#{i}");
            i += 1;
        }
        taken.push(name.clone());
        segs[k].name = name;
    }
}

/// The capture direction drawn as +x.
fn plane_right(bvh: &Bvh, options: &ImportOptions) -> Vec3 {
    match options.plane {
        Plane::Sagittal => Vec3::Z,
        Plane::Frontal => Vec3::X,
        Plane::Auto => travel_direction(bvh, options.first_frame).unwrap_or(Vec3::Z),
    }
}

/// The principal horizontal direction of the root's path, signed along its travel.
fn travel_direction(bvh: &Bvh, first: usize) -> Option<Vec3> {
    let mut poses = Vec::new();
    let mut path: Vec<Vec2> = Vec::new();
    for f in first..bvh.frames() {
        bvh.poses_at(f as f32 * bvh.frame_time(), &mut poses);
        path.push(Vec2::new(poses[0].position.x, poses[0].position.z));
    }
    let mean = path.iter().copied().sum::<Vec2>() / path.len() as f32;
    let (mut xx, mut xz, mut zz) = (0.0f32, 0.0f32, 0.0f32);
    for p in &path {
        let d = *p - mean;
        xx += d.x * d.x;
        xz += d.x * d.y;
        zz += d.y * d.y;
    }
    if xx + zz <= 1e-12 {
        return None;
    }
    // The major axis of the 2x2 covariance.
    let angle = 0.5 * (2.0 * xz).atan2(xx - zz);
    let mut dir = Vec2::from_angle(angle);
    let travel = *path.last()? - path[0];
    if travel.dot(dir) < 0.0 {
        dir = -dir;
    }
    Some(Vec3::new(dir.x, 0.0, dir.y))
}

fn figure_height(points: &[Vec3], up: Vec3) -> f32 {
    let (mut lo, mut hi) = (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY));
    for p in points {
        lo = lo.min(*p);
        hi = hi.max(*p);
    }
    let extent = hi - lo;
    let tall = extent.dot(up).abs();
    if tall > 0.25 * extent.max_element() {
        tall
    } else {
        extent.max_element().max(1e-3)
    }
}

/// Each bone's projected direction (unwrapped radians) and length on every frame.
struct Track {
    angle: Vec<f32>,
    length: Vec<f32>,
}

fn tracks(segs: &[Seg], joints2: &[Vec<Vec2>]) -> Vec<Track> {
    segs.iter()
        .enumerate()
        .map(|(k, seg)| {
            let frames = joints2.len();
            if k == 0 {
                return Track {
                    angle: vec![0.0; frames],
                    length: vec![seg.length; frames],
                };
            }
            let mut angle = vec![f32::NAN; frames];
            let mut length = vec![0.0; frames];
            let mut last: Option<f32> = None;
            for (i, j) in joints2.iter().enumerate() {
                let d = j[seg.to] - j[seg.from];
                length[i] = d.length();
                if length[i] > DEGENERATE * seg.length {
                    let a = d.y.atan2(d.x);
                    // Unwrapped: within half a turn of the last direction.
                    let a = match last {
                        Some(l) => l + wrap(a - l),
                        None => a,
                    };
                    angle[i] = a;
                    last = Some(a);
                }
            }
            // Frames seen end-on keep the nearest direction seen.
            let first_seen = angle.iter().position(|a| !a.is_nan());
            let fill = first_seen.map_or(0.0, |i| angle[i]);
            let mut held = fill;
            for a in &mut angle {
                if a.is_nan() {
                    *a = held;
                } else {
                    held = *a;
                }
            }
            Track { angle, length }
        })
        .collect()
}

/// An angle into `(-pi, pi]`.
fn wrap(a: f32) -> f32 {
    let t = std::f32::consts::TAU;
    let w = a.rem_euclid(t);
    if w > std::f32::consts::PI { w - t } else { w }
}

/// The world angle of a bone's parent on frame `i` (0 for the root handle and its children).
fn parent_angle(segs: &[Seg], tracks: &[Track], k: usize, i: usize) -> f32 {
    match segs[k].parent {
        Attach::Root => tracks[0].angle[i],
        Attach::End(p) => tracks[p].angle[i],
    }
}

/// The setup pose: the first frame written.
fn rig_bones(segs: &[Seg], tracks: &[Track], joints2: &[Vec<Vec2>]) -> Vec<BoneFile> {
    segs.iter()
        .enumerate()
        .map(|(k, seg)| {
            let (x, y) = match (k, seg.parent) {
                (0, _) => (joints2[0][0].x, joints2[0][0].y),
                (_, Attach::Root) => (0.0, 0.0),
                (_, Attach::End(p)) => (segs[p].length, 0.0),
            };
            let rotation = if k == 0 {
                0.0
            } else {
                wrap(tracks[k].angle[0] - parent_angle(segs, tracks, k, 0)).to_degrees()
            };
            BoneFile {
                name: seg.name.clone(),
                parent: match (k, seg.parent) {
                    (0, _) => None,
                    (_, Attach::Root) => Some(segs[0].name.clone()),
                    (_, Attach::End(p)) => Some(segs[p].name.clone()),
                },
                x,
                y,
                rotation,
                length: seg.length,
                bend: None,
            }
        })
        .collect()
}

fn key<T>(frame: usize, value: T) -> KeyFile<T> {
    KeyFile {
        frame: frame as f32,
        value,
        curve: CurveFile::Linear,
    }
}

/// Per-frame keys: the root's translation, every bone's rotation, and the stretch of a bone
/// whose projection is shorter than its length.
fn timeline(k: usize, segs: &[Seg], tracks: &[Track], joints2: &[Vec<Vec2>]) -> BoneTimelinesFile {
    let mut t = BoneTimelinesFile::default();
    if k == 0 {
        let o = joints2[0][0];
        t.translate = joints2
            .iter()
            .enumerate()
            .map(|(i, j)| key(i, [j[0].x - o.x, j[0].y - o.y]))
            .collect();
        return t;
    }
    let setup = wrap(tracks[k].angle[0] - parent_angle(segs, tracks, k, 0));
    t.rotate = (0..joints2.len())
        .map(|i| {
            let relative = tracks[k].angle[i] - parent_angle(segs, tracks, k, i);
            // Relative to the setup rotation, unwrapped like the angles.
            key(i, (relative - setup).to_degrees())
        })
        .collect();
    let stretch: Vec<f32> = tracks[k]
        .length
        .iter()
        .map(|l| (l / segs[k].length).max(MIN_STRETCH))
        .collect();
    if stretch.iter().any(|s| (s - 1.0).abs() > 1e-5) {
        t.stretch = stretch.into_iter().enumerate().map(|(i, s)| key(i, s)).collect();
    }
    t
}

/// The bone starting at joint `j` (the first, if it starts several).
fn bone_from(segs: &[Seg], j: usize) -> Option<usize> {
    segs.iter().skip(1).position(|s| s.from == j).map(|k| k + 1)
}

/// The children of bone `k`.
fn children(segs: &[Seg], k: usize) -> impl Iterator<Item = usize> + '_ {
    (1..segs.len()).filter(move |&c| segs[c].parent == Attach::End(k))
}

/// The thighs, shins, upper arms and forearms: the hinge bones (shin, forearm) by name, their
/// parents as the upper bones; or the upper bones by name and their one child.
fn find_limbs(bvh: &Bvh, segs: &[Seg]) -> Vec<(Side, Limb, usize)> {
    let named = |side: Side, limb: Limb| {
        bvh.joints()
            .iter()
            .enumerate()
            .find(|(_, j)| !j.end_site && limb_of(&j.name) == Some((side, limb)))
            .and_then(|(i, _)| bone_from(segs, i))
    };
    let mut out = Vec::new();
    for side in [Side::Left, Side::Right] {
        for (upper, lower) in [(Limb::Thigh, Limb::Shin), (Limb::UpperArm, Limb::Forearm)] {
            let (up, low) = match named(side, lower) {
                Some(low) => match segs[low].parent {
                    Attach::End(up) => (Some(up), Some(low)),
                    Attach::Root => (None, Some(low)),
                },
                None => {
                    let up = named(side, upper);
                    let low = up.and_then(|u| {
                        let mut c = children(segs, u);
                        match (c.next(), c.next()) {
                            (Some(only), None) => Some(only),
                            _ => None,
                        }
                    });
                    (up, low)
                }
            };
            if let Some(u) = up {
                out.push((side, upper, u));
            }
            if let Some(l) = low {
                out.push((side, lower, l));
            }
        }
    }
    out
}

/// `+1` or `-1`, so that the front normal of the bone's mean direction points forward (+x) in
/// a side view, or away from the body in the front view.
fn front_of(track: &Track, side: Side, outward: bool, seg: &Seg, joints2: &[Vec<Vec2>], right: Vec3) -> f32 {
    let mean = track.angle.iter().map(|&a| Vec2::from_angle(a)).sum::<Vec2>();
    let wanted_x = if outward {
        // The limb's side of the root, as drawn.
        let lateral: f32 = joints2.iter().map(|j| j[seg.from].x - j[0].x).sum();
        if lateral.abs() > 0.0 {
            lateral.signum()
        } else {
            // Facing +Z, the character's left is +X.
            let left = if side == Side::Left { 1.0 } else { -1.0 };
            left * right.x.signum()
        }
    } else {
        1.0
    };
    // The front normal front * perp(a) has x component -front * a.y.
    if mean.y * wanted_x > 0.0 { -1.0 } else { 1.0 }
}

fn bend_settings(
    limb: Limb,
    front: f32,
    segs: &[Seg],
    limbs: &[(Side, Limb, usize)],
    k: usize,
    side: Side,
) -> BoneBendFile {
    let find = |l: Limb| limbs.iter().find(|&&(s, x, _)| s == side && x == l).map(|t| t.2);
    let (child, child_bias, hinge) = match limb {
        Limb::Thigh => (find(Limb::Shin), -1, false),
        Limb::Shin => (children(segs, k).next(), 1, find(Limb::Thigh).is_some()),
        Limb::UpperArm => (find(Limb::Forearm), 1, false),
        Limb::Forearm => (children(segs, k).next(), 1, find(Limb::UpperArm).is_some()),
        Limb::Foot | Limb::Hand => (None, 1, false),
    };
    BoneBendFile {
        front: front as i32,
        child: child
            .filter(|&c| segs[c].parent == Attach::End(k))
            .map(|c| segs[c].name.clone()),
        child_bias,
        alpha_deg: None,
        b_max_deg: None,
        v_max: None,
        hinge_limit_deg: hinge.then_some(HINGE_LIMIT_DEG),
    }
}

/// What each bone draws, and in which layer: the far side under the body, the near side over.
fn roles(
    bvh: &Bvh,
    segs: &[Seg],
    limbs: &[(Side, Limb, usize)],
    first3: &[Vec3],
    depth: Vec3,
    height: f32,
    side_view: bool,
) -> Vec<BoneArt> {
    let joints = bvh.joints();
    // The first frame as drawn: depth x up is the plane's right.
    let right = depth.cross(Vec3::Y);
    let drawn = |j: usize| Vec2::new(first3[j].dot(right), first3[j].y);
    // Which way the figure faces in a side view: where its feet point (ankle to toe).
    let facing = side_view
        .then(|| {
            (1..segs.len())
                .filter(|&k| matches!(limb_of(&joints[segs[k].from].name), Some((_, Limb::Foot))))
                .map(|k| drawn(segs[k].to).x - drawn(segs[k].from).x)
                .sum::<f32>()
        })
        .filter(|s| s.abs() > 1e-3 * height)
        .map(f32::signum);
    let mut side: Vec<Option<Side>> = vec![None; segs.len()];
    for k in 1..segs.len() {
        side[k] = side_of_name(&joints[segs[k].from].name).or(match segs[k].parent {
            Attach::End(p) => side[p],
            Attach::Root => None,
        });
    }
    let mean_depth = |s: Side| {
        let ds: Vec<f32> = (1..segs.len())
            .filter(|&k| side[k] == Some(s))
            .map(|k| first3[segs[k].to].dot(depth))
            .collect();
        (!ds.is_empty()).then(|| ds.iter().sum::<f32>() / ds.len() as f32)
    };
    let far = match (mean_depth(Side::Left), mean_depth(Side::Right)) {
        (Some(l), Some(r)) if (l - r).abs() > 0.05 * height => {
            Some(if l > r { Side::Left } else { Side::Right })
        }
        _ => None,
    };
    (0..segs.len())
        .map(|k| {
            let limb = limbs.iter().find(|t| t.2 == k).map(|t| t.1);
            let name = joints[segs[k].from].name.to_ascii_lowercase();
            let role = match limb {
                _ if k == 0 => Role::Pelvis,
                Some(l) => Role::Limb(l),
                None if name.contains("head") => Role::Head,
                None if name.contains("neck") && side[k].is_none() => Role::Neck,
                None => match limb_of(&joints[segs[k].from].name) {
                    Some((_, Limb::Foot)) => Role::Foot,
                    Some((_, Limb::Hand)) => Role::Hand,
                    _ if side[k].is_some() => Role::Small,
                    _ => Role::Torso,
                },
            };
            let layer = match (side[k], far) {
                (Some(s), Some(f)) if s == f => art::Layer::Far,
                (Some(_), Some(_)) => art::Layer::Near,
                (Some(_), None) => art::Layer::Near,
                (None, _) => art::Layer::Body,
            };
            BoneArt {
                name: segs[k].name.clone(),
                length: segs[k].length,
                role,
                layer,
                toward: facing.and_then(|f| {
                    // The bone's local +y is perp(axis) = (-axis.y, axis.x) on the page.
                    let axis = drawn(segs[k].to) - drawn(segs[k].from);
                    let sign = |v: f32| if v >= 0.0 { 1.0 } else { -1.0 };
                    match role {
                        // The face: +y forward when perp(axis).x has the facing's sign.
                        Role::Head => Some(sign(-axis.y * f)),
                        // The sole: +y down when perp(axis).y is negative.
                        Role::Foot => Some(-sign(axis.x * f) * f),
                        _ => None,
                    }
                }),
                parent: match (k, segs[k].parent) {
                    (0, _) => None,
                    (_, Attach::Root) => Some(0),
                    (_, Attach::End(p)) => Some(p),
                },
            }
        })
        .collect()
}

fn merged(bvh: &Bvh, segs: &[Seg]) -> Vec<String> {
    (1..bvh.joints().len())
        .filter(|&j| !segs.iter().any(|s| s.to == j) && !bvh.joints()[j].end_site)
        .map(|j| bvh.joints()[j].name.clone())
        .collect()
}

/// Raises the limits of the file written where a long capture needs it.
fn limits_for(bones: usize, keys: usize, frames: usize) -> Option<LimitsFile> {
    let d = Limits::default();
    let mut l = LimitsFile::default();
    let mut any = false;
    if bones > d.max_bones {
        l.max_bones = Some(bones);
        any = true;
    }
    if keys > d.max_keys {
        l.max_keys = Some(keys);
        any = true;
    }
    if frames > d.max_frames as usize {
        l.max_frames = Some(frames as u32);
        any = true;
    }
    any.then_some(l)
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
