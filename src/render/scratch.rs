//! [`FrameScratch`]: one frame's pose, deformers and bent art, kept from frame to frame so
//! that drawing a frame allocates nothing once the first is drawn.

use crate::anim::Pose;
use crate::geom::DeformedFrame;
use crate::solve::BoneDeform;

/// The storage of one frame's pose, deformers and bent art, reused from frame to frame.
///
/// Keep one per thread. What it holds belongs to the last frame sampled into it.
#[derive(Clone, Debug, Default)]
pub struct FrameScratch {
    pub(super) frame: Option<usize>,
    pub(super) pose: Pose,
    pub(super) deformers: Vec<BoneDeform>,
    pub(super) art: DeformedFrame,
}

impl FrameScratch {
    /// The frame last sampled into it.
    #[must_use]
    pub fn frame(&self) -> Option<usize> {
        self.frame
    }

    /// Its pose: every bone in world space.
    #[must_use]
    pub fn pose(&self) -> &Pose {
        &self.pose
    }

    /// Its deformers, indexed by bone (after [`ClipRenderer::bend_into`](super::ClipRenderer::bend_into)).
    #[must_use]
    pub fn deformers(&self) -> &[BoneDeform] {
        &self.deformers
    }

    /// Its bent art (after [`ClipRenderer::deform_into`](super::ClipRenderer::deform_into)).
    #[must_use]
    pub fn art(&self) -> &DeformedFrame {
        &self.art
    }

    pub(super) fn into_parts(self) -> (Pose, Vec<BoneDeform>, DeformedFrame) {
        (self.pose, self.deformers, self.art)
    }

    pub(super) fn sampled(&self) -> usize {
        self.frame
            .expect("ClipRenderer::sample_into comes before the other stages")
    }
}
