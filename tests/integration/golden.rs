//! Golden images in the manner of resvg: small canvases, one behaviour per case, compared
//! with a per-channel threshold and a count of differing pixels. A failure writes
//! expected|diff|actual side by side to `target/golden-failures/`. `TOONBEND_BLESS=1`
//! rewrites the references in `tests/golden/` and then fails, so a regeneration never
//! passes silently.

use toonbend::anim;
use toonbend::bend::BendSolution;
use toonbend::geom::PreparedRig;
use toonbend::render::{ClipRenderer, RenderSettings, draw_frame, fit_transform};
use toonbend::solve::{BoneFrame, deformers_into};
use toonbend::{Rig, SolveOptions};

use crate::support::{compare_images, root, straight_rgba};

/// A channel may differ by this much before the pixel counts as different.
pub const CHANNEL_THRESHOLD: u8 = 3;
/// Differing pixels allowed (of 9216): anti-aliasing may round differently on other CPUs.
pub const MAX_DIFFERING: usize = 16;
const SIZE: u32 = 96;

const INK: &str = "#1d1a1f";

/// A root with `bones` = [(name, length, rotation_deg, bendable, hinge)] chained each to the
/// one before, and the strokes given.
fn rig(bones: &[(&str, f32, f32, bool, bool)], strokes: &str) -> Rig {
    let mut list = vec![r#"{ "name": "root", "length": 1 }"#.to_string()];
    let mut parent = ("root", 0.0f32);
    for &(name, length, rotation, bendable, hinge) in bones {
        let bend = match (bendable, hinge) {
            (false, _) => String::new(),
            (true, false) => r#", "bend": { "front": 1 }"#.into(),
            (true, true) => r#", "bend": { "front": 1, "hinge_limit_deg": 180 }"#.into(),
        };
        list.push(format!(
            r#"{{ "name": "{name}", "parent": "{}", "x": {}, "rotation": {rotation}, "length": {length}{bend} }}"#,
            parent.0, parent.1
        ));
        parent = (name, length);
    }
    Rig::from_json(&format!(
        r#"{{ "format": "toonbend/1", "fps": 24, "bones": [{}], "strokes": [{strokes}] }}"#,
        list.join(",")
    ))
    .expect("a valid test rig")
}

/// The setup pose drawn with the given bends (by bone, from the first after the root).
fn draw(rig: &Rig, bends: &[f32], hyperextended: bool) -> tiny_skia::Pixmap {
    let pose = anim::sample(rig, None, 0.0);
    let mut d = Vec::new();
    deformers_into(
        rig,
        &pose,
        |b| {
            rig.bone(b).bend().map(|_| BoneFrame {
                solution: BendSolution::STILL,
                bend: bends[b.index() - 1],
                hyperextended,
                pair_blend: None,
            })
        },
        &mut d,
    );
    let prepared = PreparedRig::new(rig);
    // Frame on the straight art so that every case of one rig shares a view.
    let mut straight = Vec::new();
    deformers_into(rig, &pose, |_| None, &mut straight);
    let bounds = prepared.deform(&straight, 0.01).bounds().unwrap();
    let transform = fit_transform(bounds, SIZE, SIZE, 0.22, rig.y_axis());
    let art = prepared.deform(&d, 0.1 / transform.sx);
    let mut pixmap = tiny_skia::Pixmap::new(SIZE, SIZE).unwrap();
    pixmap.fill(tiny_skia::Color::from_rgba8(0xf6, 0xf1, 0xe7, 255));
    draw_frame(&art, transform, &mut pixmap.as_mut());
    pixmap
}

fn limb(bones: &str, length: f32, width: [f32; 2]) -> String {
    format!(
        r##"{{ "name": "limb", "bones": [{bones}], "kind": "limb", "path": "M0,0 L{length},0",
             "width": [{}, {}], "fill": "#2f4b8f", "ink": "{INK}", "ink_width": 2 }}"##,
        width[0], width[1]
    )
}

fn one_bone(bend: f32) -> tiny_skia::Pixmap {
    let r = rig(
        &[("arm", 60.0, 0.0, true, false)],
        &limb(r#""arm""#, 60.0, [12.0, 12.0]),
    );
    draw(&r, &[bend], false)
}

fn leg(knee: f32, hinge: bool, bends: [f32; 2], hyper: bool) -> tiny_skia::Pixmap {
    let r = rig(
        &[
            ("thigh", 40.0, -90.0, true, false),
            ("shin", 40.0, knee, true, hinge),
        ],
        &limb(r#""thigh", "shin""#, 80.0, [12.0, 9.0]),
    );
    draw(&r, &bends, hyper)
}

fn check(name: &str, actual: &tiny_skia::Pixmap) {
    let path = root().join("tests/golden").join(format!("{name}.png"));
    if std::env::var_os("TOONBEND_BLESS").is_some_and(|v| v == "1") {
        actual.save_png(&path).unwrap();
        panic!(
            "{name}: reference rewritten at {}; run again without TOONBEND_BLESS",
            path.display()
        );
    }
    let expected = image::open(&path)
        .unwrap_or_else(|e| {
            panic!(
                "{name}: no reference at {} ({e}); bless with TOONBEND_BLESS=1",
                path.display()
            )
        })
        .to_rgba8();
    if let Err(message) = compare_images(
        name,
        &expected,
        &straight_rgba(actual),
        CHANNEL_THRESHOLD,
        MAX_DIFFERING,
    ) {
        panic!("{message}");
    }
}

#[test]
fn golden_bone_bent_convex() {
    check("bone_convex", &one_bone(0.9));
}

#[test]
fn golden_bone_bent_concave() {
    check("bone_concave", &one_bone(-0.9));
}

#[test]
fn golden_bone_at_zero() {
    check("bone_zero", &one_bone(0.0));
}

#[test]
fn golden_chain_across_a_bent_joint() {
    check("chain_bent_joint", &leg(-70.0, false, [0.6, -0.5], false));
}

#[test]
fn golden_hyperextended_pair() {
    check("hyperextended_pair", &leg(0.0, true, [0.7, 0.7], true));
}

#[test]
fn golden_tapered_stroke() {
    let r = rig(
        &[("arm", 60.0, 0.0, true, false)],
        &limb(r#""arm""#, 60.0, [18.0, 5.0]),
    );
    check("tapered", &draw(&r, &[0.7], false));
}

#[test]
fn golden_shape_and_line_on_a_rigid_bone() {
    let r = rig(
        &[("head", 30.0, 25.0, false, false)],
        &format!(
            r##"{{ "name": "face", "bones": ["head"], "kind": "shape", "fill": "#f4c9a0", "ink": "{INK}",
                  "ink_width": 2, "path": "M0,0 C0,-20 30,-20 30,0 C30,20 0,20 0,0 Z" }},
               {{ "name": "smile", "bones": ["head"], "kind": "line", "ink": "{INK}", "ink_width": 2,
                  "order": 1, "path": "M10,-5 Q15,-10 20,-5" }}"##
        ),
    );
    check("shape_and_line", &draw(&r, &[], false));
}

#[test]
fn golden_clip_frame_with_ground_and_shadow() {
    let text = std::fs::read_to_string(root().join("tests/data/leg.json")).unwrap();
    let r = Rig::from_json(&text).unwrap();
    let settings = RenderSettings {
        width: SIZE,
        height: SIZE,
        ..RenderSettings::default()
    };
    let renderer =
        ClipRenderer::new(&r, r.default_clip().unwrap(), &SolveOptions::default(), &settings).unwrap();
    check("clip_frame", &renderer.frame_pixmap(15).unwrap());
}
