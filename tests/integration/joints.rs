//! Joints stay closed: inside the disc of a limb's half-width around a joint, no background
//! shows and (for one stroke on a chain) no ink line crosses, bent or straight, on a folded
//! joint and on every frame of a clip.

use glam::Vec2;
use tiny_skia::{Pixmap, Point, Transform};

use toonbend::anim;
use toonbend::bend::BendSolution;
use toonbend::geom::PreparedRig;
use toonbend::render::{ClipRenderer, RenderSettings, draw_frame, fit_transform};
use toonbend::solve::{BoneFrame, deformers_into};
use toonbend::{Rig, SolveOptions};

use crate::support::root;

const BACKGROUND: [u8; 3] = [0xf6, 0xf1, 0xe7];
const FILL: [u8; 3] = [0x2f, 0x4b, 0x8f];

fn close(a: [u8; 3], b: [u8; 3], tol: u8) -> bool {
    a.iter().zip(&b).all(|(p, q)| p.abs_diff(*q) <= tol)
}

/// The colours of the pixels whose centres lie within `radius` pixels of `centre`.
fn disc(pixmap: &Pixmap, centre: Point, radius: f32) -> Vec<[u8; 3]> {
    let mut out = Vec::new();
    let r = radius.ceil() as i64 + 1;
    for y in (centre.y as i64 - r)..=(centre.y as i64 + r) {
        for x in (centre.x as i64 - r)..=(centre.x as i64 + r) {
            let (px, py) = (x as f32 + 0.5, y as f32 + 0.5);
            if (px - centre.x).hypot(py - centre.y) > radius {
                continue;
            }
            if let Some(c) = pixmap.pixel(x as u32, y as u32) {
                out.push([c.red(), c.green(), c.blue()]);
            }
        }
    }
    out
}

fn map(t: Transform, p: Vec2) -> Point {
    let mut q = Point::from_xy(p.x, p.y);
    t.map_point(&mut q);
    q
}

/// A thigh and a shin folded at the knee by `knee` degrees, with a limb on the chain or
/// one limb per bone.
fn folded_leg(knee: f32, chain: bool) -> Rig {
    let limb = |name: &str, bones: &str, length: f32, width: [f32; 2]| {
        format!(
            r##"{{ "name": "{name}", "bones": [{bones}], "kind": "limb", "path": "M0,0 L{length},0",
                 "width": [{}, {}], "fill": "#2f4b8f", "ink": "#1d1a1f", "ink_width": 2 }}"##,
            width[0], width[1]
        )
    };
    let strokes = if chain {
        limb("leg", r#""thigh", "shin""#, 100.0, [14.0, 14.0])
    } else {
        format!(
            "{}, {}",
            limb("thigh", r#""thigh""#, 50.0, [14.0, 14.0]),
            limb("shin", r#""shin""#, 50.0, [14.0, 14.0])
        )
    };
    Rig::from_json(&format!(
        r#"{{ "format": "toonbend/1", "fps": 24,
          "bones": [
            {{ "name": "hip", "length": 1 }},
            {{ "name": "thigh", "parent": "hip", "rotation": -90, "length": 50, "bend": {{ "front": 1 }} }},
            {{ "name": "shin", "parent": "thigh", "x": 50, "rotation": {knee}, "length": 50, "bend": {{ "front": 1 }} }}
          ],
          "strokes": [ {strokes} ] }}"#
    ))
    .unwrap()
}

/// Draws the folded leg with bends `[thigh, shin]` on 192x192; the knee's pixel and the scale.
fn render_folded(knee: f32, bends: [f32; 2], chain: bool) -> (Pixmap, Point, f32) {
    let rig = folded_leg(knee, chain);
    let pose = anim::sample(&rig, None, 0.0);
    let mut d = Vec::new();
    deformers_into(
        &rig,
        &pose,
        |b| {
            (b.index() > 0).then(|| BoneFrame {
                solution: BendSolution::STILL,
                bend: bends[b.index() - 1],
                hyperextended: false,
                pair_blend: None,
            })
        },
        &mut d,
    );
    let prepared = PreparedRig::new(&rig);
    let probe = prepared.deform(&d, 0.01);
    let transform = fit_transform(probe.bounds().unwrap(), 192, 192, 0.05, rig.y_axis());
    let art = prepared.deform(&d, 0.1 / transform.sx);
    let mut pixmap = Pixmap::new(192, 192).unwrap();
    pixmap.fill(tiny_skia::Color::from_rgba8(
        BACKGROUND[0],
        BACKGROUND[1],
        BACKGROUND[2],
        255,
    ));
    draw_frame(&art, transform, &mut pixmap.as_mut());
    (pixmap, map(transform, pose.bones[2].start), transform.sx)
}

const FOLDS: [(f32, [f32; 2]); 4] = [
    (-120.0, [0.7, -0.6]),
    (-150.0, [-0.5, 0.8]),
    (95.0, [0.6, 0.6]),
    (-60.0, [0.0, 0.0]),
];

#[test]
fn a_folded_bent_joint_shows_no_background_and_no_seam() {
    for chain in [true, false] {
        for (knee, bends) in FOLDS {
            let (pixmap, knee_px, scale) = render_folded(knee, bends, chain);
            // Half the width, less one pixel of anti-aliasing at the rim.
            let radius = 7.0 * scale - 1.0;
            assert!(radius > 5.0, "the disc must cover pixels: {radius}");
            let pixels = disc(&pixmap, knee_px, radius);
            let gaps = pixels.iter().filter(|c| close(**c, BACKGROUND, 40)).count();
            assert_eq!(
                gaps, 0,
                "knee {knee}, chain {chain}: {gaps} background pixels in the joint"
            );
            let not_fill = pixels.iter().filter(|c| !close(**c, FILL, 2)).count();
            assert_eq!(
                not_fill, 0,
                "knee {knee}, chain {chain}: {not_fill} pixels of ink or seam in the joint"
            );
        }
    }
}

#[test]
fn one_limb_per_bone_draws_as_one_chain_stroke_with_no_seam_at_the_joint() {
    // The child's ink would cross the parent's fill at the joint if each limb were inked
    // and filled on its own; drawn as a group they match the one stroke on the chain.
    for (knee, bends) in FOLDS {
        let (chain, _, _) = render_folded(knee, bends, true);
        let (parts, _, _) = render_folded(knee, bends, false);
        let differing = chain
            .pixels()
            .iter()
            .zip(parts.pixels())
            .filter(|(a, b)| {
                let (a, b) = (a.demultiply(), b.demultiply());
                a.red().abs_diff(b.red()) > 8
                    || a.green().abs_diff(b.green()) > 8
                    || a.blue().abs_diff(b.blue()) > 8
            })
            .count();
        assert!(
            differing <= 4,
            "knee {knee}: {differing} pixels differ from the chain stroke"
        );
    }
}

#[test]
fn every_frame_of_a_clip_keeps_the_knee_closed_bent_and_straight() {
    let text = std::fs::read_to_string(root().join("tests/data/leg.json")).unwrap();
    let rig = Rig::from_json(&text).unwrap();
    let clip = rig.clip_id("swing").unwrap();
    let shin = rig.bone_id("shin").unwrap();
    let settings = RenderSettings {
        width: 160,
        height: 160,
        shadows: false,
        ..RenderSettings::default()
    };
    for straight in [false, true] {
        let options = SolveOptions {
            straight,
            ..SolveOptions::default()
        };
        let renderer = ClipRenderer::new(&rig, clip, &options, &settings).unwrap();
        // The limb is 17 wide at the hip and 10 at the ankle; at the knee (60 of 115) 13.35.
        let radius = 0.5 * 13.35 * renderer.scale() - 1.0;
        assert!(radius > 3.0, "{radius}");
        for t in 0..renderer.frames() {
            let (_, deformers, _) = renderer.deform(t).unwrap();
            let pixmap = renderer.frame_pixmap(t).unwrap();
            // Where the knee is drawn: the joint itself on the bones' own arcs, carried off it
            // where the pair's one arc is blended in (the arc bulges past the joint).
            let drawn = deformers[shin.index()].map(glam::Vec2::ZERO);
            let knee = map(renderer.transform(t), drawn);
            let pixels = disc(&pixmap, knee, radius);
            assert!(!pixels.is_empty());
            let off = pixels.iter().filter(|c| !close(**c, FILL, 2)).count();
            assert_eq!(
                off, 0,
                "frame {t}, straight {straight}: {off} pixels in the knee are not the limb's fill"
            );
        }
    }
}
