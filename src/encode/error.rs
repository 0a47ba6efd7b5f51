//! [`EncodeError`]: why pixels could not be encoded or written.

/// Why pixels could not be encoded or written.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum EncodeError {
    /// A size that is zero or too large for the output format.
    #[error("bad size {width}x{height}: {reason}")]
    BadSize {
        /// Requested width in pixels.
        width: u32,
        /// Requested height in pixels.
        height: u32,
        /// What was expected.
        reason: &'static str,
    },
    /// A frame rate that is not a positive finite number, or too fast for the format.
    #[error("bad frame rate {0}: expected a finite number above 0 (at most 50 for a GIF)")]
    BadFps(f32),
    /// A frame of another size than the output's.
    #[error("{what} is {found_w}x{found_h}, expected {want_w}x{want_h}")]
    WrongFrameSize {
        /// Which frame.
        what: String,
        /// The output's size.
        want_w: u32,
        /// The output's size.
        want_h: u32,
        /// The frame's size.
        found_w: u32,
        /// The frame's size.
        found_h: u32,
    },
    /// An animation got more frames than it was created for, or fewer at the end.
    #[error("the animation was declared with {declared} frames but got {got}")]
    FrameCount {
        /// Frames declared when the writer was made.
        declared: u32,
        /// Frames pushed.
        got: u32,
    },
    /// An output with nothing in it.
    #[error("nothing to write: {0}")]
    Empty(&'static str),
    /// A frame encoded for the GIF's palette came before the palette was built.
    #[error("an encoded GIF frame came before the palette was built")]
    NoPalette,
    /// A frame that was not made by an encoder of this sink.
    #[error("a frame came from the encoder of another sink")]
    ForeignFrame,
    /// The writer failed earlier and cannot go on.
    #[error("the writer failed earlier and cannot continue")]
    Broken,
    /// The PNG or APNG encoder failed.
    #[error("PNG encoding failed")]
    Png(#[from] ::png::EncodingError),
    /// The GIF encoder failed.
    #[error("GIF encoding failed")]
    Gif(#[from] ::gif::EncodingError),
    /// Writing the output failed.
    #[error("writing failed")]
    Io(#[from] std::io::Error),
}

/// [`EncodeError::WrongFrameSize`] unless `pixmap` is `width` x `height`.
pub(crate) fn check_frame(
    what: impl FnOnce() -> String,
    pixmap: &tiny_skia::Pixmap,
    width: u32,
    height: u32,
) -> Result<(), EncodeError> {
    if (pixmap.width(), pixmap.height()) == (width, height) {
        Ok(())
    } else {
        Err(EncodeError::WrongFrameSize {
            what: what(),
            want_w: width,
            want_h: height,
            found_w: pixmap.width(),
            found_h: pixmap.height(),
        })
    }
}
