//! [`ClipRenderer`]: a clip solved, framed once over all its frames, and drawn frame by frame.

use tiny_skia::{Pixmap, PixmapMut, Transform};

use super::camera::Camera;
use super::scratch::FrameScratch;
use super::settings::{MAX_LOOPED_FRAME, RenderError, RenderSettings};
use super::stage::StagePlan;
use crate::anim::Pose;
use crate::geom::{DeformedFrame, PreparedRig};
use crate::rig2d::{ClipId, Rig};
use crate::smoothing::Smoothing;
use crate::solve::{BoneDeform, ClipBends, SolveOptions};

/// A clip solved and framed, ready to draw any of its frames.
///
/// The framing (scale, camera, ground, shadow casters) is fixed once over *every* frame of the
/// clip, from the art drawn straight and with the rig's own bend settings, and never from the
/// [`SolveOptions`]: any range of frames renders exactly as in the full clip, and a straight
/// and a bent renderer of one clip with the same settings put every joint on the same pixel.
/// Rendering is deterministic: the same input gives the same pixels on any thread.
///
/// For a figure cell (one frame framed on the character at a given size), build a renderer
/// with [`RenderSettings::cell`] and call [`ClipRenderer::frame_pixmap`] for each frame; a
/// straight row and a bent row are two renderers that differ only in their options.
#[derive(Debug)]
pub struct ClipRenderer<'r> {
    pub(super) rig: &'r Rig,
    pub(super) clip: ClipId,
    pub(super) bends: ClipBends,
    pub(super) prepared: PreparedRig,
    pub(super) settings: RenderSettings,
    options: SolveOptions,
    camera: Camera,
    pub(super) stage: StagePlan,
}

impl<'r> ClipRenderer<'r> {
    /// Solves `clip` of `rig` with `options` and frames it for `settings`.
    ///
    /// # Errors
    /// [`RenderError`] for settings out of range, or a solve whose memory cannot be reserved.
    pub fn new(
        rig: &'r Rig,
        clip: ClipId,
        options: &SolveOptions,
        settings: &RenderSettings,
    ) -> Result<ClipRenderer<'r>, RenderError> {
        settings.check()?;
        let prepared = PreparedRig::new(rig);
        let bends = ClipBends::try_solve(rig, clip, options)?;
        // The camera is surveyed on one solve whatever the options, so that rows drawn with
        // different options line up: the paper's (its smoothing, rigid end art), on which
        // every frame was framed before the steady smoothing became the default.
        let survey = SolveOptions {
            smoothing: Some(Smoothing::Paper),
            follow_ends: false,
            ..SolveOptions::default()
        };
        let own = if *options == survey {
            None
        } else {
            Some(ClipBends::try_solve(rig, clip, &survey)?)
        };
        let own = own.as_ref().unwrap_or(&bends);
        let (camera, stage) = Camera::survey(rig, clip, &prepared, own, settings);
        Ok(ClipRenderer {
            rig,
            clip,
            bends,
            prepared,
            settings: *settings,
            options: *options,
            camera,
            stage,
        })
    }
    /// The rig drawn.
    #[must_use]
    pub fn rig(&self) -> &'r Rig {
        self.rig
    }

    /// Frames in the clip (one cycle; see [`ClipRenderer::loops`] for the later ones).
    #[must_use]
    pub fn frames(&self) -> usize {
        self.bends.frames()
    }

    /// The character's height in world units over the clip (what line weights follow).
    #[must_use]
    pub fn character_size(&self) -> f32 {
        self.stage.height
    }

    /// The clip drawn.
    #[must_use]
    pub fn clip(&self) -> ClipId {
        self.clip
    }

    /// The solved bends.
    #[must_use]
    pub fn bends(&self) -> &ClipBends {
        &self.bends
    }

    /// The settings framed for.
    #[must_use]
    pub fn settings(&self) -> &RenderSettings {
        &self.settings
    }

    /// The options the clip was solved with.
    #[must_use]
    pub fn options(&self) -> &SolveOptions {
        &self.options
    }

    /// Pixels per rig unit.
    #[must_use]
    pub fn scale(&self) -> f32 {
        self.camera.scale
    }

    /// Whether the camera follows the root.
    #[must_use]
    pub fn follows(&self) -> bool {
        self.camera.follow
    }

    /// The y of the ground line in world axes.
    #[must_use]
    pub fn ground(&self) -> f32 {
        self.stage.ground
    }

    /// The world-to-pixel transform of `frame` (y flipped when the rig's y is up).
    ///
    /// A later cycle of a looping clip is framed as the first, moved on by the clip's travel
    /// per cycle: the character is drawn on the same pixels, and the ground's ticks slide on.
    ///
    /// # Panics
    /// If `frame` is past the end of a clip that does not loop.
    #[must_use]
    pub fn transform(&self, frame: usize) -> Transform {
        let n = self.frames();
        assert!(frame < n || self.loops(), "frame {frame} is past the clip's end");
        self.camera.transform(frame, n, self.stage.up)
    }

    pub(super) fn check_frame(&self, frame: usize) -> Result<(), RenderError> {
        if frame < self.frames() || (self.loops() && frame < MAX_LOOPED_FRAME) {
            Ok(())
        } else {
            Err(RenderError::FrameOutOfRange {
                frame,
                frames: self.frames(),
            })
        }
    }

    /// The pose, deformers and bent art of `frame`, flattened to the settings' tolerance.
    ///
    /// # Errors
    /// [`RenderError::FrameOutOfRange`].
    pub fn deform(&self, frame: usize) -> Result<(Pose, Vec<BoneDeform>, DeformedFrame), RenderError> {
        let mut scratch = FrameScratch::default();
        self.prepare(frame, &mut scratch)?;
        Ok(scratch.into_parts())
    }

    /// Draws `frame` into a caller-owned pixmap of the settings' size: background, ground,
    /// shadows, then the character. [`ClipRenderer::render_with`] does the same reusing a
    /// [`FrameScratch`].
    ///
    /// # Errors
    /// [`RenderError::FrameOutOfRange`] or [`RenderError::SizeMismatch`].
    pub fn render_into(&self, frame: usize, pixmap: &mut PixmapMut<'_>) -> Result<(), RenderError> {
        self.render_with(frame, &mut FrameScratch::default(), pixmap)
    }

    /// [`ClipRenderer::render_into`] a [`Pixmap`].
    ///
    /// # Errors
    /// As [`ClipRenderer::render_into`].
    pub fn render_frame(&self, frame: usize, pixmap: &mut Pixmap) -> Result<(), RenderError> {
        self.render_into(frame, &mut pixmap.as_mut())
    }

    /// `frame` in a new pixmap of the settings' size.
    ///
    /// # Errors
    /// [`RenderError::FrameOutOfRange`].
    pub fn frame_pixmap(&self, frame: usize) -> Result<Pixmap, RenderError> {
        self.check_frame(frame)?;
        let mut pixmap =
            Pixmap::new(self.settings.width, self.settings.height).ok_or(RenderError::BadSize {
                width: self.settings.width,
                height: self.settings.height,
                why: "tiny-skia cannot allocate it",
            })?;
        self.render_frame(frame, &mut pixmap)?;
        Ok(pixmap)
    }
}
