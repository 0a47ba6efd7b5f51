//! PNG encoding of a rendered pixmap, with the `png` crate.

use tiny_skia::Pixmap;

use super::RenderError;

/// How hard the PNG encoder works.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum PngCompression {
    /// fdeflate's fast mode with the Up filter: quick, and small for flat cartoon frames.
    #[default]
    Fast,
    /// Balanced zlib compression with adaptive filters.
    Balanced,
    /// The smallest files, slowly.
    High,
}

/// Encodes a pixmap as an 8-bit PNG: RGB when every pixel is opaque, RGBA otherwise
/// (demultiplied). The same pixels always give the same bytes.
///
/// # Errors
/// [`RenderError::Encode`] if the encoder fails (it writes to memory, so only on a size it
/// cannot represent).
pub fn encode_png(pixmap: &Pixmap, compression: PngCompression) -> Result<Vec<u8>, RenderError> {
    let opaque = pixmap.pixels().iter().all(|p| p.alpha() == 255);
    let data: Vec<u8> = if opaque {
        // Premultiplied and straight colour agree where alpha is 255.
        pixmap
            .pixels()
            .iter()
            .flat_map(|p| [p.red(), p.green(), p.blue()])
            .collect()
    } else {
        pixmap
            .pixels()
            .iter()
            .flat_map(|p| {
                let c = p.demultiply();
                [c.red(), c.green(), c.blue(), c.alpha()]
            })
            .collect()
    };
    let mut out = Vec::with_capacity(data.len() / 8 + 1024);
    {
        let mut enc = png::Encoder::new(&mut out, pixmap.width(), pixmap.height());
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
            PngCompression::Balanced => enc.set_compression(png::Compression::Balanced),
            PngCompression::High => enc.set_compression(png::Compression::High),
        }
        let mut writer = enc
            .write_header()
            .map_err(|e| RenderError::Encode(e.to_string()))?;
        writer
            .write_image_data(&data)
            .map_err(|e| RenderError::Encode(e.to_string()))?;
        writer.finish().map_err(|e| RenderError::Encode(e.to_string()))?;
    }
    Ok(out)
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
        let (kind, data) = decode(&encode_png(&p, PngCompression::High).unwrap());
        assert_eq!(kind, png::ColorType::Rgba);
        assert_eq!(data[3], 128);
        assert!(
            data[0].abs_diff(200) <= 1 && data[1].abs_diff(100) <= 1,
            "{:?}",
            &data[..4]
        );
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
}
