//! GIF output one frame at a time, with one palette for the whole animation, built from the
//! first frames; later frames are composited, mapped and compressed on any thread (a
//! [`GifSharedEncoder`]), and the file's bytes do not depend on where that work was done.

use std::io::Write;
use std::sync::{Arc, OnceLock};

use tiny_skia::Pixmap;

use super::delays::FrameDelays;
use super::error::{EncodeError, check_frame};
use super::palette::{Palette, PaletteBuilder, PaletteMapper};
use super::sink::{FrameEncoder, FrameSink};

/// GIF delays are whole centiseconds, and viewers show a delay under 2 cs as 10 cs: so a GIF
/// cannot play faster than this.
pub const GIF_MAX_FPS: f32 = 50.0;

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
/// use toonbend::encode::{GifOptions, GifWriter};
/// let mut frame = tiny_skia::Pixmap::new(8, 8).unwrap();
/// let mut gif = GifWriter::new(Vec::new(), 8, 8, 24.0, GifOptions::default())?;
/// for shade in [0u8, 128, 255] {
///     frame.fill(tiny_skia::Color::from_rgba8(shade, 0, 0, 255));
///     gif.push(&frame)?;
/// }
/// let bytes = gif.finish()?;
/// assert!(bytes.starts_with(b"GIF89a"));
/// # Ok::<(), toonbend::encode::EncodeError>(())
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
    /// The frame encoder, for the writer's [`GifSharedEncoder`]s once the palette is built.
    shared: Arc<OnceLock<GifFrameEncoder>>,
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

fn gif_side(width: u32, height: u32) -> Result<(u16, u16), EncodeError> {
    match (u16::try_from(width), u16::try_from(height)) {
        (Ok(w), Ok(h)) if w > 0 && h > 0 => Ok((w, h)),
        _ => Err(EncodeError::BadSize {
            width,
            height,
            reason: "a GIF side must be from 1 to 65535 pixels",
        }),
    }
}

fn check_fps_for_gif(fps: f32) -> Result<FrameDelays, EncodeError> {
    if fps > GIF_MAX_FPS {
        return Err(EncodeError::BadFps(fps));
    }
    FrameDelays::new(fps, 100)
}

impl<W: Write> GifWriter<W> {
    /// A GIF of `width` x `height` at `fps` (at most [`GIF_MAX_FPS`]), its palette built from
    /// the first `options.sample_frames` frames.
    ///
    /// # Errors
    /// [`EncodeError::BadSize`] for a side of 0 or above 65535, [`EncodeError::BadFps`], or
    /// [`EncodeError::Gif`].
    pub fn new(out: W, width: u32, height: u32, fps: f32, options: GifOptions) -> Result<Self, EncodeError> {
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
            shared: Arc::default(),
        })
    }

    /// A GIF with a palette chosen by the caller: every frame is written as it comes.
    ///
    /// # Errors
    /// As [`GifWriter::new`].
    pub fn with_palette(
        out: W,
        width: u32,
        height: u32,
        fps: f32,
        palette: Palette,
    ) -> Result<Self, EncodeError> {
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
            shared: Arc::default(),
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

    fn start(&self, out: W, mapper: PaletteMapper) -> Result<GifState<W>, EncodeError> {
        let mut encoder = gif::Encoder::new(out, self.width, self.height, &mapper.palette().to_rgb_bytes())?;
        encoder.set_repeat(gif::Repeat::Infinite)?;
        Ok(GifState::Writing {
            encoder,
            mapper: Box::new(mapper),
        })
    }

    /// Adds the next frame; it must be `width` x `height`.
    ///
    /// # Errors
    /// [`EncodeError::WrongFrameSize`], or a write that fails.
    pub fn push(&mut self, frame: &Pixmap) -> Result<(), EncodeError> {
        check_frame(
            || format!("GIF frame {}", self.frames),
            frame,
            u32::from(self.width),
            u32::from(self.height),
        )?;
        let mut rgb = std::mem::take(&mut self.rgb);
        composite_rgb(frame, self.options.matte, &mut rgb);
        self.push_rgb(rgb)
    }

    /// Adds the next frame composited over the matte (`width * height * 3` bytes): held for
    /// the palette, or written (and its buffer kept for the next frame).
    fn push_rgb(&mut self, rgb: Vec<u8>) -> Result<(), EncodeError> {
        let sample_full = match &mut self.state {
            GifState::Sampling { pending, builder, .. } => {
                builder.add_rgb(&rgb);
                pending.push(rgb);
                self.frames += 1;
                pending.len() >= self.options.sample_frames
            }
            GifState::Writing { .. } => {
                let written = self.write_indexed_frame(&rgb, self.frames);
                self.rgb = rgb;
                written?;
                self.frames += 1;
                false
            }
            GifState::Broken => return Err(EncodeError::Broken),
        };
        if sample_full {
            self.flush_sample()?;
        }
        Ok(())
    }

    /// Builds the palette from the held frames and writes them.
    fn flush_sample(&mut self) -> Result<(), EncodeError> {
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

    fn write_indexed_frame(&mut self, rgb: &[u8], index: u64) -> Result<(), EncodeError> {
        let GifState::Writing { mapper, .. } = &mut self.state else {
            return Err(EncodeError::Broken);
        };
        mapper.map_rgb(rgb, &mut self.indices);
        let lzw = lzw_frame(&self.indices);
        self.write_lzw(lzw, index)
    }

    /// Writes a compressed frame as frame `index`. Every frame goes through here, whoever
    /// compressed it, so the bytes do not depend on where the work was done.
    fn write_lzw(&mut self, lzw: Vec<u8>, index: u64) -> Result<(), EncodeError> {
        let GifState::Writing { encoder, .. } = &mut self.state else {
            return Err(EncodeError::Broken);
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
    ///
    /// # Errors
    /// [`EncodeError::WrongFrameSize`], [`EncodeError::NoPalette`], or a write that fails.
    pub fn push_encoded(&mut self, frame: EncodedGifFrame) -> Result<(), EncodeError> {
        if (frame.width, frame.height) != (self.width, self.height) {
            return Err(EncodeError::WrongFrameSize {
                what: format!("encoded GIF frame {}", self.frames),
                want_w: u32::from(self.width),
                want_h: u32::from(self.height),
                found_w: u32::from(frame.width),
                found_h: u32::from(frame.height),
            });
        }
        if !matches!(self.state, GifState::Writing { .. }) {
            return Err(EncodeError::NoPalette);
        }
        self.write_lzw(frame.lzw, self.frames)?;
        self.frames += 1;
        Ok(())
    }

    /// Writes what is held, ends the file and returns the output.
    ///
    /// # Errors
    /// [`EncodeError::Empty`] when no frame was pushed, or a write that fails.
    pub fn finish(mut self) -> Result<W, EncodeError> {
        if self.frames == 0 {
            return Err(EncodeError::Empty("a GIF needs at least one frame"));
        }
        self.flush_sample()?;
        match std::mem::replace(&mut self.state, GifState::Broken) {
            GifState::Writing { encoder, .. } => Ok(encoder.into_inner()?),
            _ => Err(EncodeError::Broken),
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
    ///
    /// # Errors
    /// [`EncodeError::WrongFrameSize`].
    pub fn encode(&mut self, frame: &Pixmap) -> Result<EncodedGifFrame, EncodeError> {
        check_frame(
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

/// The pixmap's colours over `matte`, as `r, g, b, ...` (exact for opaque pixels).
pub(super) fn composite_rgb(frame: &Pixmap, matte: [u8; 3], out: &mut Vec<u8>) {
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

/// A frame on its way to a [`GifWriter`] driven as a [`FrameSink`]: mapped and compressed
/// when the palette was known where it was drawn, else composited and left for the writer.
#[derive(Clone, Debug)]
pub struct GifFrame(GifFrameKind);

#[derive(Clone, Debug)]
enum GifFrameKind {
    /// Composited over the matte, for the palette's sample or for the writer to map.
    Rgb { width: u16, height: u16, rgb: Vec<u8> },
    /// Ready to write.
    Encoded(EncodedGifFrame),
}

/// A drawing thread's half of a [`GifWriter`]: composites frames until the writer's palette
/// is built, then maps and compresses them too, with its own copy of the
/// [`GifFrameEncoder`] the writer shares.
#[derive(Clone, Debug)]
pub struct GifSharedEncoder {
    shared: Arc<OnceLock<GifFrameEncoder>>,
    local: Option<GifFrameEncoder>,
    width: u16,
    height: u16,
    matte: [u8; 3],
}

impl FrameEncoder for GifSharedEncoder {
    type Encoded = GifFrame;

    fn encode(&mut self, frame: usize, pixmap: &Pixmap) -> Result<GifFrame, EncodeError> {
        if self.local.is_none() {
            self.local = self.shared.get().cloned();
        }
        if let Some(encoder) = &mut self.local {
            return Ok(GifFrame(GifFrameKind::Encoded(encoder.encode(pixmap)?)));
        }
        let (width, height) = (self.width, self.height);
        check_frame(
            || format!("GIF frame {frame}"),
            pixmap,
            u32::from(width),
            u32::from(height),
        )?;
        let mut rgb = Vec::new();
        composite_rgb(pixmap, self.matte, &mut rgb);
        Ok(GifFrame(GifFrameKind::Rgb { width, height, rgb }))
    }
}

impl<W: Write> GifWriter<W> {
    /// Hands the frame encoder to the writer's [`GifSharedEncoder`]s once there is one.
    fn share_palette(&self) {
        if self.shared.get().is_none()
            && let Some(encoder) = self.frame_encoder()
        {
            let _ = self.shared.set(encoder);
        }
    }
}

/// Frames encoded on the drawing threads: the first `sample_frames` composited there and
/// held for the palette, every later one mapped and compressed there too. The file is the
/// same, byte for byte, as if every frame had been [pushed](GifWriter::push).
impl<W: Write + Send> FrameSink for GifWriter<W> {
    type Encoded = GifFrame;
    type Encoder = GifSharedEncoder;

    fn encoder(&self) -> GifSharedEncoder {
        self.share_palette();
        GifSharedEncoder {
            shared: Arc::clone(&self.shared),
            local: None,
            width: self.width,
            height: self.height,
            matte: self.options.matte,
        }
    }

    fn accept(&mut self, _: usize, frame: GifFrame) -> Result<(), EncodeError> {
        match frame.0 {
            GifFrameKind::Encoded(encoded) => self.push_encoded(encoded)?,
            GifFrameKind::Rgb { width, height, rgb } => {
                if (width, height) != (self.width, self.height) {
                    return Err(EncodeError::ForeignFrame);
                }
                self.push_rgb(rgb)?;
            }
        }
        self.share_palette();
        Ok(())
    }

    fn finish(self) -> Result<(), EncodeError> {
        GifWriter::finish(self).map(drop)
    }
}
