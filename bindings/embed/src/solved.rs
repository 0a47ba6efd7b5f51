//! A clip's solved bends that keep their rig alive, read as one flat `frames x bones` buffer,
//! and bone-local points carried through a frame's arcs.

use std::sync::Arc;

use glam::Vec2;
use toonbend::{BoneDeform, BoneId, ClipBends, ClipId, Pose, Rig, SolveOptions, sample_into};

use crate::error::{Error, Result};

/// The bends of one clip, with a share of the rig they were solved on.
#[derive(Clone, Debug)]
pub struct SolvedClip {
    rig: Arc<Rig>,
    bends: ClipBends,
}

impl SolvedClip {
    /// Solves `clip` of `rig` with `options` ([`ClipBends::try_solve`]).
    ///
    /// # Errors
    /// [`ErrorKind::Rig`](crate::ErrorKind::Rig) when the solve's memory (frames x bones of
    /// a rig that raised its limits) cannot be reserved: an error, not an abort across the
    /// boundary.
    pub fn new(rig: Arc<Rig>, clip: ClipId, options: &SolveOptions) -> Result<SolvedClip> {
        let bends = ClipBends::try_solve(&rig, clip, options)
            .map_err(|e| Error::new(crate::ErrorKind::Rig, e.to_string()))?;
        Ok(SolvedClip { rig, bends })
    }

    /// The library's bends.
    #[must_use]
    pub fn bends(&self) -> &ClipBends {
        &self.bends
    }

    /// The rig solved.
    #[must_use]
    pub fn rig(&self) -> &Arc<Rig> {
        &self.rig
    }

    /// Frames solved: the clip's length.
    #[must_use]
    pub fn frames(&self) -> usize {
        self.bends.frames()
    }

    /// The bendable bones, the columns of [`SolvedClip::copy_into`], parents first.
    #[must_use]
    pub fn bones(&self) -> &[BoneId] {
        self.bends.bones()
    }

    /// Every drawn bend (radians) into `out`, frame after frame, one column per bendable bone
    /// in the order of [`SolvedClip::bones`].
    ///
    /// # Errors
    /// A buffer error unless `out` holds `frames x bones` floats.
    pub fn copy_into(&self, out: &mut [f32]) -> Result<()> {
        let columns = self.bones().len();
        Error::check_len(
            "bends",
            self.frames() * columns,
            out.len(),
            "floats (frames x bendable bones)",
        )?;
        if columns == 0 {
            return Ok(());
        }
        for (frame, row) in out.chunks_exact_mut(columns).enumerate() {
            for (cell, &bone) in row.iter_mut().zip(self.bends.bones()) {
                *cell = self.bends.bend(frame, bone);
            }
        }
        Ok(())
    }

    /// Maps bone-local points of `bone` (x along the bone, y across, setup units) to world
    /// on `frame`, bent as the renderer bends them.
    ///
    /// # Errors
    /// An argument error for a frame past the clip's end, a buffer error unless `world` is as
    /// long as `local`.
    pub fn deform(&self, frame: usize, bone: BoneId, local: &[Vec2], world: &mut [Vec2]) -> Result<()> {
        if frame >= self.frames() {
            return Err(Error::argument(format!(
                "frame {frame} is outside the clip (frames 0 to {})",
                self.frames().saturating_sub(1)
            )));
        }
        let mut pose = Pose::default();
        sample_into(&self.rig, Some(self.bends.clip()), frame as f32, &mut pose);
        let deformers = self.bends.deformers(&self.rig, &pose, frame);
        map_points(&deformers, bone, local, world)
    }
}

/// `local` points of `bone` through its deformer into `world`.
///
/// # Errors
/// A buffer error unless `world` is as long as `local`; an argument error when there is no
/// deformer for `bone` (before a bender's first tick).
pub(crate) fn map_points(
    deformers: &[BoneDeform],
    bone: BoneId,
    local: &[Vec2],
    world: &mut [Vec2],
) -> Result<()> {
    Error::check_len(
        "world points",
        local.len(),
        world.len(),
        "points (as many as the local points)",
    )?;
    let d = deformers
        .get(bone.index())
        .ok_or_else(|| Error::argument("no pose yet: update the bender before deforming"))?;
    for (w, &l) in world.iter_mut().zip(local) {
        *w = d.map(l);
    }
    Ok(())
}
