//! The steady smoothing of a clip or a game loop: each end joint's motion filtered before the
//! frame rule, each hinge faded into its pair's arc over a band of angles and a few frames,
//! and every bend guarded ([`crate::smoothing::steady`] has the pieces and says why each is
//! there).
//!
//! A hinge's two bones each keep their own series, bent toward the pair's as its arc fades
//! in: at the limit both follow the pair's bend, and leaving it they start from it. Each bone
//! reports the bend of its own arc; the pair's arc, into which both bones' art is blended by
//! [`PairBlend::weight`], has the lower bone's bend, and at a weight of 1 the lower bone is
//! [`BoneFrame::hyperextended`].

use glam::Vec2;

use crate::anim::{self, Pose};
use crate::rig2d::{ClipId, MotionSpace, Rig};
use crate::smoothing::steady::{self, MotionFollower, Steady};

use super::frame_rule::{BoneFrame, FrameParts, FrameSolver, PairBlend, into_motion_space};
use super::memory::{SolveMemoryError, filled};

/// Each bone's target on one frame: its own bend, bent toward its hinge's pair bend by the
/// pair's weight (the lower bone by its own hinge, then the parent by its child's).
fn targets(parts: &[FrameParts], weights: &[f32], out: &mut [f32]) {
    for (k, p) in parts.iter().enumerate() {
        out[k] = p.own.bend;
    }
    for (k, p) in parts.iter().enumerate() {
        if let Some((pair, _, parent)) = p.pair {
            let w = weights[k];
            out[k] += w * (pair.bend - out[k]);
            if let Some(pk) = parent {
                out[pk] += w * (pair.bend - out[pk]);
            }
        }
    }
}

/// The cells of one frame from its parts, weights and guarded bends: each bone's own solution
/// and bend, and where a hinge's weight is above 0 the pair's arc blended into both of its
/// bones with the lower bone's bend. At a weight of 1 the lower bone is marked hyperextended:
/// both bones are then drawn on the pair's one arc alone, as the paper draws a pair at its
/// limit. The parent still reports the bend of its own arc, which its guard keeps continuous
/// (within a few degrees of the pair's there, as it follows the pair's bend).
fn cells(parts: &[FrameParts], weights: &[f32], bends: &[f32], out: &mut [BoneFrame]) {
    for (k, p) in parts.iter().enumerate() {
        out[k] = BoneFrame {
            solution: p.own,
            bend: bends[k],
            hyperextended: false,
            pair_blend: None,
        };
    }
    for (k, p) in parts.iter().enumerate() {
        if let Some((_, _, parent)) = p.pair
            && weights[k] > 0.0
        {
            let pair = PairBlend {
                weight: weights[k],
                bend: bends[k],
            };
            out[k].pair_blend = Some(pair);
            out[k].hyperextended = weights[k] >= 1.0;
            // A parent with a hinge of its own keeps its cell for that hinge's pair (the
            // deformers read a cell's blend as its own hinge's).
            if let Some(pk) = parent.filter(|&pk| parts[pk].pair.is_none()) {
                out[pk].pair_blend = Some(pair);
            }
        }
    }
}

/// A pose whose bendable bones' ends are `now`'s moved on by `motion`: the "next frame" the
/// frame rule reads, built from a filtered motion instead of a sampled frame.
fn moved_on(solver: &FrameSolver, now: &Pose, motion: &[Vec2], out: &mut Pose) {
    out.bones.clear();
    out.bones.extend_from_slice(&now.bones);
    for (&b, m) in solver.bones().iter().zip(motion) {
        out.bones[b.index()].end += *m;
    }
}

/// The steady smoothing tick by tick: what the real-time bender and a causal clip run.
#[derive(Clone, Debug)]
pub(crate) struct SteadyTicker {
    /// The motion filter's time constant, seconds.
    lag: f32,
    followers: Vec<MotionFollower>,
    /// Each bone's filtered motion over this tick.
    motion: Vec<Vec2>,
    /// The pair weights (on the lower bone of each hinge) and the guarded bends, as last output.
    weights: Vec<f32>,
    bends: Vec<f32>,
    targets: Vec<f32>,
    parts: Vec<FrameParts>,
    next: Pose,
    started: bool,
}

impl SteadyTicker {
    /// A ticker for `solver`'s bones, of a rig with `bones` bones whose clips run at `fps`.
    pub(crate) fn new(solver: &FrameSolver, bones: usize, steady: Steady, fps: f32) -> SteadyTicker {
        let nb = solver.bones().len();
        SteadyTicker {
            lag: steady.lag_seconds(fps),
            followers: vec![MotionFollower::default(); nb],
            motion: vec![Vec2::ZERO; nb],
            weights: vec![0.0; nb],
            bends: vec![0.0; nb],
            targets: vec![0.0; nb],
            parts: vec![FrameParts::STILL; nb],
            next: Pose {
                bones: Vec::with_capacity(bones),
            },
            started: false,
        }
    }

    /// Forgets the past: the next tick starts afresh.
    pub(crate) fn reset(&mut self) {
        self.started = false;
        for f in &mut self.followers {
            f.reset();
        }
    }

    /// One tick: `now` (in the motion space), and the pose `dt` seconds before it (`None` on
    /// a first tick, or one with no length: every bone still). Allocates nothing.
    pub(crate) fn tick(
        &mut self,
        solver: &FrameSolver,
        now: &Pose,
        before: Option<&Pose>,
        dt: f32,
        out: &mut [BoneFrame],
    ) {
        let timed = dt.is_finite() && dt > 0.0;
        match before.filter(|_| timed) {
            Some(before) => {
                for ((m, f), &b) in self
                    .motion
                    .iter_mut()
                    .zip(&mut self.followers)
                    .zip(solver.bones())
                {
                    let step = now.bone(b).end - before.bone(b).end;
                    *m = f.follow(step, dt, self.lag) * dt;
                }
                moved_on(solver, now, &self.motion, &mut self.next);
                solver.solve_parts(now, Some((&self.next, true)), 1.0 / dt, &mut self.parts);
            }
            None => solver.solve_parts(now, None, 0.0, &mut self.parts),
        }
        let step = if timed { dt } else { 0.0 };
        for (k, p) in self.parts.iter().enumerate() {
            let target = p.pair.map_or(0.0, |(_, w, _)| w);
            self.weights[k] = if self.started {
                steady::follow_weight(self.weights[k], target, step)
            } else {
                target
            };
        }
        targets(&self.parts, &self.weights, &mut self.targets);
        for (b, &t) in self.bends.iter_mut().zip(&self.targets) {
            *b = if self.started {
                steady::guard_step(*b, t, step)
            } else {
                t
            };
        }
        self.started = true;
        cells(&self.parts, &self.weights, &self.bends, out);
    }
}

/// The steady smoothing of a whole clip into `data` (frames x bendable bones, row by row).
///
/// Whole-clip ([`Steady::sigma`]): each frame's motion is a Gaussian window over the end
/// joint's steps centred on the paper's forward step, the pair weights are spread by
/// [`steady::spread_weights`] and the bends guarded by [`steady::guard_clip`], none of which
/// lags. `causal`: the [`SteadyTicker`] a game runs, one tick a frame (a looping clip runs a
/// cycle first, so that its first frame starts warm).
pub(super) fn solve_clip(
    rig: &Rig,
    clip: ClipId,
    space: MotionSpace,
    solver: &FrameSolver,
    steady: Steady,
    causal: bool,
    data: &mut [BoneFrame],
) -> Result<(), SolveMemoryError> {
    let c = rig.clip(clip);
    let (frames, looping, fps) = (c.frames() as i64, c.looping(), rig.fps());
    let nb = solver.bones().len();
    let sample = |t: i64, out: &mut Pose| {
        anim::sample_into(rig, Some(clip), t as f32, out);
        into_motion_space(out, space);
    };
    let (mut now, mut before) = (Pose::default(), Pose::default());
    if causal {
        let mut ticker = SteadyTicker::new(solver, rig.bones().len(), steady, fps);
        let mut row = vec![BoneFrame::STILL; nb];
        let first = if looping { -frames } else { 0 };
        sample(first - 1, &mut before);
        for t in first..frames {
            sample(t, &mut now);
            let prior = (looping || t > 0).then_some(&before);
            ticker.tick(solver, &now, prior, 1.0 / fps, &mut row);
            if t >= 0 {
                let at = t as usize * nb;
                data[at..at + nb].copy_from_slice(&row);
            }
            std::mem::swap(&mut now, &mut before);
        }
        return Ok(());
    }

    // The end joints of every frame the windows reach: a looping clip's run on into the
    // cycles before and after.
    let radius = (3.0 * steady.sigma).ceil().max(0.0) as i64;
    let pad = if looping { radius + 1 } else { 0 };
    let span = frames + 2 * pad;
    let mut ends = filled(Vec2::ZERO, span as usize * nb)?;
    for i in 0..span {
        sample(i - pad, &mut now);
        for (k, &b) in solver.bones().iter().enumerate() {
            ends[i as usize * nb + k] = now.bone(b).end;
        }
    }
    let end = |t: i64, k: usize| ends[(t + pad) as usize * nb + k];
    // A step from frame i to i + 1, where the clip has both.
    let has_step = |i: i64| i + 1 + pad < span && i + pad >= 0 && (looping || (0..frames - 1).contains(&i));

    let mut parts = filled(FrameParts::STILL, frames as usize * nb)?;
    let mut motion = vec![Vec2::ZERO; nb];
    for t in 0..frames {
        sample(t, &mut now);
        let mut moves = false;
        for (k, m) in motion.iter_mut().enumerate() {
            let step = |i: i64| has_step(i).then(|| end(i + 1, k) - end(i, k));
            let smoothed = steady::smooth_step(step, t, steady.sigma);
            moves |= smoothed.is_some();
            *m = smoothed.unwrap_or(Vec2::ZERO);
        }
        moved_on(solver, &now, &motion, &mut before);
        let other = moves.then_some((&before, true));
        let at = t as usize * nb;
        solver.solve_parts(&now, other, fps, &mut parts[at..at + nb]);
    }

    // Pair weights over the frames, spread in time; then the targets, guarded.
    let n = frames as usize;
    let mut weights = filled(0.0, n * nb)?;
    let (mut series, mut spread) = (vec![0.0; n], vec![0.0; n]);
    for k in 0..nb {
        if parts[k].pair.is_none() {
            continue;
        }
        for t in 0..n {
            series[t] = parts[t * nb + k].pair.map_or(0.0, |(_, w, _)| w);
        }
        steady::spread_weights(&series, looping, Steady::BLEND_SECONDS * fps, &mut spread);
        for t in 0..n {
            weights[t * nb + k] = spread[t];
        }
    }
    let mut bends = filled(0.0, n * nb)?;
    for t in 0..n {
        let at = t * nb;
        targets(
            &parts[at..at + nb],
            &weights[at..at + nb],
            &mut bends[at..at + nb],
        );
    }
    for k in 0..nb {
        for t in 0..n {
            series[t] = bends[t * nb + k];
        }
        steady::guard_clip(&series, looping, fps, &mut spread);
        for t in 0..n {
            bends[t * nb + k] = spread[t];
        }
    }
    for t in 0..n {
        let at = t * nb;
        let r = at..at + nb;
        cells(
            &parts[r.clone()],
            &weights[r.clone()],
            &bends[r.clone()],
            &mut data[r],
        );
    }
    Ok(())
}
