//! Bends in a game loop: one [`RealtimeBender`] per character, fed the pose of every tick.
//!
//! A game cannot look at the next frame, so the bender measures each end joint's motion from
//! the previous tick (`j2(t) - j2(t-1)`, the causal mode of [`ClipBends`]) and turns it into a
//! speed with the tick's own `dt`, which may change from tick to tick. Every rule of one frame
//! (the child skew, hyperextended pairs, the curve, `b_max` and `v_max`) is the one
//! [`ClipBends::solve`] uses; only the smoothing differs, since it may not wait for the future:
//! see [`RealtimeSmoothing`].
//!
//! After the first tick the bender allocates nothing: it keeps its buffers, sized for the rig.
//!
//! [`ClipBends`]: crate::solve::ClipBends
//! [`ClipBends::solve`]: crate::solve::ClipBends::solve

use glam::Vec2;

use crate::anim::{BonePose, Pose};
use crate::bend::Curve;
use crate::rig2d::{BoneId, MotionSpace, Rig};
use crate::solve::{self, BoneDeform, BoneFrame, FrameSolver, SpringFollower};

/// How the bends are smoothed from tick to tick, using only what is known by then.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum RealtimeSmoothing {
    /// The raw bend of each tick.
    None,
    /// A critically damped spring following the raw bend, advanced by each tick's `dt`.
    Spring {
        /// Seconds for the follower to close half the gap to a held target.
        half_life: f32,
    },
    /// The paper's rule (section 5.6) with one tick of latency: once tick `t` is known, the
    /// output is tick `t - 1`'s, summed with tick `t`'s raw bend where their signs differ.
    /// The bends then belong to the previous pose, which [`RealtimeBender::pose`] returns.
    PaperDelayed,
}

impl Default for RealtimeSmoothing {
    /// A spring with a 40 ms half-life: no latency, and it damps the sign flips of raw bends.
    fn default() -> Self {
        RealtimeSmoothing::Spring { half_life: 0.04 }
    }
}

/// Choices for a [`RealtimeBender`]. `Default` keeps the rig's settings and smooths with a spring.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RealtimeOptions {
    /// Tick-to-tick smoothing.
    pub smoothing: RealtimeSmoothing,
    /// Replaces the rig's motion space.
    pub motion_space: Option<MotionSpace>,
    /// Replaces every bone's `b_max` (radians).
    pub b_max: Option<f32>,
    /// Replaces every bone's `v_max` (rig units per second).
    pub v_max: Option<f32>,
    /// Replaces the rig's interpolation curve.
    pub curve: Option<Curve>,
}

/// The bends of one character, tick by tick.
///
/// Built once from the rig and kept with the character; it holds no reference to the rig.
/// Each tick hands it the world pose of every bone, either as a [`Pose`] ([`update`]) or as
/// start and end joints from the engine's own skeleton ([`update_joints`]), with the seconds
/// since the last tick. It returns one [`BoneFrame`] per bendable bone, in the order of
/// [`bones`](RealtimeBender::bones).
///
/// ```
/// use toonbend::{Rig, RealtimeBender, RealtimeOptions, RealtimeSmoothing, sample};
///
/// let rig = Rig::from_json(r#"{
///   "format": "toonbend/1", "fps": 24,
///   "bones": [
///     { "name": "hip", "length": 1 },
///     { "name": "thigh", "parent": "hip", "rotation": -90, "length": 40, "bend": { "front": 1 } }
///   ],
///   "clips": { "stride": { "frames": 12, "loop": true, "timelines": {
///     "hip": { "translate": [ { "frame": 0, "value": [0, 0] }, { "frame": 12, "value": [120, 0] } ] },
///     "thigh": { "rotate": [ { "frame": 0, "value": -30 }, { "frame": 6, "value": 30 } ] }
///   } } }
/// }"#)?;
/// let options = RealtimeOptions { smoothing: RealtimeSmoothing::None, ..Default::default() };
/// let mut bender = RealtimeBender::new(&rig, options);
/// let (clip, thigh) = (rig.clip_id("stride"), rig.bone_id("thigh").unwrap());
/// let mut time = 0.0;
/// for dt in [1.0 / 60.0, 1.0 / 45.0, 1.0 / 90.0] {
///     time += dt;
///     let pose = sample(&rig, clip, time * rig.fps());
///     bender.update(&pose, dt);
/// }
/// // The thigh swings while the hip travels: its end moves at a slant to the bone, so it bends.
/// assert!(bender.bend(thigh).abs() > 0.01);
/// // Its art, bent: the middle of the bone leaves the straight line from hip to knee.
/// let pose = *bender.pose().bone(thigh);
/// let middle = bender.deformers(&rig)[thigh.index()].map(glam::Vec2::new(20.0, 0.0));
/// assert!((middle - (pose.start + pose.end) * 0.5).length() > 0.1);
/// # Ok::<(), toonbend::RigError>(())
/// ```
///
/// [`update`]: RealtimeBender::update
/// [`update_joints`]: RealtimeBender::update_joints
#[derive(Clone, Debug)]
pub struct RealtimeBender {
    solver: FrameSolver,
    space: MotionSpace,
    smoothing: RealtimeSmoothing,
    /// Setup length of every bone, to read a stretch off the joints.
    lengths: Vec<f32>,
    /// World poses of this tick and the last.
    world: Pose,
    world_prev: Pose,
    /// The same in the motion space.
    motion: Pose,
    motion_prev: Pose,
    /// Raw bends of this tick and the last.
    raw: Vec<BoneFrame>,
    raw_prev: Vec<BoneFrame>,
    /// What the bender hands out.
    out: Vec<BoneFrame>,
    springs: Vec<SpringFollower>,
    deformers: Vec<BoneDeform>,
    ticks: u64,
}

impl RealtimeBender {
    /// A bender for `rig`'s bendable bones.
    #[must_use]
    pub fn new(rig: &Rig, options: RealtimeOptions) -> RealtimeBender {
        let curve = options.curve.unwrap_or(rig.global_bend().curve);
        let solver = FrameSolver::new(rig, options.b_max, options.v_max, curve);
        let nb = solver.bones().len();
        let n = rig.bones().len();
        let still = BoneFrame::STILL;
        let half_life = match options.smoothing {
            RealtimeSmoothing::Spring { half_life } => half_life,
            _ => 1.0,
        };
        let pose = || Pose {
            bones: Vec::with_capacity(n),
        };
        RealtimeBender {
            solver,
            space: options.motion_space.unwrap_or(rig.global_bend().motion_space),
            smoothing: options.smoothing,
            lengths: rig.bones().iter().map(|b| b.length()).collect(),
            world: pose(),
            world_prev: pose(),
            motion: pose(),
            motion_prev: pose(),
            raw: vec![still; nb],
            raw_prev: vec![still; nb],
            out: vec![still; nb],
            springs: vec![SpringFollower::new(half_life); nb],
            deformers: Vec::with_capacity(n),
            ticks: 0,
        }
    }

    /// Takes the pose of a new tick, `dt` seconds after the last, and solves it.
    ///
    /// `pose` holds every bone of the rig in world space, as [`sample`](crate::anim::sample)
    /// gives it. A tick with `dt <= 0` (or not finite) measures no motion: every bone is still
    /// on it, and the spring does not advance.
    ///
    /// # Panics
    /// If `pose` does not have one entry per bone of the rig.
    pub fn update(&mut self, pose: &Pose, dt: f32) -> &[BoneFrame] {
        assert_eq!(
            pose.bones.len(),
            self.lengths.len(),
            "RealtimeBender::update: the pose must have one entry per bone of the rig"
        );
        self.begin_tick();
        self.world.bones.extend_from_slice(&pose.bones);
        self.finish_tick(dt)
    }

    /// As [`RealtimeBender::update`], from the start and end joint of every bone of the rig
    /// (indexed like [`Rig::bones`]), for an engine that poses its own skeleton.
    ///
    /// Each bone's angle is read off its joints, and its stretch against its setup length.
    ///
    /// # Panics
    /// If `joints` does not have one entry per bone of the rig.
    pub fn update_joints(&mut self, joints: &[[Vec2; 2]], dt: f32) -> &[BoneFrame] {
        assert_eq!(
            joints.len(),
            self.lengths.len(),
            "RealtimeBender::update_joints: one [start, end] per bone of the rig"
        );
        self.begin_tick();
        let poses = joints.iter().zip(&self.lengths).map(|(&[start, end], &length)| {
            let chord = end - start;
            BonePose {
                start,
                end,
                angle: chord.y.atan2(chord.x),
                stretch: chord.length() / length,
            }
        });
        self.world.bones.extend(poses);
        self.finish_tick(dt)
    }

    fn begin_tick(&mut self) {
        std::mem::swap(&mut self.world, &mut self.world_prev);
        std::mem::swap(&mut self.motion, &mut self.motion_prev);
        std::mem::swap(&mut self.raw, &mut self.raw_prev);
        self.world.bones.clear();
    }

    fn finish_tick(&mut self, dt: f32) -> &[BoneFrame] {
        self.motion.bones.clear();
        self.motion.bones.extend_from_slice(&self.world.bones);
        solve::into_motion_space(&mut self.motion, self.space);
        let timed = dt.is_finite() && dt > 0.0;
        let other = (self.ticks > 0 && timed).then_some((&self.motion_prev, false));
        self.solver.solve_frame(
            &self.motion,
            other,
            if timed { 1.0 / dt } else { 0.0 },
            &mut self.raw,
        );
        let first = self.ticks == 0;
        match self.smoothing {
            RealtimeSmoothing::None => self.out.copy_from_slice(&self.raw),
            RealtimeSmoothing::Spring { .. } => {
                let step = if timed { dt } else { 0.0 };
                for ((out, raw), spring) in self.out.iter_mut().zip(&self.raw).zip(&mut self.springs) {
                    if first {
                        spring.reset(raw.bend);
                    }
                    *out = BoneFrame {
                        bend: spring.step(raw.bend, step),
                        ..*raw
                    };
                }
            }
            RealtimeSmoothing::PaperDelayed if first => self.out.copy_from_slice(&self.raw),
            RealtimeSmoothing::PaperDelayed => {
                for ((out, prev), now) in self.out.iter_mut().zip(&self.raw_prev).zip(&self.raw) {
                    let bend = if prev.bend * now.bend < 0.0 {
                        prev.bend + now.bend
                    } else {
                        prev.bend
                    };
                    *out = BoneFrame { bend, ..*prev };
                }
            }
        }
        self.solver.share_pair_bends(&mut self.out);
        self.ticks += 1;
        &self.out
    }

    /// Forgets the past: the next tick is solved as a first one (every bone still). For a cut
    /// or a teleport, so that the jump is not read as motion.
    pub fn reset(&mut self) {
        self.ticks = 0;
    }

    /// The bendable bones, parents first: the order of every slice of [`BoneFrame`]s returned.
    #[must_use]
    pub fn bones(&self) -> &[BoneId] {
        self.solver.bones()
    }

    /// The bends of the last tick (of the one before it with [`RealtimeSmoothing::PaperDelayed`]).
    #[must_use]
    pub fn output(&self) -> &[BoneFrame] {
        &self.out
    }

    /// One bone's output, `None` for a bone that does not bend.
    #[must_use]
    pub fn get(&self, bone: BoneId) -> Option<&BoneFrame> {
        let k = (*self.solver.column().get(bone.index())?)?;
        Some(&self.out[k])
    }

    /// One bone's bend (radians); 0 for a bone that does not bend.
    #[must_use]
    pub fn bend(&self, bone: BoneId) -> f32 {
        self.get(bone).map_or(0.0, |c| c.bend)
    }

    /// Ticks of latency: 1 with [`RealtimeSmoothing::PaperDelayed`], else 0.
    #[must_use]
    pub fn latency(&self) -> u32 {
        u32::from(self.smoothing == RealtimeSmoothing::PaperDelayed)
    }

    /// Ticks taken since the bender was made or reset.
    #[must_use]
    pub fn ticks(&self) -> u64 {
        self.ticks
    }

    /// The world pose the bends belong to: the last tick's, or the one before it with one
    /// tick of latency (on the first tick, that tick's). Empty before the first tick.
    #[must_use]
    pub fn pose(&self) -> &Pose {
        if self.latency() == 1 && self.ticks > 1 {
            &self.world_prev
        } else {
            &self.world
        }
    }

    /// How every bone's art is carried now, indexed by bone: map a bone-local point to world,
    /// bent, with [`BoneDeform::map`]. Reuses a buffer: nothing is allocated after warm-up.
    ///
    /// `rig` must be the rig the bender was made for. Before the first tick the slice is empty.
    pub fn deformers(&mut self, rig: &Rig) -> &[BoneDeform] {
        let use_prev = self.latency() == 1 && self.ticks > 1;
        let pose = if use_prev { &self.world_prev } else { &self.world };
        if pose.bones.len() != rig.bones().len() {
            self.deformers.clear();
            return &self.deformers;
        }
        let (out, column) = (&self.out, self.solver.column());
        solve::deformers_into(
            rig,
            pose,
            |b| column[b.index()].map(|k| out[k]),
            &mut self.deformers,
        );
        &self.deformers
    }
}
