//! A real-time bender that keeps its rig alive, fed a pose or raw joints through flat
//! buffers, and allocating nothing per tick: the buffers it copies through are sized once.

use std::sync::Arc;

use glam::Vec2;
use toonbend::{BoneId, BonePose, Pose, RealtimeBender, RealtimeOptions, Rig};

use crate::error::{Error, Result};
use crate::solved::map_points;

/// A [`RealtimeBender`] with a share of its rig.
#[derive(Clone, Debug)]
pub struct Bender {
    rig: Arc<Rig>,
    bender: RealtimeBender,
    /// The pose handed in, copied into a buffer kept from tick to tick.
    pose: Pose,
}

impl Bender {
    /// A bender for `rig` with `options`.
    ///
    /// # Errors
    /// An argument error for a smoothing that looks ahead.
    pub fn new(rig: Arc<Rig>, options: RealtimeOptions) -> Result<Bender> {
        let bender = RealtimeBender::try_new(&rig, options).map_err(|e| Error::argument(e.to_string()))?;
        let pose = Pose {
            bones: Vec::with_capacity(rig.bones().len()),
        };
        Ok(Bender { rig, bender, pose })
    }

    /// The library's bender.
    #[must_use]
    pub fn inner(&self) -> &RealtimeBender {
        &self.bender
    }

    /// The rig it bends.
    #[must_use]
    pub fn rig(&self) -> &Arc<Rig> {
        &self.rig
    }

    /// The bendable bones: the order of the bends written by every update.
    #[must_use]
    pub fn bones(&self) -> &[BoneId] {
        self.bender.bones()
    }

    /// A tick from the world pose of every bone (indexed like [`Rig::bones`]), `dt` seconds
    /// after the last; the bends (radians) into `bends`, one per bendable bone, or nowhere
    /// when `bends` is empty.
    ///
    /// # Errors
    /// A buffer error unless `pose` has one entry per bone and `bends` one per bendable bone
    /// (or none); nothing is ticked then.
    pub fn update_pose(&mut self, pose: &[BonePose], dt: f32, bends: &mut [f32]) -> Result<()> {
        self.check(pose.len(), bends.len())?;
        self.pose.bones.clear();
        self.pose.bones.extend_from_slice(pose);
        let out = self.bender.update(&self.pose, dt);
        copy_bends(out.iter().map(|c| c.bend), bends);
        Ok(())
    }

    /// As [`Bender::update_pose`], from each bone's start and end joint.
    ///
    /// # Errors
    /// As [`Bender::update_pose`].
    pub fn update_joints(&mut self, joints: &[[Vec2; 2]], dt: f32, bends: &mut [f32]) -> Result<()> {
        self.check(joints.len(), bends.len())?;
        let out = self.bender.update_joints(joints, dt);
        copy_bends(out.iter().map(|c| c.bend), bends);
        Ok(())
    }

    /// Forgets the past: the next tick is a first one.
    pub fn reset(&mut self) {
        self.bender.reset();
    }

    /// Maps bone-local points of `bone` to world through its arc now (as of the bends last
    /// handed out). Allocates nothing after the first call.
    ///
    /// # Errors
    /// An argument error before the first tick; a buffer error unless `world` is as long as
    /// `local`.
    pub fn deform(&mut self, bone: BoneId, local: &[Vec2], world: &mut [Vec2]) -> Result<()> {
        map_points(self.bender.deformers(&self.rig), bone, local, world)
    }

    fn check(&self, bones: usize, bends: usize) -> Result<()> {
        Error::check_len(
            "pose",
            self.rig.bones().len(),
            bones,
            "bones (every bone of the rig)",
        )?;
        if bends != 0 {
            Error::check_len("bends", self.bones().len(), bends, "floats (the bendable bones)")?;
        }
        Ok(())
    }
}

fn copy_bends(from: impl Iterator<Item = f32>, to: &mut [f32]) {
    for (out, bend) in to.iter_mut().zip(from) {
        *out = bend;
    }
}
