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
mod error;
mod gif_writer;
mod palette;
mod png_dir;
mod sink;
mod still_png;
mod worker;

pub use apng::{ApngFrame, ApngFrameEncoder, ApngWriter};
pub use delays::FrameDelays;
pub use error::EncodeError;
pub use gif_writer::{
    EncodedGifFrame, GIF_MAX_FPS, GifFrame, GifFrameEncoder, GifOptions, GifSharedEncoder, GifWriter,
};
pub use palette::{Palette, PaletteBuilder, PaletteMapper};
pub use png_dir::{PngDirectory, PngFileEncoder, frame_file_name};
pub use sink::{FrameEncoder, FrameSink};
pub use still_png::{ParsePngCompressionError, PngCompression, PngEncoder, encode_png, encode_png_into};
pub use worker::PngFrameWorker;

#[cfg(test)]
mod anim_tests;
