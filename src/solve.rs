//! The bends of a whole clip: the frame rules, hyperextension, smoothing and manual overrides
//! of `docs/bend-math.md`, in its order: bends, then smoothing, then overrides.

use glam::Vec2;

use crate::anim::{self, BonePose, Pose};
use crate::bend::{self, ArcFrame, BendParams, BendSolution, BoneArc, BoneMotion, Curve};
use crate::rig2d::{BoneId, ClipId, MotionSpace, Rig, Smoothing};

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
}

/// The solved bends of one clip: every bendable bone on every frame `0..frames`.
#[derive(Clone, Debug, PartialEq)]
pub struct ClipBends {
    clip: ClipId,
    frames: usize,
    bones: Vec<BoneId>,
    column: Vec<Option<usize>>,
    data: Vec<BoneFrame>,
}

/// The root whose translation [`MotionSpace::Root`] subtracts: the first bone.
fn motion_origin(pose: &Pose, space: MotionSpace) -> Vec2 {
    match space {
        MotionSpace::World => Vec2::ZERO,
        MotionSpace::Root => pose.bones.first().map_or(Vec2::ZERO, |b| b.start),
    }
}

/// The hinge partner of a bendable bone: its bendable parent, when the bone has a hinge limit.
fn hinge_parent(rig: &Rig, bone: BoneId) -> Option<(BoneId, f32)> {
    let limit = rig.bone(bone).bend()?.hinge_limit?;
    let parent = rig.bone(bone).parent()?;
    rig.bone(parent).bend()?;
    Some((parent, limit))
}

/// Whether a bone with a hinge limit is at or past it in `pose`.
#[must_use]
pub fn hinge_is_hyperextended(rig: &Rig, pose: &Pose, bone: BoneId) -> bool {
    let Some((parent, limit)) = hinge_parent(rig, bone) else {
        return false;
    };
    let interior = bend::interior_angle(
        pose.bone(parent).start,
        pose.bone(bone).start,
        pose.bone(bone).end,
    );
    bend::is_hyperextended(interior, limit, rig.global_bend().hinge_tolerance)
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
        let bones: Vec<BoneId> = rig.bendable_bones().collect();
        let mut column = vec![None; rig.bones().len()];
        for (k, b) in bones.iter().enumerate() {
            column[b.index()] = Some(k);
        }
        let nb = bones.len();
        let space = options.motion_space.unwrap_or(rig.global_bend().motion_space);
        let curve = options.curve.unwrap_or(rig.global_bend().curve);

        // Poses in the chosen motion space, three at a time (frames t-1, t, t+1): memory
        // stays one rig's worth whatever the clip's length.
        let sample = |t: i64, out: &mut Pose| {
            anim::sample_into(rig, Some(clip), t as f32, out);
            let o = motion_origin(out, space);
            for b in &mut out.bones {
                b.start -= o;
                b.end -= o;
            }
        };
        let (mut before, mut current, mut after) = (Pose::default(), Pose::default(), Pose::default());
        sample(-1, &mut before);
        sample(0, &mut current);

        // frames x bendable bones is within the rig's `max_bone_frames`, checked on loading.
        let mut data = vec![
            BoneFrame {
                solution: BendSolution::STILL,
                bend: 0.0,
                hyperextended: false,
            };
            frames * nb
        ];
        for t in 0..frames as i64 {
            sample(t + 1, &mut after);
            // The other sampled frame, and whether it comes after (forward difference).
            let other = if options.causal {
                (looping || t > 0).then_some((&before, false))
            } else if looping || t + 1 < frames as i64 {
                Some((&after, true))
            } else if t > 0 {
                Some((&before, false))
            } else {
                None
            };
            let now = &current;
            for (k, &b) in bones.iter().enumerate() {
                let Some(settings) = rig.bone(b).bend() else {
                    continue;
                };
                let params = BendParams {
                    b_max: options.b_max.unwrap_or(settings.b_max),
                    v_max: options.v_max.unwrap_or(settings.v_max),
                    alpha: settings.alpha,
                    child_bias: settings.child_bias,
                    front: settings.front,
                    fps: rig.fps(),
                    curve,
                };
                let hyper = hinge_parent(rig, b).filter(|_| hinge_is_hyperextended(rig, now, b));
                let start = hyper.map_or(now.bone(b).start, |(p, _)| now.bone(p).start);
                let end = now.bone(b).end;
                let solution = match other {
                    None => BendSolution::STILL,
                    Some((o, forward)) => {
                        let moved = o.bone(b).end;
                        // The solve reads motion as j2_next - j2: a backward difference is
                        // handed over as the same step taken forward from j2.
                        let j2_next = if forward { moved } else { end + (end - moved) };
                        let motion = BoneMotion {
                            j1: start,
                            j2: end,
                            j2_next,
                            j3: settings.child.map(|c| now.bone(c).end),
                        };
                        bend::solve(&motion, &params)
                    }
                };
                let cell = BoneFrame {
                    solution,
                    bend: solution.bend,
                    hyperextended: hyper.is_some(),
                };
                data[t as usize * nb + k] = cell;
                // Parents come first, so the pair's bend replaces the parent's own.
                if let Some((p, _)) = hyper
                    && let Some(pk) = column[p.index()]
                {
                    data[t as usize * nb + pk] = cell;
                }
            }
            // Move the window on: t-1 <- t <- t+1.
            std::mem::swap(&mut before, &mut current);
            std::mem::swap(&mut current, &mut after);
        }

        if options.straight {
            for cell in &mut data {
                cell.bend = 0.0;
            }
        }
        let smoothing = options.smoothing.unwrap_or(rig.global_bend().smoothing);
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
            column,
            data,
        }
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

    /// [`ClipBends::deformers`] into a caller-owned vector.
    pub fn deformers_into(&self, rig: &Rig, pose: &Pose, frame: usize, out: &mut Vec<BoneDeform>) {
        deformers_into(rig, pose, |b| self.get(frame, b).copied(), out);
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
}

/// How one bone's art is carried on a frame: rigidly by its pose, then bent on its arc.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoneDeform {
    /// The bone's pose.
    pub pose: BonePose,
    /// The arc its art follows (its own, or its hyperextended pair's).
    pub arc: BoneArc,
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
        self.arc.frame_of_world(straight)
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
    /// Largest `|bend[t+1] - bend[t]|`, radians (wrapping on a loop).
    pub max_jump: f32,
}

impl BendStats {
    /// The statistics of one series.
    #[must_use]
    pub fn of(series: &[f32], looping: bool) -> BendStats {
        let n = series.len();
        let mut stats = BendStats {
            mean_abs: 0.0,
            max_abs: 0.0,
            sign_flips: 0,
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
    }
}
