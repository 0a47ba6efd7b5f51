//! Shapes beyond the paper's one arc per bone, applied to a frame's deformers after the solve
//! (options the paper names as future work in its section 7): S- and C-bends across limb
//! chains, the torso bent along the line of action, and the rigid art at a bent limb's end
//! turned with it. None changes a bend or moves a joint; with all off the deformers are the
//! paper's.

use glam::Vec2;

use crate::anim::{BonePose, Pose};
use crate::bend::BoneArc;
use crate::line_of_action::{LineOfAction, line_from, spine_chain, support_weights};
use crate::rig2d::{BoneId, Rig};
use crate::sbend::bone_span;

use super::deform::BoneDeform;
use super::frame_rule::BoneFrame;
use super::options::SolveOptions;

/// Which shapes beyond the paper's arcs a frame's deformers get. `Default`: none.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Shaping {
    /// S- and C-bends across limb chains ([`apply_sbends`]).
    pub sbend: bool,
    /// The spine bent along the line of action ([`bend_torso`]).
    pub bend_torso: bool,
    /// A hand or a shoe turned by its bent limb's end tangent ([`turn_end_art`]).
    pub follow_ends: bool,
}

impl Shaping {
    /// The shaping `options` ask for: none for a straight solve, which draws every bone
    /// as its bare chord.
    #[must_use]
    pub fn of(options: &SolveOptions) -> Shaping {
        if options.straight {
            Shaping::default()
        } else {
            Shaping {
                sbend: options.sbend,
                bend_torso: options.bend_torso,
                follow_ends: options.follow_ends,
            }
        }
    }

    /// Reshapes the deformers of one frame (built by
    /// [`deformers_into`](super::deformers_into) from the same `pose` and `cell`): the
    /// shapes, then the end art.
    pub fn apply(
        &self,
        rig: &Rig,
        pose: &Pose,
        cell: impl Fn(BoneId) -> Option<BoneFrame>,
        out: &mut [BoneDeform],
    ) {
        self.apply_shapes(rig, pose, cell, out);
        self.apply_ends(rig, pose, out);
    }

    /// The shapes of [`Shaping::apply`] without the end art: the torso and the S-bends.
    pub fn apply_shapes(
        &self,
        rig: &Rig,
        pose: &Pose,
        cell: impl Fn(BoneId) -> Option<BoneFrame>,
        out: &mut [BoneDeform],
    ) {
        if self.bend_torso {
            bend_torso(rig, pose, out);
        }
        if self.sbend {
            apply_sbends(rig, pose, cell, out);
        }
    }

    /// The end art of [`Shaping::apply`], last: it reads the limbs' curves as the shapes (and
    /// any hoses laid since) leave them.
    pub fn apply_ends(&self, rig: &Rig, pose: &Pose, out: &mut [BoneDeform]) {
        if self.follow_ends {
            turn_end_art(rig, pose, out);
        }
    }
}

/// The bendable child a bendable bone's curve continues into: its `child` when that bends,
/// else its one bendable child. `None` for a bone that does not bend or has no such child.
fn bendable_child(rig: &Rig, bone: BoneId) -> Option<BoneId> {
    let settings = rig.bone(bone).bend()?;
    if let Some(c) = settings.child
        && rig.bone(c).bend().is_some()
    {
        return Some(c);
    }
    let mut bendable = rig
        .bone(bone)
        .children()
        .iter()
        .copied()
        .filter(|&c| rig.bone(c).bend().is_some());
    match (bendable.next(), bendable.next()) {
        (Some(c), None) => Some(c),
        _ => None,
    }
}

/// The limb chains of `rig` as (bone, its bendable child) pairs, parents first: the joints
/// an S-bend makes smooth. A chain of three bendable bones gives two pairs.
#[must_use]
pub fn sbend_chains(rig: &Rig) -> Vec<(BoneId, BoneId)> {
    rig.bendable_bones()
        .filter_map(|b| bendable_child(rig, b).map(|c| (b, c)))
        .collect()
}

/// Gives every bone of a limb chain a [`CurveSpan`](crate::sbend::CurveSpan) through its
/// joints, from its arc and its neighbours' arcs ([`bone_span`]): the chain is drawn as one
/// curve with one tangent at each inner joint, an S where the bones bend opposite ways and a
/// C where they bend alike. Joints stay where `pose` puts them.
///
/// A joint is made smooth only where the child starts at its parent's end, and never on a
/// hyperextended pair (already one arc from the parent's start to the child's end).
pub fn apply_sbends(
    rig: &Rig,
    pose: &Pose,
    cell: impl Fn(BoneId) -> Option<BoneFrame>,
    out: &mut [BoneDeform],
) {
    let hyper = |b: BoneId| cell(b).is_some_and(|c| c.hyperextended);
    // (parent, child) joints to make smooth.
    let joints: Vec<(BoneId, BoneId)> = sbend_chains(rig)
        .into_iter()
        .filter(|&(p, c)| {
            let (pp, cp) = (pose.bone(p), pose.bone(c));
            let reach = pp.length() + cp.length();
            !hyper(p) && !hyper(c) && pp.end.distance(cp.start) <= 1e-4 * reach.max(1e-3)
        })
        .collect();
    let spans: Vec<(BoneId, crate::sbend::CurveSpan)> = rig
        .bone_ids()
        .filter_map(|b| {
            let before = joints.iter().find(|j| j.1 == b).map(|j| &out[j.0.index()].arc);
            let after = joints.iter().find(|j| j.0 == b).map(|j| &out[j.1.index()].arc);
            (before.is_some() || after.is_some()).then(|| (b, bone_span(&out[b.index()].arc, before, after)))
        })
        .collect();
    for (b, span) in spans {
        out[b.index()].span = Some(span);
    }
}

/// How soft the choice of the supporting foot is for [`bend_torso`], as a fraction of the
/// spine's setup length: feet whose heights differ by this much share the weight e to 1.
pub const SUPPORT_SOFTNESS: f32 = 0.05;

/// The bend [`bend_torso`] gives each bone of the spine on `pose`: `(bone, bend)` for every
/// spine bone but the top one, in spine order. Empty when the pose has no line of action.
///
/// Each bone's arc turns as the line of action turns between its joints
/// ([`turn_between`](crate::line_of_action::LineOfAction::turn_between)). The line stands on
/// the lowest foot, which changes from one frame to the next where the feet pass each other:
/// the turn is the mean over the lines standing on each foot, weighted by
/// [`support_weights`] (softness [`SUPPORT_SOFTNESS`] of the spine's length), so the torso
/// does not flip when the support passes to the other foot.
#[must_use]
pub fn torso_bends(rig: &Rig, pose: &Pose) -> Vec<(BoneId, f32)> {
    let spine = spine_chain(rig);
    let length: f32 = spine.iter().map(|&b| rig.bone(b).length()).sum();
    let weights = support_weights(rig, pose, SUPPORT_SOFTNESS * length.max(1e-3));
    let lines: Vec<(LineOfAction, f32)> = weights
        .iter()
        .filter_map(|&(foot, w)| line_from(rig, pose, foot).map(|l| (l, w)))
        .collect();
    if lines.is_empty() {
        return Vec::new();
    }
    let total: f32 = lines.iter().map(|l| l.1).sum();
    spine
        .iter()
        .take(spine.len().saturating_sub(1))
        .filter(|&&b| rig.bone(b).bend().is_none())
        .map(|&b| {
            let bp = pose.bone(b);
            let turn: f32 = lines
                .iter()
                .map(|(l, w)| w * l.turn_between(bp.start, bp.end))
                .sum::<f32>()
                / total;
            // A bone that does not bend has front +1: its arc turns by minus its bend.
            (b, -turn)
        })
        .collect()
}

/// Bends the spine's bones along the line of action of `pose` (see [`torso_bends`]): every
/// bone of the spine but the top one (the head, whose art is drawn rigid), on the same arc
/// mapping as the limbs. The joints stay; nothing changes when the pose has no line.
pub fn bend_torso(rig: &Rig, pose: &Pose, out: &mut [BoneDeform]) {
    for (b, bend) in torso_bends(rig, pose) {
        let bp = pose.bone(b);
        out[b.index()].arc = BoneArc::new(bp.start, bp.end, 1.0, bend);
    }
}

/// A turn smaller than this (radians) is rounding, not a bend: the art is left as it is.
const MIN_TURN: f32 = 1e-5;

/// The turn at the end of a bent limb that the rigid art of `bone` follows, and the joint it
/// turns about: for a bone that does not bend, the nearest bendable ancestor's drawn curve at
/// its end, measured from its chord, where the bones between start at that end. `None` where
/// the bone bends, hangs from no bendable bone, starts elsewhere, or the limb does not turn.
fn end_turn(rig: &Rig, pose: &Pose, bone: BoneId, out: &[BoneDeform]) -> Option<(Vec2, f32, Vec2)> {
    let mut child = bone;
    loop {
        if rig.bone(child).bend().is_some() {
            return None;
        }
        let parent = rig.bone(child).parent()?;
        if rig.bone(parent).bend().is_none() {
            child = parent;
            continue;
        }
        let (pp, joint) = (pose.bone(parent), pose.bone(child).start);
        if pp.end.distance(joint) > 1e-4 * pp.length().max(1e-3) {
            return None;
        }
        let d = &out[parent.index()];
        let tangent = d.direction(Vec2::new(rig.bone(parent).length(), 0.0));
        let turn = pp.axis().angle_to(tangent);
        // A hose's end is the joint, or short of it when clamped: the art hangs from it.
        let shift = d
            .hose
            .map_or(Vec2::ZERO, |h| h.curve.at(h.curve.length()).0 - joint);
        return (turn.abs() > MIN_TURN || shift != Vec2::ZERO).then_some((joint, turn, shift));
    }
}

/// Turns the rigid art at the end of each bent limb, a hand or a shoe (a bone that does not
/// bend, with its children), about the joint it hangs from by the angle the limb's drawn curve
/// turns there from its chord: half the bend, on the paper's arc. The wrist and the ankle then
/// meet the limb without a kink at large bends. The joint stays where the skeleton puts it;
/// the art's far end moves with the turn.
pub fn turn_end_art(rig: &Rig, pose: &Pose, out: &mut [BoneDeform]) {
    for b in rig.bone_ids() {
        let Some((joint, turn, shift)) = end_turn(rig, pose, b, out) else {
            continue;
        };
        if !turn.is_finite() || !shift.is_finite() {
            continue;
        }
        let spin = Vec2::from_angle(turn);
        let bp = pose.bone(b);
        let (start, end) = (
            joint + shift + spin.rotate(bp.start - joint),
            joint + shift + spin.rotate(bp.end - joint),
        );
        let d = &mut out[b.index()];
        d.pose = BonePose {
            start,
            end,
            angle: bp.angle + turn,
            stretch: bp.stretch,
        };
        d.arc = BoneArc::new(start, end, 1.0, 0.0);
    }
}
