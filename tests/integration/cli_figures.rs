//! `compare`, `sweep` and `demo`: the paper's figures written as a new user would.

use std::path::Path;

use tiny_skia::Pixmap;
use toonbend::render::{ClipRenderer, RenderSettings};
use toonbend::{BendTuning, Rig, SolveOptions};

use crate::support::{root, scratch, toonbend};

fn png_size(path: &Path) -> (u32, u32) {
    let img = image::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    (img.width(), img.height())
}

fn gif_frames(path: &Path) -> usize {
    let file = std::fs::File::open(path).unwrap();
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::Indexed);
    let mut decoder = options.read_info(file).unwrap();
    let mut n = 0;
    while decoder.read_next_frame().unwrap().is_some() {
        n += 1;
    }
    n
}

const DEMO_FILES: [&str; 6] = [
    "walk_compare.png",
    "walk_compare.gif",
    "run_compare.png",
    "bend_curves.png",
    "bmax_sweep.png",
    "walk_bent.lottie.json",
];

#[test]
fn demo_writes_the_figures_and_the_lottie_walk_and_will_not_overwrite_them() {
    let dir = scratch("demo").join("out");
    let out = dir.display().to_string();
    let first = toonbend(&["demo", "--out", &out]);
    assert!(
        first.status.success(),
        "{}",
        String::from_utf8_lossy(&first.stderr)
    );
    let said = String::from_utf8_lossy(&first.stdout);
    for name in DEMO_FILES {
        assert!(dir.join(name).is_file(), "{name} written");
        assert!(said.contains(name), "demo says it wrote {name}");
    }
    // Figure 3 large enough to read in the README: two bands of five frames, each band a
    // straight row, the paper's row and the default's; the run in one band of eight.
    let (w, h) = png_size(&dir.join("walk_compare.png"));
    assert!(
        w == 1600 && h > w,
        "walk_compare.png is two bands of three rows: {w}x{h}"
    );
    let (w, h) = png_size(&dir.join("run_compare.png"));
    assert!(
        w == 1600 && h > w / 2 && h < w,
        "run_compare.png is one band of three rows: {w}x{h}"
    );
    let walker =
        Rig::from_json(&std::fs::read_to_string(root().join("examples/walk_cycle/walker.json")).unwrap())
            .unwrap();
    let walk_frames = walker.clip(walker.clip_id("walk").unwrap()).frames() as usize;
    assert_eq!(
        gif_frames(&dir.join("walk_compare.gif")),
        walk_frames,
        "one GIF frame per clip frame"
    );
    let lottie: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("walk_bent.lottie.json")).unwrap()).unwrap();
    assert_eq!(
        (lottie["w"].as_u64(), lottie["op"].as_u64()),
        (Some(512), Some(walk_frames as u64)),
        "the bent walk, one cycle at 512x512"
    );

    let before = std::fs::read(dir.join("bend_curves.png")).unwrap();
    let again = toonbend(&["demo", "--out", &out]);
    assert_eq!(again.status.code(), Some(2), "a second run is refused");
    assert!(String::from_utf8_lossy(&again.stderr).contains("--force"));
    assert_eq!(std::fs::read(dir.join("bend_curves.png")).unwrap(), before);
    let forced = toonbend(&["demo", "--out", &out, "--force"]);
    assert!(forced.status.success());
}

#[test]
fn compare_writes_a_sheet_of_the_cells_asked_and_a_gif() {
    let dir = scratch("compare");
    let (png, gif) = (dir.join("c.png"), dir.join("c.gif"));
    let out = toonbend(&[
        "compare",
        "builtin:walker",
        "--clip",
        "run",
        "-o",
        &png.display().to_string(),
        "--gif",
        &gif.display().to_string(),
        "--count",
        "4",
        "--size",
        "100x130",
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let (w, h) = png_size(&png);
    assert!(
        w >= 4 * 100 && h >= 2 * 130,
        "four cells of 100x130 in two rows fit: {w}x{h}"
    );
    assert_eq!(gif_frames(&gif), 16, "the run has 16 frames");
}

#[test]
fn compare_adds_the_papers_row_wraps_into_bands_and_ghosts_the_straight_limbs() {
    let dir = scratch("compare_rows");
    let sheet = |name: &str, extra: &[&str]| {
        let png = dir.join(name);
        let path = png.display().to_string();
        let mut args = vec![
            "compare",
            "builtin:walker",
            "-o",
            &path,
            "--count",
            "4",
            "--size",
            "100x130",
        ];
        args.extend_from_slice(extra);
        let out = toonbend(&args);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        image::open(&png).unwrap().to_rgb8()
    };
    let plain = sheet("plain.png", &["--paper-row", "--per-row", "2"]);
    let ghosted = sheet("ghost.png", &["--paper-row", "--per-row", "2", "--ghost"]);
    let one_band = sheet("band.png", &["--paper-row"]);
    // Two bands of three rows are taller and narrower than one band of three.
    assert!(plain.height() > one_band.height() && plain.width() < one_band.width());
    assert_eq!(plain.dimensions(), ghosted.dimensions());
    // The ghost changes the bent rows and leaves the straight row and the labels alone: the
    // top of the sheet, down to the first bent row, is the same.
    let rows_differing = |from: u32, to: u32| {
        (from..to)
            .filter(|&y| (0..plain.width()).any(|x| plain.get_pixel(x, y) != ghosted.get_pixel(x, y)))
            .count()
    };
    let straight_bottom = plain.height() / 7;
    assert_eq!(rows_differing(0, straight_bottom), 0);
    assert!(rows_differing(straight_bottom, plain.height()) > 50);
}

#[test]
fn sweep_refuses_a_frame_outside_the_clip_and_writes_nothing() {
    let dir = scratch("sweep_bad");
    let png = dir.join("s.png");
    let out = toonbend(&[
        "sweep",
        "builtin:walker",
        "--frame",
        "28",
        "-o",
        &png.display().to_string(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("outside clip"));
    assert!(!png.exists());
}

/// Pixels that differ between two pixmaps of one size.
fn differing(a: &Pixmap, b: &Pixmap) -> usize {
    a.pixels().iter().zip(b.pixels()).filter(|(p, q)| p != q).count()
}

#[test]
fn a_larger_b_max_moves_more_of_the_picture() {
    let rig =
        Rig::from_json(&std::fs::read_to_string(root().join("examples/walk_cycle/walker.json")).unwrap())
            .unwrap();
    let walk = rig.clip_id("walk").unwrap();
    let settings = RenderSettings::cell(200, 260);
    let frame = |b_max: f32| {
        let options = SolveOptions {
            tuning: BendTuning {
                b_max: Some(b_max.to_radians()),
                ..BendTuning::default()
            },
            ..SolveOptions::default()
        };
        ClipRenderer::new(&rig, walk, &options, &settings)
            .unwrap()
            .frame_pixmap(16)
            .unwrap()
    };
    let straight = frame(0.0);
    let moved: Vec<usize> = [15.0, 30.0, 60.0]
        .iter()
        .map(|&b| differing(&straight, &frame(b)))
        .collect();
    assert!(
        moved[0] > 0 && moved[0] < moved[1] && moved[1] < moved[2],
        "{moved:?}"
    );
}

/// The pixels of a PNG file as a pixmap.
fn decoded(bytes: &[u8]) -> Pixmap {
    let img = image::load_from_memory(bytes).unwrap().to_rgba8();
    let mut pixmap = Pixmap::new(img.width(), img.height()).unwrap();
    for (px, c) in pixmap.pixels_mut().iter_mut().zip(img.pixels()) {
        *px = tiny_skia::ColorU8::from_rgba(c[0], c[1], c[2], c[3]).premultiply();
    }
    pixmap
}

#[test]
fn a_figure_and_a_still_go_through_the_one_png_encoder() {
    use toonbend::encode::{PngCompression, encode_png};
    let dir = scratch("one_encoder");
    for (command, flag, value) in [("compare", "--count", "2"), ("still", "--frame", "3")] {
        let path = dir.join(format!("{command}.png"));
        let out = path.display().to_string();
        let args = [
            command,
            "builtin:walker",
            flag,
            value,
            "--size",
            "40x50",
            "-o",
            &out,
        ];
        let o = toonbend(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let bytes = std::fs::read(&path).unwrap();
        // Opaque, so RGB: colour type 2 in the header.
        assert_eq!(bytes[25], 2, "{command} writes RGB");
        let again = encode_png(&decoded(&bytes), PngCompression::default()).unwrap();
        assert!(again == bytes, "{command}: the pixels encode to the file's bytes");
    }
}
