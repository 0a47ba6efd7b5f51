//! Pixels to files: one PNG encoder (RGB when the frame is opaque, the compression chosen),
//! and the outputs a clip's frames go to (a directory of PNG files, a looping APNG, a GIF
//! with one palette for the whole animation), all behind one [`FrameSink`] trait.
//!
//! Above `render` (it encodes the pixmaps the renderer draws) and below the command line; it
//! opens no file of its own: a sink writes to the [`std::io::Write`] it is given, or, for a
//! directory, through the function it is given that puts a file's bytes in place whole.
//!
//! ```
//! use toonbend::encode::{FrameEncoder, FrameSink, GifOptions, GifWriter, PngCompression, encode_png};
//!
//! let mut frame = tiny_skia::Pixmap::new(8, 8).unwrap();
//! frame.fill(tiny_skia::Color::from_rgba8(200, 40, 30, 255));
//! // A still: every pixel is opaque, so the PNG is RGB.
//! let png = encode_png(&frame, PngCompression::Fast)?;
//! assert_eq!(&png[1..4], b"PNG");
//!
//! // Frames to a sink: encoded where they are drawn, then accepted in order.
//! let mut bytes = Vec::new();
//! let mut gif = GifWriter::new(&mut bytes, 8, 8, 24.0, GifOptions::default())?;
//! let mut encoder = gif.encoder();
//! for t in 0..3 {
//!     let encoded = encoder.encode(t, &frame)?;
//!     gif.accept(t, encoded)?;
//! }
//! FrameSink::finish(gif)?;
//! assert!(bytes.starts_with(b"GIF89a"));
//! # Ok::<(), toonbend::encode::EncodeError>(())
//! ```

mod apng;
mod delays;
mod gif_writer;
mod palette;
mod png_dir;
mod sink;
mod still_png;
mod worker;

pub use apng::{ApngFrame, ApngFrameEncoder, ApngWriter};
pub use delays::FrameDelays;
pub use gif_writer::{
    EncodedGifFrame, GIF_MAX_FPS, GifFrame, GifFrameEncoder, GifOptions, GifSharedEncoder, GifWriter,
};
pub use palette::{Palette, PaletteBuilder, PaletteMapper};
pub use png_dir::{PngDirectory, PngFileEncoder, frame_file_name};
pub use sink::{FrameEncoder, FrameSink};
pub use still_png::{ParsePngCompressionError, PngCompression, PngEncoder, encode_png, encode_png_into};
pub use worker::PngFrameWorker;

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
fn check_frame(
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

#[cfg(test)]
mod anim_tests;
