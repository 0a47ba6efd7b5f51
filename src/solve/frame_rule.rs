//! The rule of one frame, shared by a clip's solve and the real-time bender: every bendable
//! bone's bend from the pose of the frame and of the other sampled frame, with its child's
//! skew, its hinge and its hyperextended pair (`docs/bend-math.md`, steps 1 to 9 and
//! "Hyperextension").

use glam::Vec2;

use crate::anim::Pose;
use crate::bend::{self, BendParams, BendSolution, BoneMotion};
use crate::rig2d::{BoneId, MotionSpace, Rig};

use crate::smoothing::steady::pair_weight;

use super::options::BendTuning;

/// One bendable bone on one frame of a solved clip.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoneFrame {
    /// What the solve found; for a hyperextended pair, the pair's combined solution.
    pub solution: BendSolution,
    /// The bend drawn (radians): after smoothing and overrides.
    pub bend: f32,
    /// Whether the bone is half of a hyperextended pair on this frame.
    pub hyperextended: bool,
    /// With [`BendTuning::hyper_blend`], a hinge nearing its limit: how far its pair's one
    /// arc is blended in, and that arc's bend. `None` with the paper's hard switch.
    pub pair_blend: Option<PairBlend>,
}

/// A hinge on its way to hyperextension: the pair's combined arc, blended in by `weight`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairBlend {
    /// 0 (the bones' own arcs) to 1 (the pair's arc), a smoothstep over the blend range.
    pub weight: f32,
    /// The pair's combined bend (radians), computed as at the limit.
    pub bend: f32,
}

impl BoneFrame {
    /// A bone that did not move.
    pub const STILL: BoneFrame = BoneFrame {
        solution: BendSolution::STILL,
        bend: 0.0,
        hyperextended: false,
        pair_blend: None,
    };
}

/// The root whose translation [`MotionSpace::Root`] subtracts: the first bone.
fn motion_origin(pose: &Pose, space: MotionSpace) -> Vec2 {
    match space {
        MotionSpace::World => Vec2::ZERO,
        MotionSpace::Root => pose.bones.first().map_or(Vec2::ZERO, |b| b.start),
    }
}

/// Moves `pose` into `space`: unchanged in world space, the root's start subtracted in root space.
pub(crate) fn into_motion_space(pose: &mut Pose, space: MotionSpace) {
    let o = motion_origin(pose, space);
    if o != Vec2::ZERO {
        for b in &mut pose.bones {
            b.start -= o;
            b.end -= o;
        }
    }
}

/// The hinge partner of a bendable bone: its bendable parent, when the bone has a hinge limit.
pub(crate) fn hinge_parent(rig: &Rig, bone: BoneId) -> Option<(BoneId, f32)> {
    let limit = rig.bone(bone).bend()?.hinge_limit?;
    let parent = rig.bone(bone).parent()?;
    rig.bone(parent).bend()?;
    Some((parent, limit))
}

/// Whether the hinge at `bone`'s start, between `parent` and `bone`, is at or past `limit`.
fn pair_is_hyperextended(pose: &Pose, parent: BoneId, bone: BoneId, limit: f32, tolerance: f32) -> bool {
    let interior = bend::interior_angle(
        pose.bone(parent).start,
        pose.bone(bone).start,
        pose.bone(bone).end,
    );
    bend::is_hyperextended(interior, limit, tolerance)
}

/// Whether a bone with a hinge limit is at or past it in `pose`.
#[must_use]
pub fn hinge_is_hyperextended(rig: &Rig, pose: &Pose, bone: BoneId) -> bool {
    let Some((parent, limit)) = hinge_parent(rig, bone) else {
        return false;
    };
    pair_is_hyperextended(pose, parent, bone, limit, rig.global_bend().hinge_tolerance)
}

/// What the solve of one frame needs of one bendable bone, read from the rig once.
#[derive(Clone, Copy, Debug, PartialEq)]
struct BoneSetup {
    bone: BoneId,
    /// The bone's parameters; `fps` is set on each frame.
    params: BendParams,
    child: Option<BoneId>,
    /// The hinge partner and its limit, and the partner's column.
    hinge: Option<(BoneId, f32, Option<usize>)>,
}

impl BoneSetup {
    /// The bone's solution on a frame, from `start` (its own, or its pair's) to its end; see
    /// [`FrameSolver::solve_frame`] for `other` and `fps`.
    fn solve(&self, now: &Pose, other: Option<(&Pose, bool)>, fps: f32, start: Vec2) -> BendSolution {
        let Some((o, forward)) = other else {
            return BendSolution::STILL;
        };
        let end = now.bone(self.bone).end;
        let moved = o.bone(self.bone).end;
        // The solve reads motion as j2_next - j2: a backward difference is handed over as
        // the same step taken forward from j2.
        let j2_next = if forward { moved } else { end + (end - moved) };
        let motion = BoneMotion {
            j1: start,
            j2: end,
            j2_next,
            j3: self.child.map(|c| now.bone(c).end),
        };
        bend::solve(&motion, &BendParams { fps, ..self.params })
    }
}

/// One bendable bone on one frame in parts, for a smoothing that blends a hinge into its pair
/// over time ([`FrameSolver::solve_parts`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct FrameParts {
    /// The bone's own solution, at its limit too.
    pub(crate) own: BendSolution,
    /// For the lower bone of a hinge: the pair's combined solution, how far its arc is faded
    /// in by the hinge's angle ([`pair_weight`]), and the parent's cell.
    pub(crate) pair: Option<(BendSolution, f32, Option<usize>)>,
}

impl FrameParts {
    /// A bone that did not move.
    pub(crate) const STILL: FrameParts = FrameParts {
        own: BendSolution::STILL,
        pair: None,
    };
}

/// The bends of every bendable bone on one frame, from the pose of that frame and of the other
/// sampled frame: the frame rule of [`ClipBends::solve`] and of
/// [`RealtimeBender`](crate::realtime::RealtimeBender), kept in one place.
///
/// Holds no reference to the rig, so a real-time user can keep it per character.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct FrameSolver {
    bones: Vec<BoneId>,
    column: Vec<Option<usize>>,
    setups: Vec<BoneSetup>,
    hinge_tolerance: f32,
    hyper_blend: Option<f32>,
}

impl FrameSolver {
    /// Reads the bendable bones of `rig`, with its settings replaced where `tuning` says.
    pub(crate) fn new(rig: &Rig, tuning: &BendTuning) -> FrameSolver {
        let bones: Vec<BoneId> = rig.bendable_bones().collect();
        let mut column = vec![None; rig.bones().len()];
        for (k, b) in bones.iter().enumerate() {
            column[b.index()] = Some(k);
        }
        let setups = bones
            .iter()
            .map(|&b| {
                let settings = rig.bone(b).bend().expect("bendable");
                BoneSetup {
                    bone: b,
                    params: tuning.params(rig, settings),
                    child: settings.child,
                    hinge: hinge_parent(rig, b).map(|(p, limit)| (p, limit, column[p.index()])),
                }
            })
            .collect();
        FrameSolver {
            bones,
            column,
            setups,
            hinge_tolerance: rig.global_bend().hinge_tolerance,
            hyper_blend: tuning.hyper_blend.filter(|r| *r > 0.0),
        }
    }

    /// On one frame's cells after smoothing: a hyperextended pair is drawn on one arc with the
    /// lower bone's bend, so its parent reports that same bend rather than its own series'.
    pub(crate) fn share_pair_bends(&self, cells: &mut [BoneFrame]) {
        for (k, setup) in self.setups.iter().enumerate() {
            // Only where the parent holds this pair's cell: in a chain of hinges a parent may
            // hold its own parent's pair instead.
            if let Some((_, _, Some(pk))) = setup.hinge
                && cells[k].hyperextended
                && cells[pk].solution == cells[k].solution
            {
                cells[pk].bend = cells[k].bend;
            }
        }
    }

    /// The bendable bones, parents first: the order of the cells of [`FrameSolver::solve_frame`].
    pub(crate) fn bones(&self) -> &[BoneId] {
        &self.bones
    }

    /// Which cell holds a bone, indexed by bone (`None` for a bone that does not bend).
    pub(crate) fn column(&self) -> &[Option<usize>] {
        &self.column
    }

    /// Solves one frame into `out` (one cell per bendable bone, in [`FrameSolver::bones`] order).
    ///
    /// `other` is the pose of the other sampled frame and whether it comes after `now` (a
    /// forward difference); `None` leaves every bone still. `fps` turns one frame's motion into
    /// a speed. Both poses must already be in the chosen motion space. A hyperextended pair is
    /// solved as one bone from the parent's start, and its cell replaces the parent's own.
    pub(crate) fn solve_frame(
        &self,
        now: &Pose,
        other: Option<(&Pose, bool)>,
        fps: f32,
        out: &mut [BoneFrame],
    ) {
        assert_eq!(
            out.len(),
            self.setups.len(),
            "solve_frame: one cell per bendable bone"
        );
        for (k, setup) in self.setups.iter().enumerate() {
            let b = setup.bone;
            let hyper = setup
                .hinge
                .filter(|&(p, limit, _)| pair_is_hyperextended(now, p, b, limit, self.hinge_tolerance));
            let solve_from = |start: Vec2| setup.solve(now, other, fps, start);
            let start = hyper.map_or(now.bone(b).start, |(p, _, _)| now.bone(p).start);
            let solution = solve_from(start);
            let mut cell = BoneFrame {
                solution,
                bend: solution.bend,
                hyperextended: hyper.is_some(),
                pair_blend: None,
            };
            // Short of the limit, within the blend range: the pair's arc fades in.
            if let (None, Some(range), Some((p, limit, pk))) = (hyper, self.hyper_blend, setup.hinge) {
                let interior = bend::interior_angle(now.bone(p).start, now.bone(b).start, now.bone(b).end);
                let x = ((interior - (limit - self.hinge_tolerance - range)) / range).clamp(0.0, 1.0);
                let weight = x * x * (3.0 - 2.0 * x);
                if weight > 0.0 {
                    let pair = PairBlend {
                        weight,
                        bend: solve_from(now.bone(p).start).bend,
                    };
                    cell.pair_blend = Some(pair);
                    if let Some(pk) = pk {
                        out[pk].pair_blend = Some(pair);
                    }
                }
            }
            out[k] = cell;
            // Parents come first, so the pair's bend replaces the parent's own.
            if let Some((_, _, Some(pk))) = hyper {
                out[pk] = cell;
            }
        }
    }
}

impl FrameSolver {
    /// As [`FrameSolver::solve_frame`], in parts: every bone's own solution, at its hinge's
    /// limit too, and for every hinge its pair's solution and weight, on every frame.
    pub(crate) fn solve_parts(
        &self,
        now: &Pose,
        other: Option<(&Pose, bool)>,
        fps: f32,
        out: &mut [FrameParts],
    ) {
        assert_eq!(
            out.len(),
            self.setups.len(),
            "solve_parts: one cell per bendable bone"
        );
        for (setup, cell) in self.setups.iter().zip(out.iter_mut()) {
            let b = setup.bone;
            let own = setup.solve(now, other, fps, now.bone(b).start);
            let pair = setup.hinge.map(|(p, limit, pk)| {
                let (j0, j1, j2) = (now.bone(p).start, now.bone(b).start, now.bone(b).end);
                let weight = pair_weight(bend::interior_angle(j0, j1, j2), limit, self.hinge_tolerance);
                (setup.solve(now, other, fps, j0), weight, pk)
            });
            *cell = FrameParts { own, pair };
        }
    }
}
