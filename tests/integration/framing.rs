//! Framing a clip: one view for every frame, the same for straight and bent, following a
//! travelling root, with tick marks that slide under it.

use tiny_skia::Point;
use toonbend::render::{ClipRenderer, Framing, RenderSettings};
use toonbend::{BendTuning, Rig, SolveOptions};

use crate::support::root;

fn leg() -> Rig {
    Rig::from_json(&std::fs::read_to_string(root().join("tests/data/leg.json")).unwrap()).unwrap()
}

fn px(r: &ClipRenderer<'_>, t: usize, x: f32, y: f32) -> Point {
    let mut p = Point::from_xy(x, y);
    r.transform(t).map_point(&mut p);
    p
}

#[test]
fn straight_and_bent_share_the_view_on_every_frame() {
    let rig = leg();
    for clip in ["swing", "stride"] {
        let clip = rig.clip_id(clip).unwrap();
        let settings = RenderSettings::cell(120, 90);
        let bent = ClipRenderer::new(&rig, clip, &SolveOptions::default(), &settings).unwrap();
        let options = SolveOptions {
            straight: true,
            tuning: BendTuning {
                b_max: Some(0.3),
                ..BendTuning::default()
            },
            ..SolveOptions::default()
        };
        let straight = ClipRenderer::new(&rig, clip, &options, &settings).unwrap();
        assert_eq!(bent.ground(), straight.ground());
        for t in 0..bent.frames() {
            assert_eq!(bent.transform(t), straight.transform(t), "frame {t}");
        }
    }
}

#[test]
fn auto_follows_a_travelling_root_and_fits_one_that_stays() {
    let rig = leg();
    let make = |clip: &str, framing| {
        let settings = RenderSettings {
            framing,
            ..RenderSettings::default()
        };
        ClipRenderer::new(
            &rig,
            rig.clip_id(clip).unwrap(),
            &SolveOptions::default(),
            &settings,
        )
        .unwrap()
    };
    assert!(make("stride", Framing::Auto).follows());
    assert!(!make("swing", Framing::Auto).follows());
    let hip = rig.bone_id("hip").unwrap();
    let follow = make("stride", Framing::Follow);
    let fit = make("stride", Framing::Fit);
    let root_px = |r: &ClipRenderer<'_>, t: usize| {
        let (pose, _, _) = r.deform(t).unwrap();
        px(r, t, pose.bone(hip).start.x, pose.bone(hip).start.y).x
    };
    let first = root_px(&follow, 0);
    for t in 0..follow.frames() {
        assert!(
            (root_px(&follow, t) - first).abs() < 1e-2,
            "frame {t}: the followed root moved"
        );
    }
    assert!(
        root_px(&fit, 23) - root_px(&fit, 0) > 100.0,
        "a fixed view shows the travel"
    );
}

#[test]
fn every_frame_is_inside_the_canvas() {
    let rig = leg();
    for (clip, framing) in [
        ("swing", Framing::Auto),
        ("stride", Framing::Follow),
        ("stride", Framing::Fit),
    ] {
        let settings = RenderSettings {
            width: 200,
            height: 120,
            framing,
            ..RenderSettings::default()
        };
        let r = ClipRenderer::new(
            &rig,
            rig.clip_id(clip).unwrap(),
            &SolveOptions::default(),
            &settings,
        )
        .unwrap();
        for t in 0..r.frames() {
            let (_, _, art) = r.deform(t).unwrap();
            let b = art.bounds().unwrap();
            for (x, y) in [(b.min.x, b.min.y), (b.max.x, b.max.y)] {
                let p = px(&r, t, x, y);
                assert!(
                    (0.0..=200.0).contains(&p.x) && (0.0..=120.0).contains(&p.y),
                    "{clip} {framing:?} frame {t}: {p:?} off the canvas"
                );
            }
        }
    }
}

#[test]
fn the_ground_marks_slide_under_a_followed_walker() {
    let rig = leg();
    let settings = RenderSettings {
        width: 200,
        height: 200,
        shadows: false,
        framing: Framing::Follow,
        ..RenderSettings::default()
    };
    let r = ClipRenderer::new(
        &rig,
        rig.clip_id("stride").unwrap(),
        &SolveOptions::default(),
        &settings,
    )
    .unwrap();
    let gy = px(&r, 0, 0.0, r.ground()).y;
    // The row through the ticks, a little under the line.
    let row = |t: usize| -> Vec<u8> {
        let p = r.frame_pixmap(t).unwrap();
        let y = (gy + 4.0) as u32;
        (0..200).map(|x| p.pixel(x, y).unwrap().red()).collect()
    };
    let (a, b) = (row(0), row(3));
    assert!(a.iter().any(|&v| v < 0xe0), "ticks are drawn");
    assert_ne!(a, b, "the ticks moved with the travel");
}
