//! [`ClipRenderer`]: a clip solved, framed once over all its frames, and drawn frame by frame.

use glam::Vec2;
use tiny_skia::{Pixmap, PixmapMut, Transform};

use super::frame::FrameScratch;
use super::overlay::Overlays;
use super::stage::{Caster, StagePlan};
use crate::anim::{self, Pose};
use crate::geom::{Bounds, DeformedFrame, PreparedRig};
use crate::rig2d::{ClipId, Rgba, Rig, YAxis};
use crate::solve::{BoneDeform, ClipBends, SolveOptions, deformers_into};

/// Largest canvas side in pixels.
pub const MAX_SIDE: u32 = 16_384;
/// Largest canvas area in pixels (256 MiB of RGBA).
pub const MAX_PIXELS: u64 = 1 << 26;
/// Frames of a looping clip are drawn up to here (its later cycles): below 2^24 a frame
/// number is exact as the `f32` time the clip is sampled at.
pub const MAX_LOOPED_FRAME: usize = 1 << 24;

/// Why a clip could not be rendered.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RenderError {
    /// The canvas size is zero or too large.
    #[error("canvas size {width}x{height} is not allowed: {why}")]
    BadSize {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// What is wrong with it.
        why: &'static str,
    },
    /// A setting is out of its range.
    #[error("render setting {what} must be {expected}, found {value}")]
    BadSetting {
        /// The field of [`RenderSettings`].
        what: &'static str,
        /// Its range, in words.
        expected: &'static str,
        /// The value given.
        value: f32,
    },
    /// A frame past the clip's end.
    #[error("frame {frame} is outside the clip (frames 0 to {})", .frames.saturating_sub(1))]
    FrameOutOfRange {
        /// The frame asked for.
        frame: usize,
        /// The clip's length.
        frames: usize,
    },
    /// The pixmap is not the size the renderer frames for.
    #[error("the pixmap is {found_width}x{found_height}, the renderer draws {width}x{height}")]
    SizeMismatch {
        /// Settings width.
        width: u32,
        /// Settings height.
        height: u32,
        /// Pixmap width.
        found_width: u32,
        /// Pixmap height.
        found_height: u32,
    },
    /// The PNG encoder failed.
    #[error("PNG encoding failed: {0}")]
    Encode(String),
}

/// Where the camera looks.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Framing {
    /// `Follow` when the root travels more than a quarter of the character's size over the
    /// clip, `Fit` otherwise.
    #[default]
    Auto,
    /// One fixed view holding the character on every frame of the clip.
    Fit,
    /// The camera moves with the x of the root (the rig's first bone; never its y, so the
    /// ground stays put), at one
    /// scale that holds the character on every frame: a travelling walk stays in frame while
    /// the ground's tick marks slide under it.
    Follow,
}

/// How a clip is drawn. `Default` gives the values written on each field.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderSettings {
    /// Canvas width in pixels. Default 512.
    pub width: u32,
    /// Canvas height in pixels. Default 512.
    pub height: u32,
    /// Background colour. Default `#f6f1e7`.
    pub background: Rgba,
    /// Ground line and tick colour; `None` draws no ground. Default `#b9ad98`.
    pub ground: Option<Rgba>,
    /// Contact shadows under the casters (see the rig's `stage`). Default `true`.
    pub shadows: bool,
    /// Fit or follow. Default [`Framing::Auto`].
    pub framing: Framing,
    /// Empty border on each side, as a fraction of the canvas's smaller side (0 to 0.45).
    /// Default 0.08.
    pub margin: f32,
    /// Largest distance in pixels between the drawn curves and the true bent curves
    /// (0.001 to 10). Default 0.1.
    pub tolerance_px: f32,
    /// The line of action and speed lines, beyond the paper. Default: none.
    pub overlays: Overlays,
}

impl Default for RenderSettings {
    fn default() -> Self {
        RenderSettings {
            width: 512,
            height: 512,
            background: Rgba {
                r: 0xf6,
                g: 0xf1,
                b: 0xe7,
                a: 255,
            },
            ground: Some(Rgba {
                r: 0xb9,
                g: 0xad,
                b: 0x98,
                a: 255,
            }),
            shadows: true,
            framing: Framing::Auto,
            margin: 0.08,
            tolerance_px: 0.1,
            overlays: Overlays::default(),
        }
    }
}

impl RenderSettings {
    /// The settings of one figure cell: `width` x `height`, the camera following the
    /// character's root at one scale for the whole clip, everything else default. Cells of
    /// one clip rendered with these (straight or bent) share scale, ground and joint places.
    #[must_use]
    pub fn cell(width: u32, height: u32) -> RenderSettings {
        RenderSettings {
            width,
            height,
            framing: Framing::Follow,
            ..RenderSettings::default()
        }
    }

    /// Checks the size and ranges.
    ///
    /// # Errors
    /// [`RenderError::BadSize`] or [`RenderError::BadSetting`].
    pub fn check(&self) -> Result<(), RenderError> {
        let bad = |why| RenderError::BadSize {
            width: self.width,
            height: self.height,
            why,
        };
        if self.width == 0 || self.height == 0 {
            return Err(bad("both sides must be at least 1 pixel"));
        }
        if self.width > MAX_SIDE || self.height > MAX_SIDE {
            return Err(bad("each side must be at most 16384 pixels"));
        }
        if u64::from(self.width) * u64::from(self.height) > MAX_PIXELS {
            return Err(bad("the canvas must have at most 67108864 pixels (64 Mpx)"));
        }
        if !(self.margin.is_finite() && (0.0..=0.45).contains(&self.margin)) {
            return Err(RenderError::BadSetting {
                what: "margin",
                expected: "from 0 to 0.45",
                value: self.margin,
            });
        }
        if !(self.tolerance_px.is_finite() && (0.001..=10.0).contains(&self.tolerance_px)) {
            return Err(RenderError::BadSetting {
                what: "tolerance_px",
                expected: "from 0.001 to 10",
                value: self.tolerance_px,
            });
        }
        Ok(())
    }
}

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
    scale: f32,
    /// The world point at the canvas centre (x relative to the root's x when following).
    centre: Vec2,
    follow: bool,
    root_x: Vec<f32>,
    /// How far the root's x moves over one cycle of a looping clip (0 for other clips).
    travel: f32,
    pub(super) stage: StagePlan,
}

/// A frame's art and skeleton, measured while framing.
struct Survey {
    bounds: Bounds,
    root_x: f32,
}

impl<'r> ClipRenderer<'r> {
    /// Solves `clip` of `rig` with `options` and frames it for `settings`.
    ///
    /// # Errors
    /// [`RenderError`] for settings out of range.
    pub fn new(
        rig: &'r Rig,
        clip: ClipId,
        options: &SolveOptions,
        settings: &RenderSettings,
    ) -> Result<ClipRenderer<'r>, RenderError> {
        settings.check()?;
        let prepared = PreparedRig::new(rig);
        let bends = ClipBends::solve(rig, clip, options);
        let own = if *options == SolveOptions::default() {
            None
        } else {
            Some(ClipBends::solve(rig, clip, &SolveOptions::default()))
        };
        let own = own.as_ref().unwrap_or(&bends);
        let up = match rig.y_axis() {
            YAxis::Up => 1.0,
            YAxis::Down => -1.0,
        };
        let frames = bends.frames();

        // Survey every frame, straight and with the rig's own bends.
        let setup = anim::sample(rig, None, 0.0);
        let size = joints_bounds(&setup).size().max_element().max(1e-3);
        let coarse = size * 2e-3;
        let leaves: Vec<Caster> = rig
            .bone_ids()
            .filter(|&b| rig.bone(b).children().is_empty())
            .map(|b| Caster::new(rig, b))
            .collect();
        let mut lowest_of_leaf = vec![f32::INFINITY; leaves.len()];
        let mut surveys = Vec::with_capacity(frames);
        let (mut pose, mut d, mut frame) = (Pose::default(), Vec::new(), DeformedFrame::default());
        for t in 0..frames {
            anim::sample_into(rig, Some(clip), t as f32, &mut pose);
            let mut bounds = joints_bounds(&pose);
            for bent in [false, true] {
                if bent {
                    own.deformers_into(rig, &pose, t, &mut d);
                } else {
                    deformers_into(rig, &pose, |_| None, &mut d);
                }
                prepared.deform_into(&d, coarse, &mut frame);
                if let Some(b) = frame.bounds() {
                    bounds = bounds.union(b);
                }
                for (leaf, low) in leaves.iter().zip(&mut lowest_of_leaf) {
                    *low = low.min(leaf.measure(&frame, &pose, up).low);
                }
            }
            surveys.push(Survey {
                bounds,
                root_x: pose.bones.first().map_or(0.0, |b| b.start.x),
            });
        }

        let lowest = surveys
            .iter()
            .map(|s| if up > 0.0 { s.bounds.min.y } else { -s.bounds.max.y })
            .fold(f32::INFINITY, f32::min);
        let ground = rig.stage().ground().unwrap_or(lowest * up);
        let relative = |s: &Survey| s.bounds.translate(Vec2::new(-s.root_x, 0.0));
        let union = |f: &dyn Fn(&Survey) -> Bounds| surveys.iter().map(f).reduce(Bounds::union);
        let rel = union(&relative).unwrap_or(Bounds::point(Vec2::ZERO));
        let abs = union(&|s: &Survey| s.bounds).unwrap_or(Bounds::point(Vec2::ZERO));
        let travel = surveys.iter().map(|s| s.root_x).fold(f32::NEG_INFINITY, f32::max)
            - surveys.iter().map(|s| s.root_x).fold(f32::INFINITY, f32::min);
        let follow = match settings.framing {
            Framing::Fit => false,
            Framing::Follow => true,
            Framing::Auto => travel > 0.25 * rel.size().max_element(),
        };
        // The character's size, for line weights, tick spacing and what counts as touching
        // the ground: its height, or half its width for a character lying down.
        let height = abs.size().y.max(0.5 * rel.size().x).max(1e-3);
        let casters = match rig.stage().shadows() {
            Some(bones) => bones.iter().map(|&b| Caster::new(rig, b)).collect(),
            None => leaves
                .into_iter()
                .zip(&lowest_of_leaf)
                .filter(|(_, low)| **low - ground * up <= 0.04 * height)
                .map(|(c, _)| c)
                .collect(),
        };
        let stage = StagePlan {
            ground,
            up,
            casters,
            spacing: nice_spacing(height * 0.3),
            height,
        };

        // Frame the character, the ground line and its ticks.
        let mut view = if follow { rel } else { abs };
        let tick = height * 0.05;
        view = view.union(Bounds::point(Vec2::new(view.min.x, ground - up * tick)));
        view = view.union(Bounds::point(Vec2::new(view.min.x, ground)));
        let (w, h) = (settings.width as f32, settings.height as f32);
        let m = settings.margin * w.min(h);
        let span = view.size().max(Vec2::splat(size * 1e-3));
        let scale = ((w - 2.0 * m).max(1.0) / span.x).min((h - 2.0 * m).max(1.0) / span.y);
        let travel = if rig.clip(clip).looping() {
            let root_at = |t: usize| {
                anim::sample(rig, Some(clip), t as f32)
                    .bones
                    .first()
                    .map_or(0.0, |b| b.start.x)
            };
            root_at(frames) - root_at(0)
        } else {
            0.0
        };
        Ok(ClipRenderer {
            rig,
            clip,
            bends,
            prepared,
            settings: *settings,
            options: *options,
            scale,
            centre: view.centre(),
            follow,
            root_x: surveys.iter().map(|s| s.root_x).collect(),
            travel,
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

    /// The stage (ground, ticks, shadow casters) fixed for the clip.
    pub(crate) fn stage(&self) -> &StagePlan {
        &self.stage
    }

    /// Pixels per rig unit.
    #[must_use]
    pub fn scale(&self) -> f32 {
        self.scale
    }

    /// Whether the camera follows the root.
    #[must_use]
    pub fn follows(&self) -> bool {
        self.follow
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
        let (cycle, local) = (frame / n, frame % n);
        assert!(cycle == 0 || self.loops(), "frame {frame} is past the clip's end");
        let mut centre = self.centre;
        if self.follow {
            centre.x += self.root_x[local];
        }
        if cycle > 0 {
            centre.x += cycle as f32 * self.travel;
        }
        let (w, h) = (self.settings.width as f32, self.settings.height as f32);
        let s = self.scale;
        let sy = s * -self.stage.up;
        Transform::from_row(s, 0.0, 0.0, sy, 0.5 * w - s * centre.x, 0.5 * h - sy * centre.y)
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

fn joints_bounds(pose: &Pose) -> Bounds {
    pose.bones
        .iter()
        .map(|b| Bounds::point(b.start).union(Bounds::point(b.end)))
        .reduce(Bounds::union)
        .unwrap_or(Bounds::point(Vec2::ZERO))
}

/// 1, 2 or 5 times a power of ten, near `x`.
fn nice_spacing(x: f32) -> f32 {
    if !(x > 0.0 && x.is_finite()) {
        return 1.0;
    }
    let p = 10f32.powf(x.log10().floor());
    let m = x / p;
    let n = if m < 1.5 {
        1.0
    } else if m < 3.5 {
        2.0
    } else if m < 7.5 {
        5.0
    } else {
        10.0
    };
    n * p
}
