//! The bends of a whole clip: the frame rules, hyperextension, smoothing and manual overrides
//! of `docs/bend-math.md`, in its order: bends, then smoothing, then overrides.

use glam::Vec2;

use crate::anim::{self, BonePose, Pose};
use crate::bend::{self, ArcFrame, BendParams, BendSolution, BoneArc, BoneMotion, Curve};
use crate::rig2d::{BoneId, ClipId, MotionSpace, Rig, Smoothing};
use crate::sbend::CurveSpan;
use crate::steady as steady_math;

mod shape;
mod steady;

pub use shape::{SUPPORT_SOFTNESS, Shaping, apply_sbends, bend_torso, sbend_chains, torso_bends};

/// Choices that change a solve from the rig's own settings. `Default` keeps the rig's.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SolveOptions {
    /// Replaces every bone's `b_max` (radians); `Some(0.0)` draws the animation straight.
    pub b_max: Option<f32>,
    /// Replaces every bone's `v_max`.
    pub v_max: Option<f32>,
    /// Replaces the rig's motion space.
    pub motion_space: Option<MotionSpace>,
    /// Replaces the rig's smoothing.
    pub smoothing: Option<Smoothing>,
    /// Replaces the rig's interpolation curve.
    pub curve: Option<Curve>,
    /// Measure motion from the previous frame (`t-1 -> t`) on every frame, as a game must.
    pub causal: bool,
    /// Every bend 0: the same animation, unbent.
    pub straight: bool,
    /// Blends a hinge into its hyperextended pair over this many radians before the limit,
    /// instead of the paper's hard switch at the limit. `None`: the paper's switch.
    pub hyper_blend: Option<f32>,
    /// Draws each limb chain (a bendable bone whose child bends) as one S- or C-shaped curve
    /// with one tangent at the middle joint, shaped by the bones' bends (see [`Shaping`]).
    /// Changes what is drawn, not the bends. `false`: the paper's one arc per bone.
    pub sbend: bool,
    /// Bends the spine's bones (all but the top one) along the line of action of each frame
    /// (see [`bend_torso`]). `false`: the spine drawn rigid, as in the paper.
    pub bend_torso: bool,
}

/// One bendable bone on one frame of a solved clip.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoneFrame {
    /// What the solve found; for a hyperextended pair, the pair's combined solution.
    pub solution: BendSolution,
    /// The bend drawn (radians): after smoothing and overrides.
    pub bend: f32,
    /// Whether the bone is half of a hyperextended pair on this frame.
    pub hyperextended: bool,
    /// With [`SolveOptions::hyper_blend`], a hinge nearing its limit: how far its pair's one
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

/// The solved bends of one clip: every bendable bone on every frame `0..frames`.
#[derive(Clone, Debug, PartialEq)]
pub struct ClipBends {
    clip: ClipId,
    frames: usize,
    bones: Vec<BoneId>,
    column: Vec<Option<usize>>,
    data: Vec<BoneFrame>,
    shaping: Shaping,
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
fn hinge_parent(rig: &Rig, bone: BoneId) -> Option<(BoneId, f32)> {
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
    /// in by the hinge's angle ([`steady_math::pair_weight`]), and the parent's cell.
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
    /// Reads the bendable bones of `rig`, with `b_max` and `v_max` replaced where given.
    pub(crate) fn new(rig: &Rig, b_max: Option<f32>, v_max: Option<f32>, curve: Curve) -> FrameSolver {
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
                    params: BendParams {
                        b_max: b_max.unwrap_or(settings.b_max),
                        v_max: v_max.unwrap_or(settings.v_max),
                        alpha: settings.alpha,
                        child_bias: settings.child_bias,
                        front: settings.front,
                        fps: rig.fps(),
                        curve,
                    },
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
            hyper_blend: None,
        }
    }

    /// Blends hinges into their pairs over `range` radians before the limit (see
    /// [`SolveOptions::hyper_blend`]).
    pub(crate) fn with_hyper_blend(mut self, range: Option<f32>) -> FrameSolver {
        self.hyper_blend = range.filter(|r| *r > 0.0);
        self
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
                let weight =
                    steady_math::pair_weight(bend::interior_angle(j0, j1, j2), limit, self.hinge_tolerance);
                (setup.solve(now, other, fps, j0), weight, pk)
            });
            *cell = FrameParts { own, pair };
        }
    }
}

impl ClipBends {
    /// Solves `clip` of `rig` with `options`.
    ///
    /// It keeps three poses and one cell per frame and bendable bone: the loader bounds
    /// frames x bones of every clip by [`Limits::max_bone_frames`](crate::Limits), so any
    /// loaded rig solves within it. Every bend is finite and at most [`bend::MAX_BEND`].
    #[must_use]
    pub fn solve(rig: &Rig, clip: ClipId, options: &SolveOptions) -> ClipBends {
        let c = rig.clip(clip);
        let frames = c.frames() as usize;
        let looping = c.looping();
        let space = options.motion_space.unwrap_or(rig.global_bend().motion_space);
        let curve = options.curve.unwrap_or(rig.global_bend().curve);
        let solver =
            FrameSolver::new(rig, options.b_max, options.v_max, curve).with_hyper_blend(options.hyper_blend);
        let nb = solver.bones().len();

        // frames x bendable bones is within the rig's `max_bone_frames`, checked on loading.
        let mut data = vec![BoneFrame::STILL; frames * nb];
        let smoothing = options.smoothing.unwrap_or(rig.global_bend().smoothing);
        if let Smoothing::Steady(s) = smoothing {
            // Smoothed as it is solved: its filters act before the frame rule and between the
            // bones of a hinge, not on each bone's finished series.
            steady::solve_clip(rig, clip, space, &solver, s, options.causal, &mut data);
        } else {
            solve_frames(rig, clip, space, &solver, options.causal, &mut data);
        }
        if options.straight {
            for cell in &mut data {
                cell.bend = 0.0;
                if let Some(pair) = &mut cell.pair_blend {
                    pair.bend = 0.0;
                }
            }
        }
        if !matches!(smoothing, Smoothing::Steady(_)) {
            let mut series = vec![0.0f32; frames];
            let mut smoothed = vec![0.0f32; frames];
            for k in 0..nb {
                for t in 0..frames {
                    series[t] = data[t * nb + k].bend;
                }
                smooth(smoothing, &series, looping, rig.fps(), &mut smoothed);
                for t in 0..frames {
                    data[t * nb + k].bend = smoothed[t];
                }
            }
        }
        let bones = solver.bones().to_vec();
        if !options.straight {
            for (k, &b) in bones.iter().enumerate() {
                let o = c.bend_override(b);
                if o.is_empty() {
                    continue;
                }
                for t in 0..frames {
                    let cell = &mut data[t * nb + k];
                    cell.bend = apply_override(o, cell.bend, t as f32, c.frames() as f32, looping);
                }
            }
        }
        for row in data.chunks_mut(nb.max(1)) {
            solver.share_pair_bends(row);
        }
        // What is drawn: within the arc's range (overrides may add past it), never NaN (the
        // options come from the API unchecked).
        for cell in &mut data {
            cell.bend = if cell.bend.is_nan() {
                0.0
            } else {
                cell.bend.clamp(-bend::MAX_BEND, bend::MAX_BEND)
            };
        }
        ClipBends {
            clip,
            frames,
            bones,
            column: solver.column().to_vec(),
            data,
            shaping: Shaping::of(options),
        }
    }

    /// The shapes beyond the paper's arcs that [`ClipBends::deformers_into`] applies.
    #[must_use]
    pub fn shaping(&self) -> Shaping {
        self.shaping
    }

    /// The clip solved.
    #[must_use]
    pub fn clip(&self) -> ClipId {
        self.clip
    }

    /// Frames solved: the clip's length.
    #[must_use]
    pub fn frames(&self) -> usize {
        self.frames
    }

    /// The bendable bones, parents first.
    #[must_use]
    pub fn bones(&self) -> &[BoneId] {
        &self.bones
    }

    /// One bone on one frame (`None` for a bone that does not bend or a frame out of range).
    #[must_use]
    pub fn get(&self, frame: usize, bone: BoneId) -> Option<&BoneFrame> {
        let k = (*self.column.get(bone.index())?)?;
        (frame < self.frames).then(|| &self.data[frame * self.bones.len() + k])
    }

    /// The drawn bend of a bone on a frame; 0 for a bone that does not bend.
    #[must_use]
    pub fn bend(&self, frame: usize, bone: BoneId) -> f32 {
        self.get(frame, bone).map_or(0.0, |c| c.bend)
    }

    /// One bone's drawn bends over the clip.
    #[must_use]
    pub fn series(&self, bone: BoneId) -> Vec<f32> {
        (0..self.frames).map(|t| self.bend(t, bone)).collect()
    }

    /// How each bone's art is carried on `frame`, given the pose of that frame in world space.
    #[must_use]
    pub fn deformers(&self, rig: &Rig, pose: &Pose, frame: usize) -> Vec<BoneDeform> {
        let mut out = Vec::with_capacity(pose.bones.len());
        self.deformers_into(rig, pose, frame, &mut out);
        out
    }

    /// [`ClipBends::deformers`] into a caller-owned vector, with the clip's [`Shaping`].
    pub fn deformers_into(&self, rig: &Rig, pose: &Pose, frame: usize, out: &mut Vec<BoneDeform>) {
        let cell = |b| self.get(frame, b).copied();
        deformers_into(rig, pose, cell, out);
        self.shaping.apply(rig, pose, cell, out);
    }
}

/// The paper's frame rule over a clip into `data` (frames x bendable bones, row by row): a
/// forward difference on every frame, the last frame of a clip that does not loop taking the
/// step before it; `causal`, a backward difference on every frame.
fn solve_frames(
    rig: &Rig,
    clip: ClipId,
    space: MotionSpace,
    solver: &FrameSolver,
    causal: bool,
    data: &mut [BoneFrame],
) {
    let c = rig.clip(clip);
    let (frames, looping) = (c.frames() as i64, c.looping());
    let nb = solver.bones().len();
    // Poses in the chosen motion space, three at a time (frames t-1, t, t+1): memory
    // stays one rig's worth whatever the clip's length.
    let sample = |t: i64, out: &mut Pose| {
        anim::sample_into(rig, Some(clip), t as f32, out);
        into_motion_space(out, space);
    };
    let (mut before, mut current, mut after) = (Pose::default(), Pose::default(), Pose::default());
    sample(-1, &mut before);
    sample(0, &mut current);
    for t in 0..frames {
        sample(t + 1, &mut after);
        // The other sampled frame, and whether it comes after (forward difference).
        let other = if causal {
            (looping || t > 0).then_some((&before, false))
        } else if looping || t + 1 < frames {
            Some((&after, true))
        } else if t > 0 {
            Some((&before, false))
        } else {
            None
        };
        let row = t as usize * nb;
        solver.solve_frame(&current, other, rig.fps(), &mut data[row..row + nb]);
        // Move the window on: t-1 <- t <- t+1.
        std::mem::swap(&mut before, &mut current);
        std::mem::swap(&mut current, &mut after);
    }
}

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
    /// With S-bends ([`SolveOptions::sbend`]): the curve the art follows instead of `arc`,
    /// through the same joints; `arc` still gives the chord that local points are read off.
    pub span: Option<CurveSpan>,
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

impl BoneArc {
    /// Bends a point given in world space on the straight bone: its `(u, v)` are read off the
    /// chord, then mapped onto the arc.
    #[must_use]
    pub fn frame_of_world(&self, straight: Vec2) -> ArcFrame {
        let j1 = self.point(0.0, 0.0);
        let d = straight - j1;
        self.frame(d.dot(self.axis()), d.dot(self.normal()))
    }
}

/// Smooths one bone's bends over a clip with `smoothing` into `out`.
pub fn smooth(smoothing: Smoothing, bends: &[f32], looping: bool, fps: f32, out: &mut [f32]) {
    let n = bends.len();
    match smoothing {
        Smoothing::None => out.copy_from_slice(bends),
        Smoothing::Paper => bend::smooth_paper_into(bends, looping, out),
        // A sigma of 0 (or NaN) has no window: the bends as they are.
        Smoothing::Gaussian { sigma } if sigma.is_nan() || sigma <= 0.0 => out.copy_from_slice(bends),
        Smoothing::Gaussian { sigma } => {
            // A window wider than the clip is cut at its length: a bound on the work (and on
            // `d * d`) for any sigma; the smoothing's sigma of a few frames is far below it.
            let radius = ((3.0 * sigma).ceil() as i64).min(n as i64);
            for (t, slot) in out.iter_mut().enumerate() {
                let (mut sum, mut weight) = (0.0, 0.0);
                for d in -radius..=radius {
                    let i = t as i64 + d;
                    let i = if looping {
                        i.rem_euclid(n as i64)
                    } else if i < 0 || i >= n as i64 {
                        continue;
                    } else {
                        i
                    };
                    let w = (-(d * d) as f32 / (2.0 * sigma * sigma)).exp();
                    sum += w * bends[i as usize];
                    weight += w;
                }
                *slot = sum / weight;
            }
        }
        // What the steady smoothing does to a finished series: its guard (the clip's solve
        // runs the rest before the frame rule).
        Smoothing::Steady(_) => steady_math::guard_clip(bends, looping, fps, out),
        Smoothing::Spring { half_life } => {
            let mut spring = SpringFollower::new(half_life);
            let dt = 1.0 / fps;
            // A looping clip runs one cycle first so the second starts warm.
            if looping {
                for &b in bends {
                    spring.step(b, dt);
                }
            } else if let Some(&first) = bends.first() {
                spring.reset(first);
            }
            for (slot, &b) in out.iter_mut().zip(bends) {
                *slot = spring.step(b, dt);
            }
        }
    }
}

/// `omega * dt` past which a spring step lands on its target.
const SPRING_SETTLED: f32 = 60.0;

/// A critically damped spring that follows a target; causal, for real-time use.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpringFollower {
    omega: f32,
    value: f32,
    velocity: f32,
}

impl SpringFollower {
    /// A follower that closes half the gap to a still target in `half_life` seconds.
    #[must_use]
    pub fn new(half_life: f32) -> SpringFollower {
        // (1 + x) e^-x = 1/2 at x = 1.678...: the critically damped step response.
        SpringFollower {
            omega: 1.678_347 / half_life.max(1e-6),
            value: 0.0,
            velocity: 0.0,
        }
    }

    /// Jumps to `value` at rest.
    pub fn reset(&mut self, value: f32) {
        self.value = value;
        self.velocity = 0.0;
    }

    /// The current value.
    #[must_use]
    pub fn value(&self) -> f32 {
        self.value
    }

    /// Advances by `dt` seconds toward `target` (exact for a target held over the step).
    pub fn step(&mut self, target: f32, dt: f32) -> f32 {
        let x = self.value - target;
        let settling = self.omega * dt;
        if settling.is_nan() || settling > SPRING_SETTLED {
            // A step this long leaves e^-(omega dt) below 1e-26: the spring has settled. (The
            // formula below would multiply an overflowing `j * dt` by a zero.)
            self.value = target;
            self.velocity = 0.0;
            return self.value;
        }
        let e = (-self.omega * dt).exp();
        let j = self.velocity + self.omega * x;
        self.value = target + (x + j * dt) * e;
        self.velocity = (self.velocity - self.omega * j * dt) * e;
        self.value
    }
}

fn apply_override(o: &crate::rig2d::BendOverride, bend: f32, t: f32, frames: f32, looping: bool) -> f32 {
    let mut b = bend;
    if let (Some(first), Some(last)) = (o.replace.first(), o.replace.last())
        && t >= first.frame
        && t <= last.frame
        && let Some(r) = anim::evaluate(&o.replace, t, frames, false)
    {
        b = r;
    }
    if let Some(s) = anim::evaluate(&o.scale, t, frames, looping) {
        b *= s;
    }
    if let Some(a) = anim::evaluate(&o.add, t, frames, looping) {
        b += a;
    }
    b
}

/// How a bone's bend behaves over one cycle: what the closing notes and the README quote.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BendStats {
    /// Mean |bend|, radians.
    pub mean_abs: f32,
    /// Largest |bend|, radians.
    pub max_abs: f32,
    /// Frames whose bend has the opposite sign of the next frame's (wrapping on a loop).
    pub sign_flips: usize,
    /// Sign flips where both bends are at least [`BendStats::VISIBLE`]: the pops an eye catches.
    pub visible_flips: usize,
    /// Largest `|bend[t+1] - bend[t]|`, radians (wrapping on a loop).
    pub max_jump: f32,
}

impl BendStats {
    /// The smallest bend that counts toward [`BendStats::visible_flips`]: 2 degrees.
    pub const VISIBLE: f32 = 2.0 * std::f32::consts::PI / 180.0;

    /// The statistics of one series.
    #[must_use]
    pub fn of(series: &[f32], looping: bool) -> BendStats {
        let n = series.len();
        let mut stats = BendStats {
            mean_abs: 0.0,
            max_abs: 0.0,
            sign_flips: 0,
            visible_flips: 0,
            max_jump: 0.0,
        };
        if n == 0 {
            return stats;
        }
        for (t, &b) in series.iter().enumerate() {
            stats.mean_abs += b.abs() / n as f32;
            stats.max_abs = stats.max_abs.max(b.abs());
            let next = if t + 1 < n {
                series[t + 1]
            } else if looping && n > 1 {
                series[0]
            } else {
                continue;
            };
            if b * next < 0.0 {
                stats.sign_flips += 1;
                if b.abs() >= Self::VISIBLE && next.abs() >= Self::VISIBLE {
                    stats.visible_flips += 1;
                }
            }
            stats.max_jump = stats.max_jump.max((next - b).abs());
        }
        stats
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spring_settles_on_a_held_target() {
        let mut s = SpringFollower::new(0.05);
        for _ in 0..200 {
            s.step(1.0, 1.0 / 60.0);
        }
        assert!((s.value() - 1.0).abs() < 1e-4);
    }

    #[test]
    fn spring_half_life_is_what_it_says() {
        let mut s = SpringFollower::new(0.1);
        s.step(1.0, 0.1);
        assert!((s.value() - 0.5).abs() < 1e-3, "{}", s.value());
    }

    #[test]
    fn gaussian_keeps_a_constant_and_wraps() {
        let mut out = [0.0; 5];
        smooth(Smoothing::GAUSSIAN, &[2.0; 5], true, 24.0, &mut out);
        assert!(out.iter().all(|v| (v - 2.0).abs() < 1e-5));
        smooth(
            Smoothing::GAUSSIAN,
            &[1.0, 0.0, 0.0, 0.0, 0.0],
            true,
            24.0,
            &mut out,
        );
        assert!((out[1] - out[4]).abs() < 1e-6, "wraps symmetrically: {out:?}");
    }

    #[test]
    fn stats_count_flips_across_the_loop() {
        let s = BendStats::of(&[0.1, 0.2, -0.1, -0.2], true);
        assert_eq!(s.sign_flips, 2);
        assert!((s.max_abs - 0.2).abs() < 1e-6);
        let s = BendStats::of(&[0.1, 0.2, -0.1, -0.2], false);
        assert_eq!(s.sign_flips, 1);
        assert_eq!(s.visible_flips, 1);
        let s = BendStats::of(&[0.1, -0.01, 0.1], false);
        assert_eq!((s.sign_flips, s.visible_flips), (2, 0));
    }
}
