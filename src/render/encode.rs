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
