//! [`FigureError`]: why a figure could not be made, and the checks of the pixmaps a layout is
//! given.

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
