//! The Lottie export read back: rasterlottie (a Lottie renderer on tiny-skia, independent of
//! ours) draws its frames and they must match the PNG renderer's; every keyed path has the
//! same vertices on every frame; rigid strokes move by their group's transform alone; the
//! walk stays small; the options change what they say.

use serde_json::Value;
use toonbend::export::{LottieOptions, compare_lottie_json, dotlottie, lottie_json};
use toonbend::render::{ClipRenderer, RenderSettings};
use toonbend::{Rig, SolveOptions};

use crate::support::{compare_images, root};

fn walker() -> Rig {
    let text = std::fs::read_to_string(root().join("examples/walk_cycle/walker.json")).unwrap();
    Rig::from_json(&text).unwrap()
}

fn renderer<'r>(rig: &'r Rig, clip: &str, side: u32, options: &SolveOptions) -> ClipRenderer<'r> {
    let settings = RenderSettings {
        width: side,
        height: side,
        ..RenderSettings::default()
    };
    ClipRenderer::new(rig, rig.clip_id(clip).unwrap(), options, &settings).unwrap()
}

/// Five frames spread over a clip of `n`.
fn five(n: usize) -> [usize; 5] {
    [0, n / 4, n / 2, 3 * n / 4, n - 1]
}

fn straight_rgba(frame: &rasterlottie::RasterFrame) -> image::RgbaImage {
    image::RgbaImage::from_raw(frame.width, frame.height, frame.pixels.clone()).unwrap()
}

/// At least 99% of pixels within 16 levels per channel.
fn assert_close(name: &str, expected: &image::RgbaImage, actual: &image::RgbaImage) {
    let allowed = (expected.width() * expected.height()) as usize / 100;
    if let Err(e) = compare_images(name, expected, actual, 16, allowed) {
        panic!("{e}");
    }
}

#[test]
fn rasterlottie_draws_the_frames_the_png_renderer_draws() {
    let rig = walker();
    for clip in ["walk", "run", "throw"] {
        let r = renderer(&rig, clip, 320, &SolveOptions::default());
        let n = r.frames();
        let json = lottie_json(&r, 0..n, &LottieOptions::default()).unwrap();
        let animation = rasterlottie::Animation::from_json_str(&json).unwrap();
        let report = rasterlottie::Renderer::default().analyze(&animation);
        assert!(report.is_supported(), "{clip}: {report:?}");
        for t in five(n) {
            let frame = rasterlottie::Renderer::default()
                .render_frame(&animation, t as f32, rasterlottie::RenderConfig::default())
                .unwrap();
            let expected = crate::support::straight_rgba(&r.frame_pixmap(t).unwrap());
            assert_close(
                &format!("lottie_rasterlottie_{clip}_{t}"),
                &expected,
                &straight_rgba(&frame),
            );
        }
    }
}

#[test]
fn the_dotlottie_archive_holds_the_same_animation() {
    let rig = walker();
    let r = renderer(&rig, "walk", 128, &SolveOptions::default());
    let json = lottie_json(&r, 0..r.frames(), &LottieOptions::default()).unwrap();
    let zip = dotlottie("walk", json.as_bytes());
    let from_zip = rasterlottie::Animation::from_dotlottie_bytes(&zip).unwrap();
    let from_json = rasterlottie::Animation::from_json_str(&json).unwrap();
    let render = |a: &rasterlottie::Animation| {
        rasterlottie::Renderer::default()
            .render_frame(a, 7.0, rasterlottie::RenderConfig::default())
            .unwrap()
            .pixels
    };
    assert_eq!(render(&from_zip), render(&from_json));
}

/// Every `sh` item's keyframes, and whether each is keyed.
fn paths(v: &Value, out: &mut Vec<(String, Value)>, name: &str) {
    match v {
        Value::Object(m) => {
            let name = m.get("nm").and_then(Value::as_str).unwrap_or(name);
            if m.get("ty").and_then(Value::as_str) == Some("sh") {
                out.push((name.to_string(), m["ks"].clone()));
            }
            for child in m.values() {
                paths(child, out, name);
            }
        }
        Value::Array(a) => a.iter().for_each(|c| paths(c, out, name)),
        _ => {}
    }
}

#[test]
fn keyed_paths_keep_their_vertices_and_rigid_strokes_are_not_keyed() {
    let rig = walker();
    let r = renderer(&rig, "walk", 512, &SolveOptions::default());
    let doc: Value =
        serde_json::from_str(&lottie_json(&r, 0..r.frames(), &LottieOptions::default()).unwrap()).unwrap();
    let mut all = Vec::new();
    paths(&doc["layers"], &mut all, "");
    let mut keyed = Vec::new();
    for (name, ks) in &all {
        if ks["a"] == 1 {
            let keys = ks["k"].as_array().unwrap();
            let counts: Vec<usize> = keys
                .iter()
                .map(|k| k["s"][0]["v"].as_array().unwrap().len())
                .collect();
            assert!(counts.iter().all(|&c| c == counts[0]), "{name}: {counts:?}");
            // Bent limbs are keyed on every frame of the walk.
            assert_eq!(keys.len(), r.frames(), "{name}");
            keyed.push(name.clone());
        }
    }
    keyed.dedup();
    // The four limbs bend; every shape and line rides on a bone that does not.
    assert_eq!(keyed, ["arm_l", "leg_l", "arm_r", "leg_r"]);
    // The head's strokes share one layer moved by the head bone's transform, under the
    // character's null layer that places the world on the canvas.
    let layers = doc["layers"].as_array().unwrap();
    assert_eq!(
        (layers[0]["nm"].as_str(), layers[0]["ty"].as_u64()),
        (Some("character"), Some(3))
    );
    let head = layers.iter().find(|l| l["nm"] == "head").expect("a head layer");
    assert_eq!(head["parent"], layers[0]["ind"]);
    assert_eq!(
        (head["ks"]["p"]["a"].as_u64(), head["ks"]["r"]["a"].as_u64()),
        (Some(1), Some(1))
    );
    assert_eq!(
        head["shapes"].as_array().unwrap().len(),
        11,
        "the head's eleven strokes"
    );
}

#[test]
fn the_bent_walk_at_512_is_small() {
    let rig = walker();
    let r = renderer(&rig, "walk", 512, &SolveOptions::default());
    let json = lottie_json(&r, 0..r.frames(), &LottieOptions::default()).unwrap();
    assert_eq!(r.frames(), 28);
    assert!(json.len() < 250_000, "{} bytes", json.len());
    // A finer tolerance costs bytes, a coarser one saves them.
    let fine = LottieOptions {
        tolerance_px: 0.02,
        ..LottieOptions::default()
    };
    assert!(lottie_json(&r, 0..r.frames(), &fine).unwrap().len() > json.len());
}

#[test]
fn hold_keys_no_stage_and_the_comparison() {
    let rig = walker();
    let r = renderer(&rig, "walk", 96, &SolveOptions::default());
    let doc =
        |o: &LottieOptions| -> Value { serde_json::from_str(&lottie_json(&r, 2..9, o).unwrap()).unwrap() };
    let plain = doc(&LottieOptions::default());
    assert_eq!((plain["ip"].as_u64(), plain["op"].as_u64()), (Some(0), Some(7)));
    assert_eq!(plain["fr"], 24);
    let names = |d: &Value| -> Vec<String> {
        d["layers"]
            .as_array()
            .unwrap()
            .iter()
            .map(|l| l["nm"].as_str().unwrap().to_string())
            .collect()
    };
    let all = names(&plain);
    assert_eq!(all[0], "character");
    assert_eq!(all[all.len() - 3..], ["shadows", "ground", "background"]);
    let bare = doc(&LottieOptions {
        stage: false,
        ..LottieOptions::default()
    });
    assert_eq!(names(&bare), all[..all.len() - 3]);
    let held = doc(&LottieOptions {
        hold_keys: true,
        ..LottieOptions::default()
    });
    let text = held.to_string();
    assert!(
        text.contains("\"h\":1") && !text.contains("\"i\":{\"x\""),
        "hold keys only"
    );
    assert!(plain.to_string().contains("\"i\":{\"x\""));

    let straight = renderer(
        &rig,
        "walk",
        96,
        &SolveOptions {
            straight: true,
            ..SolveOptions::default()
        },
    );
    let both: Value =
        serde_json::from_str(&compare_lottie_json(&straight, &r, 0..28, &LottieOptions::default()).unwrap())
            .unwrap();
    assert_eq!((both["w"].as_u64(), both["h"].as_u64()), (Some(192), Some(96)));
    let refs: Vec<&str> = both["layers"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l["refId"].as_str().unwrap())
        .collect();
    assert_eq!(refs, ["straight", "bent"]);
    let animation = rasterlottie::Animation::from_json_str(&both.to_string()).unwrap();
    let frame = rasterlottie::Renderer::default()
        .render_frame(&animation, 5.0, rasterlottie::RenderConfig::default())
        .unwrap();
    let img = straight_rgba(&frame);
    let left = image::imageops::crop_imm(&img, 0, 0, 96, 96).to_image();
    let right = image::imageops::crop_imm(&img, 96, 0, 96, 96).to_image();
    let png = |r: &ClipRenderer<'_>| crate::support::straight_rgba(&r.frame_pixmap(5).unwrap());
    assert_close("lottie_compare_left", &png(&straight), &left);
    assert_close("lottie_compare_right", &png(&r), &right);
}

#[test]
fn overlays_are_drawn_too() {
    let rig = walker();
    let mut settings = RenderSettings {
        width: 256,
        height: 256,
        ..RenderSettings::default()
    };
    settings.overlays.line_of_action = true;
    settings.overlays.motion_lines = Some(toonbend::geom::SpeedLineSettings::default());
    let r = ClipRenderer::new(
        &rig,
        rig.clip_id("run").unwrap(),
        &SolveOptions::default(),
        &settings,
    )
    .unwrap();
    let json = lottie_json(&r, 0..r.frames(), &LottieOptions::default()).unwrap();
    assert!(json.contains("\"speed line\"") && json.contains("\"line-of-action\""));
    let animation = rasterlottie::Animation::from_json_str(&json).unwrap();
    for t in [3, 9] {
        let frame = rasterlottie::Renderer::default()
            .render_frame(&animation, t as f32, rasterlottie::RenderConfig::default())
            .unwrap();
        let expected = crate::support::straight_rgba(&r.frame_pixmap(t).unwrap());
        assert_close(&format!("lottie_overlays_{t}"), &expected, &straight_rgba(&frame));
    }
}
