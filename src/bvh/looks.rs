//! What only a capture can tell the art and the bends: which side of the figure is away from
//! the viewer (by depth), which way it faces (by its feet), and which way each limb's front
//! points over the clip.

use glam::{Vec2, Vec3};

use super::project::Track;
use super::segments::Seg;
use crate::import::{BoneLook, Layer, Limb, Limbs, Role, Side, Skeleton, front_toward, limb_of};

/// `+1` or `-1`, so that the front normal of the bone's mean direction points forward (+x) in
/// a side view, or away from the body in the front view (`outward`).
pub(super) fn front_of(
    track: &Track,
    side: Option<Side>,
    outward: bool,
    seg: &Seg,
    joints2: &[Vec<Vec2>],
    right: Vec3,
) -> i32 {
    let mean = track.angle.iter().map(|&a| Vec2::from_angle(a)).sum::<Vec2>();
    let wanted_x = if outward {
        // The limb's side of the root, as drawn.
        let lateral: f32 = joints2.iter().map(|j| j[seg.from].x - j[0].x).sum();
        if lateral.abs() > 0.0 {
            lateral.signum()
        } else {
            // Facing +Z, the character's left is +X.
            let left = match side {
                Some(Side::Left) => 1.0,
                Some(Side::Right) => -1.0,
                None => 0.0,
            };
            left * right.x.signum()
        }
    } else {
        1.0
    };
    front_toward(mean, wanted_x)
}

/// How each bone is drawn: its role and side by name, the far side (the one deeper along
/// `depth` on the first frame) under the body, and in a side view the head and the feet
/// turned the way the feet point.
pub(super) fn looks(
    segs: &[Seg],
    skeleton: &Skeleton,
    limbs: &Limbs,
    first3: &[Vec3],
    depth: Vec3,
    height: f32,
    side_view: bool,
) -> Vec<BoneLook> {
    let parts = Role::all(skeleton, limbs);
    // The first frame as drawn: depth x up is the plane's right.
    let right = depth.cross(Vec3::Y);
    let drawn = |j: usize| Vec2::new(first3[j].dot(right), first3[j].y);
    // Which way the figure faces in a side view: where its feet point (ankle to toe).
    let facing = side_view
        .then(|| {
            (1..segs.len())
                .filter(|&k| matches!(limb_of(skeleton.bones()[k].read_name()), Some((_, Limb::Foot))))
                .map(|k| drawn(segs[k].to).x - drawn(segs[k].from).x)
                .sum::<f32>()
        })
        .filter(|s| s.abs() > 1e-3 * height)
        .map(f32::signum);
    let mean_depth = |s: Side| {
        let ds: Vec<f32> = (1..segs.len())
            .filter(|&k| parts[k].1 == Some(s))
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
    parts
        .iter()
        .enumerate()
        .map(|(k, &(role, side))| BoneLook {
            role,
            layer: Layer::of(side, far),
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
        })
        .collect()
}
