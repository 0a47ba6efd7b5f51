//! One frame at a time with reused storage, stage by stage: what a render keeps per thread so
//! that no frame allocates once the first is drawn, and what a benchmark times.
//!
//! The stages, in order: [`ClipRenderer::sample_into`] (the pose),
//! [`ClipRenderer::bend_into`] (each bone's deformer from the solved bends),
//! [`ClipRenderer::deform_into`] (the art bent and flattened) and [`ClipRenderer::paint`]
//! (pixels). [`ClipRenderer::render_with`] runs all four.

use tiny_skia::{Color, Pixmap, PixmapMut};

use super::clip::{ClipRenderer, RenderError};
use super::encode::{PngCompression, encode_png_into};
use super::stage;
use crate::anim::{self, Pose};
use crate::geom::DeformedFrame;
use crate::solve::BoneDeform;

/// The storage of one frame's pose, deformers and bent art, reused from frame to frame.
///
/// Keep one per thread. What it holds belongs to the last frame sampled into it.
#[derive(Clone, Debug, Default)]
pub struct FrameScratch {
    frame: Option<usize>,
    pose: Pose,
    deformers: Vec<BoneDeform>,
    art: DeformedFrame,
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

    /// Its deformers, indexed by bone (after [`ClipRenderer::bend_into`]).
    #[must_use]
    pub fn deformers(&self) -> &[BoneDeform] {
        &self.deformers
    }

    /// Its bent art (after [`ClipRenderer::deform_into`]).
    #[must_use]
    pub fn art(&self) -> &DeformedFrame {
        &self.art
    }

    pub(super) fn into_parts(self) -> (Pose, Vec<BoneDeform>, DeformedFrame) {
        (self.pose, self.deformers, self.art)
    }

    fn sampled(&self) -> usize {
        self.frame
            .expect("ClipRenderer::sample_into comes before the other stages")
    }
}

/// What one thread keeps from frame to frame to render and encode: the renderer's scratch, a
/// pixmap, and the encoder's buffers. After the first frame nothing is allocated.
#[derive(Debug)]
pub struct FrameWorker {
    /// Pose, deformers and bent art.
    pub scratch: FrameScratch,
    /// The canvas.
    pub pixmap: Pixmap,
    /// The pixels converted for the encoder.
    pub pixels: Vec<u8>,
    /// The last encoded frame's PNG bytes.
    pub png: Vec<u8>,
}

impl FrameWorker {
    /// A worker for `renderer`'s canvas size.
    ///
    /// # Errors
    /// [`RenderError::BadSize`] when the pixmap cannot be allocated.
    pub fn new(renderer: &ClipRenderer<'_>) -> Result<FrameWorker, RenderError> {
        let (width, height) = (renderer.settings().width, renderer.settings().height);
        Ok(FrameWorker {
            scratch: FrameScratch::default(),
            pixmap: Pixmap::new(width, height).ok_or(RenderError::BadSize {
                width,
                height,
                why: "tiny-skia cannot allocate it",
            })?,
            pixels: Vec::new(),
            png: Vec::new(),
        })
    }

    /// Draws `frame` into [`FrameWorker::pixmap`].
    ///
    /// # Errors
    /// As [`ClipRenderer::render_with`].
    pub fn render(&mut self, renderer: &ClipRenderer<'_>, frame: usize) -> Result<&Pixmap, RenderError> {
        renderer.render_with(frame, &mut self.scratch, &mut self.pixmap.as_mut())?;
        Ok(&self.pixmap)
    }

    /// Encodes the pixmap as PNG into [`FrameWorker::png`].
    ///
    /// # Errors
    /// As [`encode_png_into`].
    pub fn encode(&mut self, compression: PngCompression) -> Result<&[u8], RenderError> {
        encode_png_into(&self.pixmap, compression, &mut self.pixels, &mut self.png)?;
        Ok(&self.png)
    }
}

impl ClipRenderer<'_> {
    /// Whether the clip loops: then frames past its end are drawn too, as its later cycles
    /// (frame `frames()` is the second cycle's first), up to
    /// [`MAX_LOOPED_FRAME`](super::clip::MAX_LOOPED_FRAME). A later cycle has the first
    /// cycle's bends, and its pose travels on as [`anim::sample`] carries it.
    #[must_use]
    pub fn loops(&self) -> bool {
        self.rig.clip(self.clip).looping()
    }

    /// Stage 1: samples the pose of `frame` into `scratch`.
    ///
    /// # Errors
    /// [`RenderError::FrameOutOfRange`] for a frame past the end of a clip that does not loop.
    pub fn sample_into(&self, frame: usize, scratch: &mut FrameScratch) -> Result<(), RenderError> {
        self.check_frame(frame)?;
        scratch.frame = Some(frame);
        anim::sample_into(self.rig, Some(self.clip), frame as f32, &mut scratch.pose);
        Ok(())
    }

    /// Stage 2: each bone's deformer, from the solved bends of the sampled frame.
    ///
    /// # Panics
    /// If nothing was sampled into `scratch`.
    pub fn bend_into(&self, scratch: &mut FrameScratch) {
        let in_cycle = scratch.sampled() % self.frames();
        self.bends
            .deformers_into(self.rig, &scratch.pose, in_cycle, &mut scratch.deformers);
    }

    /// Stage 3: the art bent on the deformers and flattened to the settings' tolerance.
    ///
    /// # Panics
    /// If `scratch` has no deformers ([`ClipRenderer::bend_into`] first).
    pub fn deform_into(&self, scratch: &mut FrameScratch) {
        let tolerance = self.settings.tolerance_px / self.scale();
        self.prepared
            .deform_into(&scratch.deformers, tolerance, &mut scratch.art);
    }

    /// Stage 4: paints the prepared frame into a pixmap of the settings' size: background,
    /// ground, shadows, then the character.
    ///
    /// # Errors
    /// [`RenderError::SizeMismatch`].
    ///
    /// # Panics
    /// If nothing was sampled into `scratch`.
    pub fn paint(&self, scratch: &FrameScratch, pixmap: &mut PixmapMut<'_>) -> Result<(), RenderError> {
        let (w, h) = (self.settings.width, self.settings.height);
        if pixmap.width() != w || pixmap.height() != h {
            return Err(RenderError::SizeMismatch {
                width: w,
                height: h,
                found_width: pixmap.width(),
                found_height: pixmap.height(),
            });
        }
        let bg = self.settings.background;
        pixmap.fill(Color::from_rgba8(bg.r, bg.g, bg.b, bg.a));
        let transform = self.transform(scratch.sampled());
        if let Some(colour) = self.settings.ground {
            stage::draw_ground(&self.stage, colour, transform, pixmap);
        }
        if self.settings.shadows {
            stage::draw_shadows(&self.stage, &scratch.art, &scratch.pose, transform, pixmap);
        }
        super::draw_frame(&scratch.art, transform, pixmap);
        Ok(())
    }

    /// Stages 1 to 3: the pose, deformers and bent art of `frame` in `scratch`.
    ///
    /// # Errors
    /// [`RenderError::FrameOutOfRange`].
    pub fn prepare(&self, frame: usize, scratch: &mut FrameScratch) -> Result<(), RenderError> {
        self.sample_into(frame, scratch)?;
        self.bend_into(scratch);
        self.deform_into(scratch);
        Ok(())
    }

    /// Draws `frame` into `pixmap` reusing `scratch`: every stage. The pixels are the same
    /// whatever the scratch held before.
    ///
    /// # Errors
    /// [`RenderError::FrameOutOfRange`] or [`RenderError::SizeMismatch`].
    pub fn render_with(
        &self,
        frame: usize,
        scratch: &mut FrameScratch,
        pixmap: &mut PixmapMut<'_>,
    ) -> Result<(), RenderError> {
        let (w, h) = (self.settings.width, self.settings.height);
        if pixmap.width() != w || pixmap.height() != h {
            return Err(RenderError::SizeMismatch {
                width: w,
                height: h,
                found_width: pixmap.width(),
                found_height: pixmap.height(),
            });
        }
        self.prepare(frame, scratch)?;
        self.paint(scratch, pixmap)
    }
}
