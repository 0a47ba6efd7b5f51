//! A whole clip's bends: every frame through the frame rule, then smoothing, then the keyed
//! manual overrides, in the order of `docs/bend-math.md`.

use crate::anim::{self, Pose};
use crate::bend;
use crate::rig2d::{BendOverride, BoneId, ClipId, MotionSpace, Rig};
use crate::smoothing::Smoothing;

use super::deform::{BoneDeform, deformers_into};
use super::frame_rule::BoneFrame;
use super::frame_rule::{FrameSolver, into_motion_space};
use super::hose::{HoseChain, apply_hose, clip_sides, hose_chains};
use super::memory::{SolveMemoryError, filled};
use super::options::SolveOptions;
use super::shape::Shaping;
use super::steady;

/// The solved bends of one clip: every bendable bone on every frame `0..frames`.
#[derive(Clone, Debug, PartialEq)]
pub struct ClipBends {
    clip: ClipId,
    frames: usize,
    bones: Vec<BoneId>,
    column: Vec<Option<usize>>,
    data: Vec<BoneFrame>,
    shaping: Shaping,
    /// The rubber hoses drawn, and each one's side on every frame (frames x hoses).
    hoses: Vec<HoseChain>,
    sides: Vec<f32>,
}

impl ClipBends {
    /// Solves `clip` of `rig` with `options`.
    ///
    /// It keeps three poses and one cell per frame and bendable bone (the steady smoothing
    /// also each bendable bone's end joint and parts on each frame): the loader bounds
    /// frames x bones of every clip by [`Limits::max_bone_frames`](crate::Limits), so any
    /// loaded rig solves within it. Every bend is finite and at most [`bend::MAX_BEND`].
    ///
    /// # Panics
    /// When the memory cannot be reserved: a rig loaded within the default
    /// [`Limits`](crate::Limits) needs at most a few hundred megabytes; for a rig with raised
    /// limits, [`ClipBends::try_solve`] returns the failure instead.
    #[must_use]
    pub fn solve(rig: &Rig, clip: ClipId, options: &SolveOptions) -> ClipBends {
        Self::try_solve(rig, clip, options).unwrap_or_else(|e| panic!("{e}"))
    }

    /// [`ClipBends::solve`], with the memory for its frames x bones reserved fallibly.
    ///
    /// # Errors
    /// A [`SolveMemoryError`] when the memory cannot be reserved.
    pub fn try_solve(rig: &Rig, clip: ClipId, options: &SolveOptions) -> Result<ClipBends, SolveMemoryError> {
        let c = rig.clip(clip);
        let frames = c.frames() as usize;
        let looping = c.looping();
        let space = options.tuning.motion_space_of(rig);
        let solver = FrameSolver::new(rig, &options.tuning);
        let nb = solver.bones().len();

        // frames x bendable bones is within the rig's `max_bone_frames`, checked on loading.
        let mut data = filled(BoneFrame::STILL, frames.saturating_mul(nb))?;
        let smoothing = options.smoothing.unwrap_or(rig.global_bend().smoothing);
        if let Smoothing::Steady(s) = smoothing {
            // Smoothed as it is solved: its filters act before the frame rule and between the
            // bones of a hinge, not on each bone's finished series.
            steady::solve_clip(rig, clip, space, &solver, s, options.causal, &mut data)?;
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
            let mut series = filled(0.0f32, frames)?;
            let mut smoothed = filled(0.0f32, frames)?;
            for k in 0..nb {
                for t in 0..frames {
                    series[t] = data[t * nb + k].bend;
                }
                smoothing.smooth_clip(&series, looping, rig.fps(), &mut smoothed);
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
        let hoses = hose_chains(rig, &options.hose);
        let sides = clip_sides(rig, clip, &hoses);
        Ok(ClipBends {
            clip,
            frames,
            bones,
            column: solver.column().to_vec(),
            data,
            shaping: Shaping::of(options),
            hoses,
            sides,
        })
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
        self.shaping.apply_shapes(rig, pose, cell, out);
        let n = self.hoses.len();
        let row = frame.min(self.frames.saturating_sub(1)) * n;
        for (k, h) in self.hoses.iter().enumerate() {
            let side = self.sides.get(row + k).copied().unwrap_or(1.0);
            apply_hose(rig, pose, h, side, out);
        }
        self.shaping.apply_ends(rig, pose, out);
    }

    /// The rubber hoses drawn (see [`HoseOptions`](super::HoseOptions)).
    #[must_use]
    pub fn hoses(&self) -> &[HoseChain] {
        &self.hoses
    }

    /// Hose `k`'s side on `frame` (+1 bulging left of the line from its root joint to its end
    /// joint, -1 right, between: passing through straight); 1 out of range.
    #[must_use]
    pub fn hose_side(&self, frame: usize, k: usize) -> f32 {
        if frame >= self.frames || k >= self.hoses.len() {
            return 1.0;
        }
        self.sides[frame * self.hoses.len() + k]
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

fn apply_override(o: &BendOverride, bend: f32, t: f32, frames: f32, looping: bool) -> f32 {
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
