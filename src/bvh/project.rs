//! A capture seen in the drawing plane: which capture direction is drawn as +x, how tall the
//! figure is, and each bone's projected direction and length on every frame, which give the
//! rig's setup pose and its keys.

use glam::{Vec2, Vec3};

use super::capture::Bvh;
use super::options::{ImportOptions, Plane};
use super::segments::{Attach, DEGENERATE, Seg};
use crate::format::BoneTimelinesFile;
use crate::import::{Skeleton, SkeletonBone, linear_key};

/// The least stretch written (a stretch must be above 0).
const MIN_STRETCH: f32 = 1e-3;

/// The capture direction drawn as +x.
pub(super) fn plane_right(bvh: &Bvh, options: &ImportOptions) -> Vec3 {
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

/// The figure's height: its extent along `up`, or its largest extent when it lies down.
pub(super) fn figure_height(points: &[Vec3], up: Vec3) -> f32 {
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
pub(super) struct Track {
    pub angle: Vec<f32>,
    pub length: Vec<f32>,
}

pub(super) fn tracks(segs: &[Seg], joints2: &[Vec<Vec2>]) -> Vec<Track> {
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

/// The setup pose: the first frame written. A bone reads as the joint it starts at.
pub(super) fn skeleton(bvh: &Bvh, segs: &[Seg], tracks: &[Track], joints2: &[Vec<Vec2>]) -> Skeleton {
    let mut skeleton = Skeleton::default();
    for (k, seg) in segs.iter().enumerate() {
        let offset = match (k, seg.parent) {
            (0, _) => joints2[0][0],
            (_, Attach::Root) => Vec2::ZERO,
            (_, Attach::End(p)) => Vec2::new(segs[p].length, 0.0),
        };
        let rotation = if k == 0 {
            0.0
        } else {
            wrap(tracks[k].angle[0] - parent_angle(segs, tracks, k, 0)).to_degrees()
        };
        let joint = &bvh.joints()[seg.from].name;
        skeleton.push(SkeletonBone {
            name: seg.name.clone(),
            reads_as: (*joint != seg.name).then(|| joint.clone()),
            parent: seg.parent_index(k),
            offset,
            rotation,
            length: seg.length,
        });
    }
    skeleton
}

/// Per-frame keys: the root's translation, every bone's rotation, and the stretch of a bone
/// whose projection is shorter than its length.
pub(super) fn keys(k: usize, segs: &[Seg], tracks: &[Track], joints2: &[Vec<Vec2>]) -> BoneTimelinesFile {
    let mut t = BoneTimelinesFile::default();
    if k == 0 {
        let o = joints2[0][0];
        t.translate = joints2
            .iter()
            .enumerate()
            .map(|(i, j)| linear_key(i, [j[0].x - o.x, j[0].y - o.y]))
            .collect();
        return t;
    }
    let setup = wrap(tracks[k].angle[0] - parent_angle(segs, tracks, k, 0));
    t.rotate = (0..joints2.len())
        .map(|i| {
            let relative = tracks[k].angle[i] - parent_angle(segs, tracks, k, i);
            // Relative to the setup rotation, unwrapped like the angles.
            linear_key(i, (relative - setup).to_degrees())
        })
        .collect();
    let stretch: Vec<f32> = tracks[k]
        .length
        .iter()
        .map(|l| (l / segs[k].length).max(MIN_STRETCH))
        .collect();
    if stretch.iter().any(|s| (s - 1.0).abs() > 1e-5) {
        t.stretch = stretch
            .into_iter()
            .enumerate()
            .map(|(i, s)| linear_key(i, s))
            .collect();
    }
    t
}
