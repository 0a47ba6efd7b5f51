//! Animated output, one frame at a time: GIF with one palette for the whole animation, and
//! lossless APNG. Both loop forever and time their frames from the clip's frame rate.

use std::io::Write;

use tiny_skia::Pixmap;

use super::FigureError;
use super::palette::{Palette, PaletteBuilder, PaletteMapper};

/// GIF delays are whole centiseconds, and viewers show a delay under 2 cs as 10 cs: so a GIF
/// cannot play faster than this.
pub const GIF_MAX_FPS: f32 = 50.0;

/// Per-frame delays in whole ticks (`ticks_per_second`) whose running total stays within half
/// a tick of the true time, so a clip lasts as long as it should: at 24 fps in centiseconds the
/// delays run 4, 4, 5, 4, 4, 4, ... and 24 frames last exactly 100 cs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameDelays {
    fps: f64,
    ticks_per_second: f64,
}

impl FrameDelays {
    /// Delays for `fps` frames per second counted in `ticks_per_second` ticks.
    pub fn new(fps: f32, ticks_per_second: u32) -> Result<FrameDelays, FigureError> {
        if !(fps.is_finite() && fps > 0.0) || ticks_per_second == 0 {
            return Err(FigureError::BadFps(fps));
        }
        Ok(FrameDelays {
            fps: f64::from(fps),
            ticks_per_second: f64::from(ticks_per_second),
        })
    }

    /// When frame `frame` starts, in ticks from the first frame, rounded.
    #[must_use]
    pub fn start(&self, frame: u64) -> u64 {
        (frame as f64 * self.ticks_per_second / self.fps).round() as u64
    }

    /// How long frame `frame` shows, in ticks.
    #[must_use]
    pub fn delay(&self, frame: u64) -> u64 {
        self.start(frame + 1) - self.start(frame)
    }
}

/// How a GIF is made.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GifOptions {
    /// How many of the first frames are held to build the palette. Default 16. Memory is about
    /// `sample_frames * width * height * 3` bytes; later frames are written as they come.
    pub sample_frames: usize,
    /// Palette entries, at most 256. Default 256.
    pub max_colors: usize,
    /// The colour under transparent pixels (a GIF here is opaque). Default the paper colour.
    pub matte: [u8; 3],
}

impl Default for GifOptions {
    fn default() -> Self {
        GifOptions {
            sample_frames: 16,
            max_colors: 256,
            matte: [0xf6, 0xf1, 0xe7],
        }
    }
}

enum GifState<W: Write> {
    /// Holding the first frames until the palette is built.
    Sampling {
        out: W,
        pending: Vec<Vec<u8>>,
        builder: Box<PaletteBuilder>,
    },
    Writing {
        encoder: gif::Encoder<W>,
        mapper: Box<PaletteMapper>,
    },
    /// Taken out while changing state; seen only after an error.
    Broken,
}

/// Writes a looping GIF frame by frame with one global palette.
///
/// ```
/// use toonbend::figure::{GifOptions, GifWriter};
/// let mut frame = tiny_skia::Pixmap::new(8, 8).unwrap();
/// let mut gif = GifWriter::new(Vec::new(), 8, 8, 24.0, GifOptions::default())?;
/// for shade in [0u8, 128, 255] {
///     frame.fill(tiny_skia::Color::from_rgba8(shade, 0, 0, 255));
///     gif.push(&frame)?;
/// }
/// let bytes = gif.finish()?;
/// assert!(bytes.starts_with(b"GIF89a"));
/// # Ok::<(), toonbend::figure::FigureError>(())
/// ```
pub struct GifWriter<W: Write> {
    width: u16,
    height: u16,
    delays: FrameDelays,
    frames: u64,
    options: GifOptions,
    state: GifState<W>,
    rgb: Vec<u8>,
    indices: Vec<u8>,
}

impl<W: Write> std::fmt::Debug for GifWriter<W> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GifWriter")
            .field("width", &self.width)
            .field("height", &self.height)
            .field("frames", &self.frames)
            .finish_non_exhaustive()
    }
}

fn gif_side(width: u32, height: u32) -> Result<(u16, u16), FigureError> {
    match (u16::try_from(width), u16::try_from(height)) {
        (Ok(w), Ok(h)) if w > 0 && h > 0 => Ok((w, h)),
        _ => Err(FigureError::BadSize {
            width,
            height,
            reason: "a GIF side must be from 1 to 65535 pixels",
        }),
    }
}

fn check_fps_for_gif(fps: f32) -> Result<FrameDelays, FigureError> {
    if fps > GIF_MAX_FPS {
        return Err(FigureError::BadFps(fps));
    }
    FrameDelays::new(fps, 100)
}

impl<W: Write> GifWriter<W> {
    /// A GIF of `width` x `height` at `fps` (at most [`GIF_MAX_FPS`]), its palette built from
    /// the first `options.sample_frames` frames.
    pub fn new(out: W, width: u32, height: u32, fps: f32, options: GifOptions) -> Result<Self, FigureError> {
        let (w, h) = gif_side(width, height)?;
        Ok(GifWriter {
            width: w,
            height: h,
            delays: check_fps_for_gif(fps)?,
            frames: 0,
            options: GifOptions {
                sample_frames: options.sample_frames.max(1),
                ..options
            },
            state: GifState::Sampling {
                out,
                pending: Vec::new(),
                builder: Box::new(PaletteBuilder::new()),
            },
            rgb: Vec::new(),
            indices: Vec::new(),
        })
    }

    /// A GIF with a palette chosen by the caller: every frame is written as it comes.
    pub fn with_palette(
        out: W,
        width: u32,
        height: u32,
        fps: f32,
        palette: Palette,
    ) -> Result<Self, FigureError> {
        let (w, h) = gif_side(width, height)?;
        let mut writer = GifWriter {
            width: w,
            height: h,
            delays: check_fps_for_gif(fps)?,
            frames: 0,
            options: GifOptions::default(),
            state: GifState::Broken,
            rgb: Vec::new(),
            indices: Vec::new(),
        };
        writer.state = writer.start(out, PaletteMapper::new(palette))?;
        Ok(writer)
    }

    /// How many frames were pushed.
    #[must_use]
    pub fn frames(&self) -> u64 {
        self.frames
    }

    /// The palette, once it is built (after `sample_frames` frames, or from the start).
    #[must_use]
    pub fn palette(&self) -> Option<&Palette> {
        match &self.state {
            GifState::Writing { mapper, .. } => Some(mapper.palette()),
            _ => None,
        }
    }

    fn start(&self, out: W, mapper: PaletteMapper) -> Result<GifState<W>, FigureError> {
        let mut encoder = gif::Encoder::new(out, self.width, self.height, &mapper.palette().to_rgb_bytes())?;
        encoder.set_repeat(gif::Repeat::Infinite)?;
        Ok(GifState::Writing {
            encoder,
            mapper: Box::new(mapper),
        })
    }

    /// Adds the next frame; it must be `width` x `height`.
    pub fn push(&mut self, frame: &Pixmap) -> Result<(), FigureError> {
        super::check_cell(
            || format!("GIF frame {}", self.frames),
            frame,
            u32::from(self.width),
            u32::from(self.height),
        )?;
        composite_rgb(frame, self.options.matte, &mut self.rgb);
        let sample_full = match &mut self.state {
            GifState::Sampling { pending, builder, .. } => {
                builder.add_rgb(&self.rgb);
                pending.push(std::mem::take(&mut self.rgb));
                self.frames += 1;
                pending.len() >= self.options.sample_frames
            }
            GifState::Writing { .. } => {
                let rgb = std::mem::take(&mut self.rgb);
                let written = self.write_rgb(&rgb);
                self.rgb = rgb;
                written?;
                self.frames += 1;
                false
            }
            GifState::Broken => return Err(broken()),
        };
        if sample_full {
            self.flush_sample()?;
        }
        Ok(())
    }

    /// Builds the palette from the held frames and writes them.
    fn flush_sample(&mut self) -> Result<(), FigureError> {
        if !matches!(self.state, GifState::Sampling { .. }) {
            return Ok(());
        }
        let GifState::Sampling {
            out,
            pending,
            builder,
        } = std::mem::replace(&mut self.state, GifState::Broken)
        else {
            unreachable!("checked above");
        };
        let mapper = PaletteMapper::new(builder.build(self.options.max_colors));
        self.state = self.start(out, mapper)?;
        for (i, rgb) in pending.iter().enumerate() {
            self.write_indexed_frame(rgb, i as u64)?;
        }
        Ok(())
    }

    fn write_rgb(&mut self, rgb: &[u8]) -> Result<(), FigureError> {
        self.write_indexed_frame(rgb, self.frames)
    }

    fn write_indexed_frame(&mut self, rgb: &[u8], index: u64) -> Result<(), FigureError> {
        let GifState::Writing { mapper, .. } = &mut self.state else {
            return Err(broken());
        };
        mapper.map_rgb(rgb, &mut self.indices);
        let lzw = lzw_frame(&self.indices);
        self.write_lzw(lzw, index)
    }

    /// Writes a compressed frame as frame `index`. Every frame goes through here, whoever
    /// compressed it, so the bytes do not depend on where the work was done.
    fn write_lzw(&mut self, lzw: Vec<u8>, index: u64) -> Result<(), FigureError> {
        let GifState::Writing { encoder, .. } = &mut self.state else {
            return Err(broken());
        };
        let delay = u16::try_from(self.delays.delay(index)).unwrap_or(u16::MAX);
        let frame = gif::Frame {
            delay,
            width: self.width,
            height: self.height,
            buffer: std::borrow::Cow::Owned(lzw),
            ..gif::Frame::default()
        };
        encoder.write_lzw_pre_encoded_frame(&frame)?;
        Ok(())
    }

    /// Once the palette is built, an encoder that does a frame's work (compositing, palette
    /// mapping, compression) away from the writer, on any thread; [`GifWriter::push_encoded`]
    /// then writes its result. `None` while the first frames are still held for the palette.
    #[must_use]
    pub fn frame_encoder(&self) -> Option<GifFrameEncoder> {
        match &self.state {
            GifState::Writing { mapper, .. } => Some(GifFrameEncoder {
                mapper: mapper.as_ref().clone(),
                matte: self.options.matte,
                width: self.width,
                height: self.height,
                rgb: Vec::new(),
                indices: Vec::new(),
            }),
            _ => None,
        }
    }

    /// Adds the next frame, encoded by an encoder from [`GifWriter::frame_encoder`] of this
    /// writer. The file is the same, byte for byte, as if the frame had been pushed.
    pub fn push_encoded(&mut self, frame: EncodedGifFrame) -> Result<(), FigureError> {
        if (frame.width, frame.height) != (self.width, self.height) {
            return Err(FigureError::WrongCellSize {
                what: format!("encoded GIF frame {}", self.frames),
                want_w: u32::from(self.width),
                want_h: u32::from(self.height),
                found_w: u32::from(frame.width),
                found_h: u32::from(frame.height),
            });
        }
        if !matches!(self.state, GifState::Writing { .. }) {
            return Err(FigureError::Io(std::io::Error::other(
                "an encoded GIF frame came before the palette was built",
            )));
        }
        self.write_lzw(frame.lzw, self.frames)?;
        self.frames += 1;
        Ok(())
    }

    /// Writes what is held, ends the file and returns the output.
    pub fn finish(mut self) -> Result<W, FigureError> {
        if self.frames == 0 {
            return Err(FigureError::Empty("a GIF needs at least one frame"));
        }
        self.flush_sample()?;
        match std::mem::replace(&mut self.state, GifState::Broken) {
            GifState::Writing { encoder, .. } => Ok(encoder.into_inner()?),
            _ => Err(broken()),
        }
    }
}

/// The work of one GIF frame once the palette is known, done on any thread: see
/// [`GifWriter::frame_encoder`].
#[derive(Clone)]
pub struct GifFrameEncoder {
    mapper: PaletteMapper,
    matte: [u8; 3],
    width: u16,
    height: u16,
    rgb: Vec<u8>,
    indices: Vec<u8>,
}

impl std::fmt::Debug for GifFrameEncoder {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("GifFrameEncoder")
            .field("width", &self.width)
            .field("height", &self.height)
            .finish_non_exhaustive()
    }
}

/// A frame composited, mapped to the palette and compressed, ready for
/// [`GifWriter::push_encoded`].
#[derive(Clone, Debug)]
pub struct EncodedGifFrame {
    width: u16,
    height: u16,
    lzw: Vec<u8>,
}

impl GifFrameEncoder {
    /// Encodes one frame of the writer's size.
    pub fn encode(&mut self, frame: &Pixmap) -> Result<EncodedGifFrame, FigureError> {
        super::check_cell(
            || "a GIF frame".to_string(),
            frame,
            u32::from(self.width),
            u32::from(self.height),
        )?;
        composite_rgb(frame, self.matte, &mut self.rgb);
        self.mapper.map_rgb(&self.rgb, &mut self.indices);
        Ok(EncodedGifFrame {
            width: self.width,
            height: self.height,
            lzw: lzw_frame(&self.indices),
        })
    }
}

/// Palette indices compressed as a GIF image block (with its minimum code size first).
fn lzw_frame(indices: &[u8]) -> Vec<u8> {
    let mut frame = gif::Frame {
        buffer: std::borrow::Cow::Borrowed(indices),
        ..gif::Frame::default()
    };
    frame.make_lzw_pre_encoded();
    frame.buffer.into_owned()
}

fn broken() -> FigureError {
    FigureError::Io(std::io::Error::other(
        "the GIF writer failed earlier and cannot continue",
    ))
}

/// The pixmap's colours over `matte`, as `r, g, b, ...` (exact for opaque pixels).
fn composite_rgb(frame: &Pixmap, matte: [u8; 3], out: &mut Vec<u8>) {
    out.clear();
    out.reserve(frame.pixels().len() * 3);
    for p in frame.pixels() {
        let keep = 255 - u32::from(p.alpha());
        let c = [p.red(), p.green(), p.blue()];
        for ch in 0..3 {
            // Premultiplied source over an opaque matte.
            out.push((u32::from(c[ch]) + (keep * u32::from(matte[ch]) + 127) / 255).min(255) as u8);
        }
    }
}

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
    fn new(fps: f32) -> Result<ApngDelay, FigureError> {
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
    pub fn new(out: W, width: u32, height: u32, fps: f32, frames: u32) -> Result<Self, FigureError> {
        if width == 0 || height == 0 || width > i32::MAX as u32 || height > i32::MAX as u32 {
            return Err(FigureError::BadSize {
                width,
                height,
                reason: "a PNG side must be from 1 to 2^31 - 1 pixels",
            });
        }
        if frames == 0 {
            return Err(FigureError::Empty("an APNG needs at least one frame"));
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
    pub fn push(&mut self, frame: &Pixmap) -> Result<(), FigureError> {
        super::check_cell(
            || format!("APNG frame {}", self.written),
            frame,
            self.width,
            self.height,
        )?;
        if self.written >= self.declared {
            return Err(FigureError::FrameCount {
                declared: self.declared,
                got: self.written + 1,
            });
        }
        let (num, den) = self.delay.fraction(u64::from(self.written));
        self.writer.set_frame_delay(num, den)?;
        self.rgba.clear();
        for p in frame.pixels() {
            let c = p.demultiply();
            self.rgba
                .extend_from_slice(&[c.red(), c.green(), c.blue(), c.alpha()]);
        }
        self.writer.write_image_data(&self.rgba)?;
        self.written += 1;
        Ok(())
    }

    /// Ends the file; an error when fewer frames were pushed than declared.
    pub fn finish(self) -> Result<(), FigureError> {
        if self.written != self.declared {
            return Err(FigureError::FrameCount {
                declared: self.declared,
                got: self.written,
            });
        }
        self.writer.finish()?;
        Ok(())
    }
}

#[cfg(test)]
#[path = "anim_out_tests.rs"]
mod tests;
