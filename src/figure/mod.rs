//! The paper's figures and the pictures that compare straight and bent animation, as layouts
//! into pixmaps: labels in a shipped font, the interpolation-curve plot (Figure 8), the
//! straight/bent sheet (Figure 3), the `b_max` sweep (Figure 9) and side-by-side frames.
//! Turning them into files is the [`encode`](crate::encode) module's work (the animated
//! comparison is written through its GIF writer).
//!
//! Nothing here knows how a character is drawn: every composition takes a closure that renders
//! one cell into a [`tiny_skia::Pixmap`] of the size it is asked for, so the layout is tested
//! with plain rectangles and the renderer is tested on its own.

pub mod comparison;
pub mod curves;
mod curves_plot;
mod ghost;
pub mod sheet;
pub mod side_by_side;
pub mod text;

pub use comparison::{SheetRow, bmax_sweep, comparison_gif, comparison_rows, comparison_sheet, cycle_frames};
pub use curves::{CurvePlot, CurveSeries};
pub use curves_plot::{plot_curves, plot_curves_rgb};
pub use sheet::{SheetLayout, SheetStyle, SweepLayout, compose_sheet, compose_sweep};
pub use side_by_side::SideBySide;
pub use text::{Align, Font, TextStyle};

/// Why a figure or an animation could not be made.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum FigureError {
    /// A requested size is zero or too large for the output format.
    #[error("bad size {width}x{height}: {reason}")]
    BadSize {
        /// Requested width in pixels.
        width: u32,
        /// Requested height in pixels.
        height: u32,
        /// What was expected.
        reason: &'static str,
    },
    /// A cell renderer returned a pixmap of another size than the one asked for.
    #[error("{what} is {found_w}x{found_h}, expected {want_w}x{want_h}")]
    WrongCellSize {
        /// Which cell or frame.
        what: String,
        /// The size asked for.
        want_w: u32,
        /// The size asked for.
        want_h: u32,
        /// The size returned.
        found_w: u32,
        /// The size returned.
        found_h: u32,
    },
    /// An angle that is not a finite number of degrees from 0 to 180.
    #[error("bad angle {0}: expected a finite number of degrees from 0 to 180")]
    BadAngle(f32),
    /// A figure with nothing in it (no frames, no values, no curves).
    #[error("nothing to draw: {0}")]
    Empty(&'static str),
    /// Font data that is not a TrueType or OpenType font.
    #[error("the font data is not a TrueType or OpenType font")]
    BadFont,
    /// The plotting library failed.
    #[error("plot: {0}")]
    Plot(String),
    /// The animated comparison could not be encoded or written.
    #[error("encoding failed")]
    Encode(#[from] crate::encode::EncodeError),
    /// A frame of the character did not render.
    #[error(transparent)]
    Render(#[from] crate::render::RenderError),
}

/// A new pixmap, or [`FigureError::BadSize`] when a side is zero or the area overflows.
pub(crate) fn new_pixmap(width: u32, height: u32) -> Result<tiny_skia::Pixmap, FigureError> {
    tiny_skia::Pixmap::new(width, height).ok_or(FigureError::BadSize {
        width,
        height,
        reason: "expected both sides above 0 and a drawable area",
    })
}

/// Checks that a pixmap a closure returned has the size it was asked for.
pub(crate) fn check_cell(
    what: impl FnOnce() -> String,
    pixmap: &tiny_skia::Pixmap,
    want_w: u32,
    want_h: u32,
) -> Result<(), FigureError> {
    if pixmap.width() == want_w && pixmap.height() == want_h {
        Ok(())
    } else {
        Err(FigureError::WrongCellSize {
            what: what(),
            want_w,
            want_h,
            found_w: pixmap.width(),
            found_h: pixmap.height(),
        })
    }
}

/// The background of every figure, the walker's paper colour `#f6f1e7`.
#[must_use]
pub fn paper() -> tiny_skia::Color {
    tiny_skia::Color::from_rgba8(0xf6, 0xf1, 0xe7, 0xff)
}

/// The ink of labels, `#1d1a1f` (dark, not pure black, as the character's outline).
#[must_use]
pub fn ink() -> tiny_skia::Color {
    tiny_skia::Color::from_rgba8(0x1d, 0x1a, 0x1f, 0xff)
}

/// Thin separators and secondary labels, `#b9ad98` (the ground line's colour).
#[must_use]
pub fn rule() -> tiny_skia::Color {
    tiny_skia::Color::from_rgba8(0xb9, 0xad, 0x98, 0xff)
}

/// Frame numbers and other quiet labels, `#6d6459`: readable on the paper, quieter than ink.
#[must_use]
pub fn muted() -> tiny_skia::Color {
    tiny_skia::Color::from_rgba8(0x6d, 0x64, 0x59, 0xff)
}
