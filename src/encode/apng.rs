//! Lossless animated PNG, one frame at a time: 8-bit RGBA, looping, timed from the clip's
//! frame rate. Driven as a [`FrameSink`], each frame is demultiplied on the thread that drew
//! it and compressed by the writer, in order.

use std::io::Write;

use tiny_skia::Pixmap;

use super::delays::FrameDelays;
use super::error::{EncodeError, check_frame};
use super::sink::{FrameEncoder, FrameSink};
use super::still_png::straight_rgba;

/// Writes a looping, lossless APNG frame by frame (8-bit RGBA, straight alpha).
///
/// The frame count is part of the APNG header, so it is given up front.
pub struct ApngWriter<W: Write> {
    writer: png::Writer<W>,
    width: u32,
    height: u32,
    declared: u32,
    written: u32,
    delay: ApngDelay,
    rgba: Vec<u8>,
}

impl<W: Write> std::fmt::Debug for ApngWriter<W> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ApngWriter")
            .field("width", &self.width)
            .field("height", &self.height)
            .field("declared", &self.declared)
            .field("written", &self.written)
            .finish_non_exhaustive()
    }
}

/// An integer frame rate is exact as `1/fps`; any other is counted in milliseconds.
#[derive(Clone, Copy, Debug)]
enum ApngDelay {
    PerFrame(u16),
    Millis(FrameDelays),
}

impl ApngDelay {
    fn new(fps: f32) -> Result<ApngDelay, EncodeError> {
        let delays = FrameDelays::new(fps, 1000)?;
        if fps.fract() == 0.0 && fps <= f32::from(u16::MAX) {
            Ok(ApngDelay::PerFrame(fps as u16))
        } else {
            Ok(ApngDelay::Millis(delays))
        }
    }

    /// The `(numerator, denominator)` of frame `frame`'s delay in seconds.
    fn fraction(self, frame: u64) -> (u16, u16) {
        match self {
            ApngDelay::PerFrame(fps) => (1, fps),
            ApngDelay::Millis(d) => (u16::try_from(d.delay(frame)).unwrap_or(u16::MAX), 1000),
        }
    }
}

impl<W: Write> ApngWriter<W> {
    /// An APNG of `frames` frames of `width` x `height` at `fps`.
    ///
    /// # Errors
    /// [`EncodeError::BadSize`], [`EncodeError::Empty`] for no frames, [`EncodeError::BadFps`],
    /// or [`EncodeError::Png`].
    pub fn new(out: W, width: u32, height: u32, fps: f32, frames: u32) -> Result<Self, EncodeError> {
        if width == 0 || height == 0 || width > i32::MAX as u32 || height > i32::MAX as u32 {
            return Err(EncodeError::BadSize {
                width,
                height,
                reason: "a PNG side must be from 1 to 2^31 - 1 pixels",
            });
        }
        if frames == 0 {
            return Err(EncodeError::Empty("an APNG needs at least one frame"));
        }
        let delay = ApngDelay::new(fps)?;
        let mut encoder = png::Encoder::new(out, width, height);
        encoder.set_color(png::ColorType::Rgba);
        encoder.set_depth(png::BitDepth::Eight);
        encoder.set_compression(png::Compression::Balanced);
        encoder.set_animated(frames, 0)?;
        let (num, den) = delay.fraction(0);
        encoder.set_frame_delay(num, den)?;
        Ok(ApngWriter {
            writer: encoder.write_header()?,
            width,
            height,
            declared: frames,
            written: 0,
            delay,
            rgba: Vec::new(),
        })
    }

    /// Adds the next frame; it must be `width` x `height`.
    ///
    /// # Errors
    /// [`EncodeError::WrongFrameSize`], [`EncodeError::FrameCount`] past the frames declared,
    /// or a write that fails.
    pub fn push(&mut self, frame: &Pixmap) -> Result<(), EncodeError> {
        check_frame(
            || format!("APNG frame {}", self.written),
            frame,
            self.width,
            self.height,
        )?;
        let mut rgba = std::mem::take(&mut self.rgba);
        straight_rgba(frame, &mut rgba);
        let written = self.write_rgba(&rgba);
        self.rgba = rgba;
        written
    }

    /// Writes the next frame's straight RGBA.
    fn write_rgba(&mut self, rgba: &[u8]) -> Result<(), EncodeError> {
        if self.written >= self.declared {
            return Err(EncodeError::FrameCount {
                declared: self.declared,
                got: self.written + 1,
            });
        }
        let (num, den) = self.delay.fraction(u64::from(self.written));
        self.writer.set_frame_delay(num, den)?;
        self.writer.write_image_data(rgba)?;
        self.written += 1;
        Ok(())
    }

    /// Ends the file.
    ///
    /// # Errors
    /// [`EncodeError::FrameCount`] when fewer frames were pushed than declared, or a write that
    /// fails.
    pub fn finish(self) -> Result<(), EncodeError> {
        if self.written != self.declared {
            return Err(EncodeError::FrameCount {
                declared: self.declared,
                got: self.written,
            });
        }
        self.writer.finish()?;
        Ok(())
    }
}

/// A frame on its way to an [`ApngWriter`] driven as a [`FrameSink`]: its straight RGBA.
#[derive(Clone, Debug)]
pub struct ApngFrame {
    width: u32,
    height: u32,
    rgba: Vec<u8>,
}

/// A drawing thread's half of an [`ApngWriter`]: demultiplies frames of the writer's size.
#[derive(Clone, Copy, Debug)]
pub struct ApngFrameEncoder {
    width: u32,
    height: u32,
}

impl FrameEncoder for ApngFrameEncoder {
    type Encoded = ApngFrame;

    fn encode(&mut self, frame: usize, pixmap: &Pixmap) -> Result<ApngFrame, EncodeError> {
        check_frame(|| format!("APNG frame {frame}"), pixmap, self.width, self.height)?;
        let mut rgba = Vec::new();
        straight_rgba(pixmap, &mut rgba);
        Ok(ApngFrame {
            width: self.width,
            height: self.height,
            rgba,
        })
    }
}

/// The file is the same, byte for byte, as if every frame had been [pushed](ApngWriter::push).
impl<W: Write + Send> FrameSink for ApngWriter<W> {
    type Encoded = ApngFrame;
    type Encoder = ApngFrameEncoder;

    fn encoder(&self) -> ApngFrameEncoder {
        ApngFrameEncoder {
            width: self.width,
            height: self.height,
        }
    }

    fn accept(&mut self, _: usize, frame: ApngFrame) -> Result<(), EncodeError> {
        if (frame.width, frame.height) != (self.width, self.height) {
            return Err(EncodeError::ForeignFrame);
        }
        self.write_rgba(&frame.rgba)
    }

    fn finish(self) -> Result<(), EncodeError> {
        ApngWriter::finish(self)
    }
}
