//! One frame at a time with reused storage, stage by stage: what a render keeps per thread so
//! that no frame allocates once the first is drawn, and what a benchmark times.
//!
//! The stages, in order: [`ClipRenderer::sample_into`] (the pose),
//! [`ClipRenderer::bend_into`] (each bone's deformer from the solved bends),
//! [`ClipRenderer::deform_into`] (the art bent and flattened) and [`ClipRenderer::paint`]
//! (pixels). [`ClipRenderer::render_with`] runs all four.

use tiny_skia::{Pixmap, PixmapMut};

use super::clip::ClipRenderer;
use super::compose::{Scene, paint_scene};
use super::scratch::FrameScratch;
use super::settings::RenderError;
use super::skia::PixmapPainter;
use super::{overlay, stage};
use crate::anim;
use crate::geom;

/// What one thread keeps from frame to frame to render: the renderer's scratch and a pixmap.
/// After the first frame nothing is allocated.
#[derive(Debug)]
pub struct FrameWorker {
    /// Pose, deformers and bent art.
    pub scratch: FrameScratch,
    /// The canvas.
    pub pixmap: Pixmap,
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
}

impl ClipRenderer<'_> {
    /// Whether the clip loops: then frames past its end are drawn too, as its later cycles
    /// (frame `frames()` is the second cycle's first), up to
    /// [`MAX_LOOPED_FRAME`](super::MAX_LOOPED_FRAME). A later cycle has the first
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

    /// What the prepared frame shows, ready for any [`Painter`](super::Painter): the
    /// background, ground, shadows, the character's strokes and the overlays the settings
    /// ask for, in painting order.
    ///
    /// # Panics
    /// If nothing was sampled into `scratch`.
    #[must_use]
    pub fn scene<'s>(&self, scratch: &'s FrameScratch) -> Scene<'s> {
        let frame = scratch.sampled();
        let transform = self.transform(frame);
        let (w, h) = (self.settings.width, self.settings.height);
        let overlays = &self.settings.overlays;
        Scene {
            width: w,
            height: h,
            background: self.settings.background,
            transform,
            ground: self.settings.ground.map(|colour| {
                (
                    stage::ground_marks(&self.stage, transform, w as f32, h as f32),
                    colour,
                )
            }),
            shadows: if self.settings.shadows {
                stage::shadow_ovals(&self.stage, &scratch.art, &scratch.pose, transform)
            } else {
                Vec::new()
            },
            strokes: scratch.art.strokes(),
            fades: overlays.motion_lines.as_ref().map_or_else(Vec::new, |settings| {
                let lines = geom::speed_lines(self.rig, self.clip, frame, self.stage.height, settings);
                overlay::place_speed_lines(self.rig, &scratch.art, &lines)
            }),
            line_of_action: overlays
                .line_of_action
                .then(|| overlay::line_of_action_line(self.rig, &scratch.pose, self.stage.height / 45.0))
                .flatten(),
        }
    }

    /// Stage 4: paints the prepared frame into a pixmap of the settings' size: background,
    /// ground, shadows, then the character ([`ClipRenderer::scene`] through a
    /// [`PixmapPainter`]).
    ///
    /// # Errors
    /// [`RenderError::SizeMismatch`].
    ///
    /// # Panics
    /// If nothing was sampled into `scratch`.
    pub fn paint(&self, scratch: &FrameScratch, pixmap: &mut PixmapMut<'_>) -> Result<(), RenderError> {
        self.check_canvas(pixmap)?;
        paint_scene(&self.scene(scratch), &mut PixmapPainter::new(pixmap));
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
        // Checked before the work of preparing, and again by `paint`, which is public too.
        self.check_canvas(pixmap)?;
        self.prepare(frame, scratch)?;
        self.paint(scratch, pixmap)
    }

    /// [`RenderError::SizeMismatch`] unless `pixmap` has the settings' size.
    fn check_canvas(&self, pixmap: &PixmapMut<'_>) -> Result<(), RenderError> {
        let (w, h) = (self.settings.width, self.settings.height);
        if pixmap.width() != w || pixmap.height() != h {
            return Err(RenderError::SizeMismatch {
                width: w,
                height: h,
                found_width: pixmap.width(),
                found_height: pixmap.height(),
            });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::render::RenderSettings;
    use crate::solve::SolveOptions;

    fn walker() -> crate::Rig {
        crate::Rig::from_json(include_str!("../../examples/walk_cycle/walker.json")).unwrap()
    }

    #[test]
    fn a_reused_worker_draws_the_pixels_of_a_fresh_render() {
        let rig = walker();
        let clip = rig.clip_id("walk").unwrap();
        let settings = RenderSettings {
            width: 80,
            height: 96,
            ..RenderSettings::default()
        };
        let r = ClipRenderer::new(&rig, clip, &SolveOptions::default(), &settings).unwrap();
        let mut w = FrameWorker::new(&r).unwrap();
        // Out of order, so that every frame follows one with other art in the buffers.
        for t in [17, 3, 27, 0, 9, 3] {
            let fresh = r.frame_pixmap(t).unwrap();
            assert_eq!(w.render(&r, t).unwrap().data(), fresh.data(), "frame {t}");
        }
    }

    #[test]
    fn a_later_cycle_puts_the_character_on_the_pixels_of_the_first() {
        let rig = walker();
        let clip = rig.clip_id("walk").unwrap();
        let settings = RenderSettings {
            width: 96,
            height: 96,
            ground: None,
            shadows: false,
            ..RenderSettings::default()
        };
        let r = ClipRenderer::new(&rig, clip, &SolveOptions::default(), &settings).unwrap();
        assert!(r.loops() && r.follows(), "the walk travels and is followed");
        let n = r.frames();
        let (mut a, mut b) = (FrameScratch::default(), FrameScratch::default());
        for t in [0, 5, n - 1] {
            let first = r.frame_pixmap(t).unwrap();
            let third = r.frame_pixmap(t + 2 * n).unwrap();
            // The character travelled two cycles on and the camera with it.
            r.prepare(t, &mut a).unwrap();
            r.prepare(t + 2 * n, &mut b).unwrap();
            let moved = b.pose().bones[0].start.x - a.pose().bones[0].start.x;
            assert!(moved > 1.0, "frame {t}: the root moved {moved}");
            let off = first
                .data()
                .iter()
                .zip(third.data())
                .filter(|(x, y)| x.abs_diff(**y) > 2)
                .count();
            assert!(off <= 4, "frame {t}: {off} channels differ");
        }
        // The bends of a later cycle are the first cycle's.
        r.bend_into(&mut b);
        r.prepare(n - 1, &mut a).unwrap();
        let bent = |s: &FrameScratch| s.deformers().iter().map(|d| d.arc.bend()).collect::<Vec<_>>();
        assert_eq!(bent(&a), bent(&b));
    }

    #[test]
    fn a_clip_that_does_not_loop_ends_at_its_last_frame() {
        let rig = walker();
        let clip = rig.clip_id("throw").unwrap();
        let r = ClipRenderer::new(
            &rig,
            clip,
            &SolveOptions::default(),
            &RenderSettings::cell(32, 32),
        )
        .unwrap();
        assert!(!r.loops());
        let n = r.frames();
        assert!(r.frame_pixmap(n - 1).is_ok());
        assert!(matches!(
            r.sample_into(n, &mut FrameScratch::default()),
            Err(RenderError::FrameOutOfRange { frame, frames }) if frame == n && frames == n
        ));
    }
}
