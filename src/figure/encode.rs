//! Still images to PNG bytes through the `png` crate.

use tiny_skia::Pixmap;

use super::FigureError;

/// A pixmap as PNG bytes: 8-bit RGBA, straight (not premultiplied) alpha, lossless.
pub fn encode_png(pixmap: &Pixmap) -> Result<Vec<u8>, FigureError> {
    let mut rgba = Vec::with_capacity(pixmap.data().len());
    for p in pixmap.pixels() {
        let c = p.demultiply();
        rgba.extend_from_slice(&[c.red(), c.green(), c.blue(), c.alpha()]);
    }
    encode(&rgba, pixmap.width(), pixmap.height(), png::ColorType::Rgba)
}

/// An 8-bit RGB buffer (`width * height * 3` bytes, rows top to bottom) as PNG bytes.
pub fn encode_png_rgb(rgb: &[u8], width: u32, height: u32) -> Result<Vec<u8>, FigureError> {
    if width == 0 || height == 0 || rgb.len() as u64 != u64::from(width) * u64::from(height) * 3 {
        return Err(FigureError::BadSize {
            width,
            height,
            reason: "expected sides above 0 and a buffer of width * height * 3 bytes",
        });
    }
    encode(rgb, width, height, png::ColorType::Rgb)
}

fn encode(data: &[u8], width: u32, height: u32, color: png::ColorType) -> Result<Vec<u8>, FigureError> {
    let mut out = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut out, width, height);
        encoder.set_color(color);
        encoder.set_depth(png::BitDepth::Eight);
        encoder.set_compression(png::Compression::Balanced);
        let mut writer = encoder.write_header()?;
        writer.write_image_data(data)?;
        writer.finish()?;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pixmap_round_trips_through_png() {
        let mut p = Pixmap::new(7, 3).unwrap();
        p.fill(tiny_skia::Color::from_rgba8(10, 200, 30, 255));
        p.pixels_mut()[4] = tiny_skia::PremultipliedColorU8::from_rgba(1, 2, 3, 255).unwrap();
        let bytes = encode_png(&p).unwrap();
        let img = image::load_from_memory(&bytes).unwrap().to_rgba8();
        assert_eq!(img.dimensions(), (7, 3));
        assert_eq!(img.get_pixel(4, 0).0, [1, 2, 3, 255]);
        assert_eq!(img.get_pixel(6, 2).0, [10, 200, 30, 255]);
    }

    #[test]
    fn rgb_buffer_of_the_wrong_length_is_an_error() {
        assert!(matches!(
            encode_png_rgb(&[0; 11], 2, 2),
            Err(FigureError::BadSize { .. })
        ));
        assert!(encode_png_rgb(&[0; 12], 2, 2).is_ok());
    }
}
