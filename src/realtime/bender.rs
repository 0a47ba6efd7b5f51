//! The real-time bender itself: one per character, its buffers sized for the rig.

use glam::Vec2;

use crate::anim::{BonePose, Pose};
use crate::rig2d::{BoneId, MotionSpace, Rig};
use crate::smoothing::{CausalSmoother, NotCausal, Smoothing};
use crate::solve::{
    self, BendTuning, BoneDeform, BoneFrame, FrameSolver, HoseChain, HoseOptions, SteadyTicker,
};

/// Choices for a [`RealtimeBender`]. `Default` keeps the rig's settings and smooths with the
/// steady smoothing ([`Smoothing::STEADY`]), whatever the rig's own smoothing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RealtimeOptions {
    /// Tick-to-tick smoothing, in its causal form ([`Smoothing::causal`]): `Steady`, `None`,
    /// `Spring`, or `Paper` one tick late. `Gaussian` looks ahead and is refused.
    pub smoothing: Smoothing,
    /// The bend settings replaced, as for a clip ([`SolveOptions::tuning`](crate::SolveOptions::tuning)).
    pub tuning: BendTuning,
    /// [`RealtimeBender::deformers`] turns the art at the end of each bent limb with it, as a
    /// clip's do by default ([`SolveOptions::follow_ends`](crate::SolveOptions::follow_ends)).
    pub follow_ends: bool,
    /// Rubber hoses, as for a clip ([`SolveOptions::hose`](crate::SolveOptions::hose)); an
    /// automatic flop turns at its frames' pace in the rig's frame rate, tick by tick.
    pub hose: HoseOptions,
}

impl Default for RealtimeOptions {
    /// The steady smoothing: no latency, and bends that do not pop.
    fn default() -> Self {
        RealtimeOptions {
            smoothing: Smoothing::STEADY,
            tuning: BendTuning::default(),
            follow_ends: true,
            hose: HoseOptions::RIGS,
        }
    }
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
/// use toonbend::{Rig, RealtimeBender, RealtimeOptions, Smoothing, sample};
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
/// let options = RealtimeOptions { smoothing: Smoothing::None, ..Default::default() };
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
    /// Ticks between a raw bend and its smoothed output: 0, or 1 for the paper's rule.
    latency: u32,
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
    /// One smoother per bendable bone.
    smoothers: Vec<CausalSmoother>,
    /// With [`Smoothing::Steady`], which acts before the frame rule and between a hinge's
    /// bones too: all of it, tick by tick (the smoothers are then unused).
    steady: Option<SteadyTicker>,
    deformers: Vec<BoneDeform>,
    follow_ends: bool,
    /// The rubber hoses, each one's side now and on the tick before (for one tick of
    /// latency), and the rig's frame rate that an automatic flop's pace is counted in.
    hoses: Vec<HoseChain>,
    sides: Vec<f32>,
    sides_prev: Vec<f32>,
    fps: f32,
    ticks: u64,
}

impl RealtimeBender {
    /// A bender for `rig`'s bendable bones.
    ///
    /// # Panics
    /// If `options.smoothing` cannot run tick by tick ([`Smoothing::Gaussian`]);
    /// [`RealtimeBender::try_new`] returns the error instead.
    #[must_use]
    pub fn new(rig: &Rig, options: RealtimeOptions) -> RealtimeBender {
        RealtimeBender::try_new(rig, options).unwrap_or_else(|e| panic!("RealtimeBender::new: {e}"))
    }

    /// A bender for `rig`'s bendable bones, or why its smoothing cannot run in real time.
    ///
    /// # Errors
    /// [`NotCausal`] for a smoothing that looks ahead ([`Smoothing::Gaussian`]).
    pub fn try_new(rig: &Rig, options: RealtimeOptions) -> Result<RealtimeBender, NotCausal> {
        let smoother = options.smoothing.causal()?;
        let solver = FrameSolver::new(rig, &options.tuning);
        let nb = solver.bones().len();
        let n = rig.bones().len();
        let still = BoneFrame::STILL;
        let pose = || Pose {
            bones: Vec::with_capacity(n),
        };
        let steady = match options.smoothing {
            Smoothing::Steady(s) => Some(SteadyTicker::new(&solver, n, s, rig.fps())),
            _ => None,
        };
        let hoses = solve::hose_chains(rig, &options.hose);
        Ok(RealtimeBender {
            solver,
            space: options.tuning.motion_space_of(rig),
            latency: smoother.latency(),
            lengths: rig.bones().iter().map(|b| b.length()).collect(),
            world: pose(),
            world_prev: pose(),
            motion: pose(),
            motion_prev: pose(),
            raw: vec![still; nb],
            raw_prev: vec![still; nb],
            out: vec![still; nb],
            smoothers: vec![smoother; nb],
            steady,
            deformers: Vec::with_capacity(n),
            follow_ends: options.follow_ends,
            sides: vec![1.0; hoses.len()],
            sides_prev: vec![1.0; hoses.len()],
            hoses,
            fps: rig.fps(),
            ticks: 0,
        })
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

    /// Moves each hose's side on by this tick (`dt` seconds, as frames of the rig's rate).
    fn tick_sides(&mut self, dt: f32) {
        self.sides_prev.copy_from_slice(&self.sides);
        let steps = if dt.is_finite() && dt > 0.0 {
            dt * self.fps
        } else {
            0.0
        };
        for (chain, side) in self.hoses.iter().zip(&mut self.sides) {
            let previous = (self.ticks > 0).then_some(*side);
            // A keyed flop has no clip to read its keys on: the hinge's side, unflopped.
            *side = solve::next_side(chain, &self.world, None, previous, steps);
        }
    }

    fn finish_tick(&mut self, dt: f32) -> &[BoneFrame] {
        self.tick_sides(dt);
        self.motion.bones.clear();
        self.motion.bones.extend_from_slice(&self.world.bones);
        solve::into_motion_space(&mut self.motion, self.space);
        if let Some(ticker) = &mut self.steady {
            let before = (self.ticks > 0).then_some(&self.motion_prev);
            ticker.tick(&self.solver, &self.motion, before, dt, &mut self.out);
            self.ticks += 1;
            return &self.out;
        }
        let timed = dt.is_finite() && dt > 0.0;
        let other = (self.ticks > 0 && timed).then_some((&self.motion_prev, false));
        self.solver.solve_frame(
            &self.motion,
            other,
            if timed { 1.0 / dt } else { 0.0 },
            &mut self.raw,
        );
        let first = self.ticks == 0;
        let step = if timed { dt } else { 0.0 };
        // A smoother one tick late hands out the last tick's bend: the rest of the cell is
        // that tick's too (on the first tick there is none, and this tick's is handed out).
        let late = self.latency == 1 && !first;
        let sources = if late { &self.raw_prev } else { &self.raw };
        for (((out, raw), source), smoother) in self
            .out
            .iter_mut()
            .zip(&self.raw)
            .zip(sources)
            .zip(&mut self.smoothers)
        {
            let bend = if first {
                smoother.first_tick(raw.bend, step)
            } else {
                smoother.tick(raw.bend, step)
            };
            *out = BoneFrame { bend, ..*source };
        }
        self.solver.share_pair_bends(&mut self.out);
        self.ticks += 1;
        &self.out
    }

    /// Forgets the past: the next tick is solved as a first one (every bone still). For a cut
    /// or a teleport, so that the jump is not read as motion.
    pub fn reset(&mut self) {
        self.ticks = 0;
        if let Some(ticker) = &mut self.steady {
            ticker.reset();
        }
    }

    /// The bendable bones, parents first: the order of every slice of [`BoneFrame`]s returned.
    #[must_use]
    pub fn bones(&self) -> &[BoneId] {
        self.solver.bones()
    }

    /// The bends of the last tick (of the one before it with [`Smoothing::Paper`]).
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

    /// Ticks of latency: 1 with [`Smoothing::Paper`], else 0.
    #[must_use]
    pub fn latency(&self) -> u32 {
        self.latency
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
        let sides = if use_prev { &self.sides_prev } else { &self.sides };
        for (chain, &side) in self.hoses.iter().zip(sides) {
            solve::apply_hose(rig, pose, chain, side, &mut self.deformers);
        }
        if self.follow_ends {
            solve::turn_end_art(rig, pose, &mut self.deformers);
        }
        &self.deformers
    }
}
