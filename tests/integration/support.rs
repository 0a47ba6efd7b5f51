//! Helpers shared by the integration tests.

use std::path::PathBuf;

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Runs the `toonbend` binary with `args`.
#[cfg(feature = "cli")]
pub fn toonbend(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_toonbend"))
        .args(args)
        .output()
        .expect("the binary runs")
}

/// A fresh, empty directory under the target dir for one test.
#[cfg(feature = "cli")]
pub fn scratch(name: &str) -> PathBuf {
    let dir = root().join("target/cli-tests").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Straight RGBA of a tiny-skia pixmap (which stores premultiplied colour).
#[cfg(feature = "render")]
pub fn straight_rgba(pixmap: &tiny_skia::Pixmap) -> image::RgbaImage {
    let (w, h) = (pixmap.width(), pixmap.height());
    image::RgbaImage::from_fn(w, h, |x, y| {
        let c = pixmap.pixel(x, y).unwrap().demultiply();
        image::Rgba([c.red(), c.green(), c.blue(), c.alpha()])
    })
}

/// Compares two pictures of one size: a pixel differs when any channel is off by more than
/// `threshold`. When more than `max_differing` pixels differ it writes expected|diff|actual
/// side by side to `target/image-failures/NAME.png` (differing pixels red on a grey copy of
/// the expected) and returns the message to fail with.
#[cfg(feature = "render")]
pub fn compare_images(
    name: &str,
    expected: &image::RgbaImage,
    actual: &image::RgbaImage,
    threshold: u8,
    max_differing: usize,
) -> Result<(), String> {
    let (w, h) = actual.dimensions();
    if expected.dimensions() != (w, h) {
        return Err(format!(
            "{name}: expected {:?}, found {w}x{h}",
            expected.dimensions()
        ));
    }
    let mut side = image::RgbaImage::new(3 * w, h);
    let mut differing = 0;
    for (x, y, e) in expected.enumerate_pixels() {
        let a = actual.get_pixel(x, y);
        let off = a.0.iter().zip(&e.0).any(|(p, q)| p.abs_diff(*q) > threshold);
        differing += usize::from(off);
        let grey = (u16::from(e[0]) + u16::from(e[1]) + u16::from(e[2])) / 6 + 128;
        side.put_pixel(x, y, *e);
        side.put_pixel(
            w + x,
            y,
            if off {
                image::Rgba([230, 20, 20, 255])
            } else {
                image::Rgba([grey as u8; 4])
            },
        );
        side.put_pixel(2 * w + x, y, *a);
    }
    if differing <= max_differing {
        return Ok(());
    }
    let dir = root().join("target/image-failures");
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join(format!("{name}.png"));
    side.save(&out).unwrap();
    Err(format!(
        "{name}: {differing} of {} pixels differ by more than {threshold} (at most {max_differing} \
         allowed); expected|diff|actual in {}",
        w * h,
        out.display()
    ))
}
