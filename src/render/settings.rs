//! How a clip is drawn ([`RenderSettings`], [`Framing`]) and why it could not be
//! ([`RenderError`]).

use super::overlay::Overlays;
use crate::rig2d::Rgba;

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
    /// The memory of the clip's solve could not be reserved.
    #[error(transparent)]
    Memory(#[from] crate::solve::SolveMemoryError),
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

// The words of `--framing`.
crate::words::words!(Framing, "framing", { Auto => "auto", Fit => "fit", Follow => "follow" });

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
