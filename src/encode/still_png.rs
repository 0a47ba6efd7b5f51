//! One frame as PNG bytes, with the `png` crate: RGB when every pixel is opaque, RGBA
//! (demultiplied) otherwise, at the compression asked for. Every command that writes a PNG
//! comes here, so the same pixels give the same bytes whichever wrote them.

use tiny_skia::Pixmap;

use super::error::EncodeError;

/// How hard the PNG encoder works, named as on the command line: `fast`, `default`, `best`
/// ([`FromStr`](std::str::FromStr) and [`Display`](std::fmt::Display) use these words).
///
/// `PngCompression::default()` is [`PngCompression::Fast`]; the variant
/// [`PngCompression::Default`] is zlib's default level, named after the flag's word.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum PngCompression {
    /// fdeflate's fast mode with the Up filter: quick, and small for flat cartoon frames
    /// (`fast`).
    #[default]
    Fast,
    /// zlib's balanced level with adaptive filters (`default`).
    Default,
    /// The smallest files, slowly (`best`).
    Best,
}

impl PngCompression {
    /// Every level, fastest first.
    pub const ALL: [PngCompression; 3] = [
        PngCompression::Fast,
        PngCompression::Default,
        PngCompression::Best,
    ];

    /// The level's word: `fast`, `default` or `best`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            PngCompression::Fast => "fast",
            PngCompression::Default => "default",
            PngCompression::Best => "best",
        }
    }
}

impl std::fmt::Display for PngCompression {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A word that names no [`PngCompression`].
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("expected fast, default or best, found \"{found}\"")]
pub struct ParsePngCompressionError {
    /// The word given.
    pub found: String,
}

impl std::str::FromStr for PngCompression {
    type Err = ParsePngCompressionError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        PngCompression::ALL
            .into_iter()
            .find(|c| c.name() == s)
            .ok_or_else(|| ParsePngCompressionError { found: s.to_string() })
    }
}

/// Encodes a pixmap as an 8-bit PNG: RGB when every pixel is opaque, RGBA otherwise
/// (demultiplied). The same pixels always give the same bytes.
///
/// # Errors
/// [`EncodeError::Png`] if the encoder fails (it writes to memory, so only on a size it
/// cannot represent).
pub fn encode_png(pixmap: &Pixmap, compression: PngCompression) -> Result<Vec<u8>, EncodeError> {
    let mut out = Vec::new();
    encode_png_into(pixmap, compression, &mut Vec::new(), &mut out)?;
    Ok(out)
}

/// [`encode_png`] into `out` (cleared first), with `pixels` as the buffer of the converted
/// pixels: a caller that keeps both from frame to frame allocates nothing after the first.
///
/// # Errors
/// As [`encode_png`].
pub fn encode_png_into(
    pixmap: &Pixmap,
    compression: PngCompression,
    pixels: &mut Vec<u8>,
    out: &mut Vec<u8>,
) -> Result<(), EncodeError> {
    let opaque = straight_rgb(pixmap, pixels) || {
        straight_rgba(pixmap, pixels);
        false
    };
    out.clear();
    out.reserve(pixels.len() / 16 + 1024);
    let mut enc = png::Encoder::new(&mut *out, pixmap.width(), pixmap.height());
    enc.set_color(if opaque {
        png::ColorType::Rgb
    } else {
        png::ColorType::Rgba
    });
    enc.set_depth(png::BitDepth::Eight);
    match compression {
        PngCompression::Fast => {
            enc.set_compression(png::Compression::Fast);
            enc.set_filter(png::Filter::Up);
        }
        PngCompression::Default => enc.set_compression(png::Compression::Balanced),
        PngCompression::Best => enc.set_compression(png::Compression::High),
    }
    let mut writer = enc.write_header()?;
    writer.write_image_data(pixels)?;
    writer.finish()?;
    Ok(())
}

/// A PNG encoder that keeps its buffers from frame to frame: after the first frame of a size,
/// encoding allocates nothing.
#[derive(Clone, Debug, Default)]
pub struct PngEncoder {
    /// The level every frame is encoded at.
    pub compression: PngCompression,
    pixels: Vec<u8>,
    png: Vec<u8>,
}

impl PngEncoder {
    /// An encoder at `compression`, its buffers empty.
    #[must_use]
    pub fn new(compression: PngCompression) -> PngEncoder {
        PngEncoder {
            compression,
            ..PngEncoder::default()
        }
    }

    /// Encodes `pixmap` as [`encode_png`] does; the bytes stay until the next frame.
    ///
    /// # Errors
    /// As [`encode_png`].
    pub fn encode(&mut self, pixmap: &Pixmap) -> Result<&[u8], EncodeError> {
        encode_png_into(pixmap, self.compression, &mut self.pixels, &mut self.png)?;
        Ok(&self.png)
    }

    /// The last frame's PNG bytes (empty before the first).
    #[must_use]
    pub fn bytes(&self) -> &[u8] {
        &self.png
    }
}

/// The pixmap as `r, g, b, ...` into `out`, and whether every pixel is opaque (when one is
/// not, `out` is left unfinished). Premultiplied and straight colour agree where alpha is 255.
fn straight_rgb(pixmap: &Pixmap, out: &mut Vec<u8>) -> bool {
    // Every byte is written below: a buffer of the right length from the last frame is reused
    // without being cleared.
    out.resize(pixmap.pixels().len() * 3, 0);
    let row = pixmap.width() as usize * 4;
    // Row by row, so that a translucent frame stops early.
    for (src, dst) in pixmap
        .data()
        .chunks_exact(row)
        .zip(out.chunks_exact_mut(row / 4 * 3))
    {
        if !rgb_row(src, dst) {
            return false;
        }
    }
    true
}

/// One row of RGBA as RGB; whether every alpha in it is 255. Eight pixels (32 bytes in, 24
/// out) at a time as 64-bit words, two pixels to a word: this runs over every pixel of every
/// frame.
fn rgb_row(src: &[u8], dst: &mut [u8]) -> bool {
    let (blocks, rest) = src.as_chunks::<32>();
    let (out_blocks, out_rest) = dst.as_chunks_mut::<24>();
    let mut all = u64::MAX;
    for (q, o) in blocks.iter().zip(out_blocks) {
        let word = |i: usize| {
            let mut b = [0u8; 8];
            b.copy_from_slice(&q[8 * i..8 * i + 8]);
            u64::from_le_bytes(b)
        };
        let w = [word(0), word(1), word(2), word(3)];
        all &= w[0] & w[1] & w[2] & w[3];
        // Each word r g b a r g b a to its six colour bytes, low first.
        let p = w.map(|x| (x & 0x00ff_ffff) | ((x >> 8) & 0xffff_ff00_0000));
        o[0..8].copy_from_slice(&(p[0] | (p[1] << 48)).to_le_bytes());
        o[8..16].copy_from_slice(&((p[1] >> 16) | (p[2] << 32)).to_le_bytes());
        o[16..24].copy_from_slice(&((p[2] >> 32) | (p[3] << 16)).to_le_bytes());
    }
    // Both pixels' alpha of every word.
    let mut alpha = ((all >> 24) & (all >> 56)) as u8;
    for (s, d) in rest.chunks_exact(4).zip(out_rest.chunks_exact_mut(3)) {
        d.copy_from_slice(&s[..3]);
        alpha &= s[3];
    }
    alpha == 255
}

/// The pixmap demultiplied as `r, g, b, a, ...` into `out` (cleared first).
pub(super) fn straight_rgba(pixmap: &Pixmap, out: &mut Vec<u8>) {
    out.clear();
    out.reserve(pixmap.data().len());
    for p in pixmap.pixels() {
        let c = p.demultiply();
        out.extend_from_slice(&[c.red(), c.green(), c.blue(), c.alpha()]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn decode(bytes: &[u8]) -> (png::ColorType, Vec<u8>) {
        let mut reader = png::Decoder::new(std::io::Cursor::new(bytes))
            .read_info()
            .unwrap();
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut buf).unwrap();
        buf.truncate(info.buffer_size());
        (info.color_type, buf)
    }

    #[test]
    fn an_opaque_pixmap_is_rgb_and_a_translucent_one_rgba_demultiplied() {
        let mut p = Pixmap::new(3, 2).unwrap();
        p.fill(tiny_skia::Color::from_rgba8(10, 200, 30, 255));
        let (kind, data) = decode(&encode_png(&p, PngCompression::Fast).unwrap());
        assert_eq!(kind, png::ColorType::Rgb);
        assert_eq!(&data[..3], &[10, 200, 30]);
        assert_eq!(data.len(), 3 * 2 * 3);

        p.fill(tiny_skia::Color::from_rgba8(200, 100, 0, 128));
        let (kind, data) = decode(&encode_png(&p, PngCompression::Best).unwrap());
        assert_eq!(kind, png::ColorType::Rgba);
        assert_eq!(data[3], 128);
        assert!(
            data[0].abs_diff(200) <= 1 && data[1].abs_diff(100) <= 1,
            "{:?}",
            &data[..4]
        );
    }

    #[test]
    fn reused_buffers_give_the_bytes_of_fresh_ones() {
        let mut translucent = Pixmap::new(5, 4).unwrap();
        translucent.fill(tiny_skia::Color::from_rgba8(9, 8, 7, 100));
        let mut opaque = Pixmap::new(4, 3).unwrap();
        opaque.fill(tiny_skia::Color::from_rgba8(90, 80, 70, 255));
        let (mut pixels, mut out) = (Vec::new(), Vec::new());
        // Each encoding after another of another size and kind.
        for p in [&translucent, &opaque, &translucent, &opaque] {
            for c in PngCompression::ALL {
                encode_png_into(p, c, &mut pixels, &mut out).unwrap();
                assert_eq!(out, encode_png(p, c).unwrap());
            }
        }
        let (kind, data) = decode(&out);
        assert_eq!((kind, &data[..3]), (png::ColorType::Rgb, &[90u8, 80, 70][..]));
    }

    #[test]
    fn rows_convert_in_eights_and_in_the_rest_alike() {
        // Widths with none and some pixels left over after the groups of eight.
        for width in [1u32, 4, 7, 8, 9, 15, 16, 17, 33] {
            let mut p = Pixmap::new(width, 2).unwrap();
            for (i, px) in p.pixels_mut().iter_mut().enumerate() {
                let v = (i * 37 % 251) as u8;
                *px = tiny_skia::PremultipliedColorU8::from_rgba(v, v / 2, 255 - v, 255).unwrap();
            }
            let (kind, data) = decode(&encode_png(&p, PngCompression::Fast).unwrap());
            assert_eq!(kind, png::ColorType::Rgb, "width {width}");
            let want: Vec<u8> = p
                .pixels()
                .iter()
                .flat_map(|c| [c.red(), c.green(), c.blue()])
                .collect();
            assert_eq!(data, want, "width {width}");
        }
    }

    #[test]
    fn one_translucent_pixel_late_in_the_frame_makes_it_rgba() {
        let mut p = Pixmap::new(3, 3).unwrap();
        p.fill(tiny_skia::Color::from_rgba8(10, 20, 30, 255));
        p.pixels_mut()[7] = tiny_skia::PremultipliedColorU8::from_rgba(5, 5, 5, 10).unwrap();
        let (kind, data) = decode(&encode_png(&p, PngCompression::Fast).unwrap());
        assert_eq!(kind, png::ColorType::Rgba);
        assert_eq!(&data[..4], &[10, 20, 30, 255]);
        assert_eq!(data[7 * 4 + 3], 10);
    }

    #[test]
    fn the_same_pixels_give_the_same_bytes() {
        let mut p = Pixmap::new(16, 16).unwrap();
        p.fill(tiny_skia::Color::from_rgba8(1, 2, 3, 255));
        assert_eq!(
            encode_png(&p, PngCompression::Fast).unwrap(),
            encode_png(&p.clone(), PngCompression::Fast).unwrap()
        );
    }

    #[test]
    fn a_kept_encoder_gives_the_bytes_of_encode_png() {
        let mut encoder = PngEncoder::new(PngCompression::Best);
        assert!(encoder.bytes().is_empty());
        for (side, alpha) in [(6, 255), (3, 90), (6, 255)] {
            let mut p = Pixmap::new(side, side + 1).unwrap();
            p.fill(tiny_skia::Color::from_rgba8(40, 50, 60, alpha));
            let fresh = encode_png(&p, PngCompression::Best).unwrap();
            assert_eq!(encoder.encode(&p).unwrap(), &fresh[..]);
            assert_eq!(encoder.bytes(), &fresh[..]);
        }
    }

    #[test]
    fn compression_levels_are_named_by_the_command_line_words() {
        for (word, level) in [
            ("fast", PngCompression::Fast),
            ("default", PngCompression::Default),
            ("best", PngCompression::Best),
        ] {
            assert_eq!(word.parse::<PngCompression>(), Ok(level));
            assert_eq!(level.to_string(), word);
        }
        assert_eq!(PngCompression::default(), PngCompression::Fast);
        let e = "Fast".parse::<PngCompression>().unwrap_err();
        assert_eq!(e.to_string(), "expected fast, default or best, found \"Fast\"");
        assert!("balanced".parse::<PngCompression>().is_err());
    }
}
