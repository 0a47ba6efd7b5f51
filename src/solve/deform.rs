//! How each bone's art is carried on a frame: the deformer built from its bend, its arc or its
//! hyperextended pair's, and the blend of a hinge nearing its limit.

use glam::Vec2;

use crate::anim::{BonePose, Pose};
use crate::bend::{self, ArcFrame, BoneArc};
use crate::hose::HoseSpan;
use crate::rig2d::{BoneId, Rig};
use crate::sbend::CurveSpan;

use super::frame_rule::BoneFrame;
use super::frame_rule::hinge_parent;

/// Builds each bone's deformer from its bend on one frame (see [`BoneDeform`]).
///
/// `cell(bone)` gives the bone's solved frame, or `None` for a bone that does not bend.
pub fn deformers_into(
    rig: &Rig,
    pose: &Pose,
    cell: impl Fn(BoneId) -> Option<BoneFrame>,
    out: &mut Vec<BoneDeform>,
) {
    out.clear();
    for b in rig.bone_ids() {
        let bp = *pose.bone(b);
        let front = rig.bone(b).bend().map_or(1.0, |s| s.front);
        let here = cell(b);
        out.push(BoneDeform {
            pose: bp,
            arc: BoneArc::new(bp.start, bp.end, front, here.map_or(0.0, |c| c.bend)),
            blend: None,
            span: None,
            hose: None,
        });
    }
    // A hyperextended pair is carried on one arc from the parent's start to the child's end,
    // with the child's bend.
    for b in rig.bone_ids() {
        let Some(c) = cell(b) else { continue };
        if !c.hyperextended {
            continue;
        }
        let Some((p, _)) = hinge_parent(rig, b) else {
            continue;
        };
        let front = rig.bone(b).bend().map_or(1.0, |s| s.front);
        let arc = BoneArc::new(pose.bone(p).start, pose.bone(b).end, front, c.bend);
        out[b.index()].arc = arc;
        out[p.index()].arc = arc;
    }
    // A hinge nearing its limit: the pair's arc blended into both bones' own.
    for b in rig.bone_ids() {
        let Some(BoneFrame {
            pair_blend: Some(pair),
            hyperextended: false,
            ..
        }) = cell(b)
        else {
            continue;
        };
        let Some((p, _)) = hinge_parent(rig, b) else {
            continue;
        };
        let front = rig.bone(b).bend().map_or(1.0, |s| s.front);
        let arc = BoneArc::new(pose.bone(p).start, pose.bone(b).end, front, pair.bend);
        out[b.index()].blend = Some((arc, pair.weight));
        out[p.index()].blend = Some((arc, pair.weight));
    }
}

/// How one bone's art is carried on a frame: rigidly by its pose, then bent on its arc.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoneDeform {
    /// The bone's pose.
    pub pose: BonePose,
    /// The arc its art follows (its own, or its hyperextended pair's).
    pub arc: BoneArc,
    /// With a hyperextension blend: the pair's arc and its weight, mixed with `arc`.
    pub blend: Option<(BoneArc, f32)>,
    /// With S-bends ([`SolveOptions::sbend`](super::SolveOptions::sbend)): the curve the art follows instead of `arc`,
    /// through the same joints; `arc` still gives the chord that local points are read off.
    pub span: Option<CurveSpan>,
    /// With a rubber hose ([`SolveOptions::hose`](super::SolveOptions::hose)): this bone's
    /// share of its chain's hose, which the art follows instead of everything above.
    pub hose: Option<HoseSpan>,
}

impl BoneDeform {
    /// Maps a bone-local point (x along the bone, y across, setup units) to world, bent.
    #[must_use]
    pub fn map(&self, local: Vec2) -> Vec2 {
        self.map_frame(local).point
    }

    /// As [`BoneDeform::map`], with the arc's tangent and normal at the point.
    #[must_use]
    pub fn map_frame(&self, local: Vec2) -> ArcFrame {
        if let Some(hose) = &self.hose {
            return hose.frame(local);
        }
        let straight = self.pose.to_world(local);
        let own = match &self.span {
            None => self.arc.frame_of_world(straight),
            Some(span) => {
                let d = straight - self.arc.point(0.0, 0.0);
                span.frame(d.dot(self.arc.axis()), d.dot(self.arc.normal()))
            }
        };
        match self.blend {
            None => own,
            Some((pair, w)) => {
                let other = pair.frame_of_world(straight);
                let mix = |a: Vec2, b: Vec2| a.lerp(b, w).normalize_or(a);
                ArcFrame {
                    point: own.point.lerp(other.point, w),
                    tangent: mix(own.tangent, other.tangent),
                    normal: mix(own.normal, other.normal),
                }
            }
        }
    }
}

impl BoneDeform {
    /// The direction in which the bone's line is drawn at `local`, bent: the derivative of
    /// [`BoneDeform::map`] along the bone (not of unit length). On the bone's own arc it runs
    /// along the arc's tangent; a pair's arc, whose chord is not the bone's, carries the
    /// bone's direction as its mapping carries any (see [`BoneArc::carry`]).
    #[must_use]
    pub fn direction(&self, local: Vec2) -> Vec2 {
        if let Some(hose) = &self.hose {
            return hose.direction(local);
        }
        let straight = self.pose.to_world(local);
        let axis = self.pose.axis();
        let along = |arc: &BoneArc| arc.carry(straight, axis);
        let own = match &self.span {
            None => along(&self.arc),
            Some(span) => {
                let d = straight - self.arc.point(0.0, 0.0);
                span.frame(d.dot(self.arc.axis()), d.dot(self.arc.normal()))
                    .tangent
            }
        };
        match self.blend {
            None => own,
            Some((pair, w)) => own.lerp(along(&pair), w),
        }
    }
}

impl BoneArc {
    /// Where the arc mapping carries a direction `d` (world space, on the straight bone) at the
    /// point `straight`: its derivative there. Along the chord the mapping runs along the
    /// arc's tangent, `(R + v) k / L` times as fast (the arc is longer than its chord); across
    /// it, along the arc's normal at the same speed.
    #[must_use]
    pub fn carry(&self, straight: Vec2, d: Vec2) -> Vec2 {
        let j1 = self.point(0.0, 0.0);
        let (u, v) = (
            (straight - j1).dot(self.axis()),
            (straight - j1).dot(self.normal()),
        );
        let f = self.frame(u, v);
        let k = self.bend();
        // (R + v) k / L with R = L / (2 sin(k/2)), through sinc so that k = 0 gives 1.
        let speed = 1.0 / bend::sinc(0.5 * k) + v * k / self.length().max(f32::MIN_POSITIVE);
        d.dot(self.axis()) * speed * f.tangent + d.dot(self.normal()) * f.normal
    }

    /// Bends a point given in world space on the straight bone: its `(u, v)` are read off the
    /// chord, then mapped onto the arc.
    #[must_use]
    pub fn frame_of_world(&self, straight: Vec2) -> ArcFrame {
        let j1 = self.point(0.0, 0.0);
        let d = straight - j1;
        self.frame(d.dot(self.axis()), d.dot(self.normal()))
    }
}
