//! The rig's optional `stage`: read, checked with errors that name the place, and used by
//! the renderer (ground line, contact shadows).

use toonbend::render::{ClipRenderer, RenderSettings};
use toonbend::{Rig, SolveOptions};

use crate::support::root;

fn leg_with(stage: &str) -> Result<Rig, toonbend::RigError> {
    let text = std::fs::read_to_string(root().join("tests/data/leg.json")).unwrap();
    let text = text.replacen("\"fps\": 24,", &format!("\"fps\": 24, {stage}"), 1);
    Rig::from_json(&text)
}

#[test]
fn a_stage_names_the_ground_and_the_shadow_casters() {
    let rig = leg_with(r#""stage": { "ground": -12.5, "shadows": ["foot", "shin"] },"#).unwrap();
    assert_eq!(rig.stage().ground(), Some(-12.5));
    let names: Vec<&str> = rig
        .stage()
        .shadows()
        .unwrap()
        .iter()
        .map(|&b| rig.bone(b).name())
        .collect();
    assert_eq!(names, ["foot", "shin"]);
    let renderer = ClipRenderer::new(
        &rig,
        rig.default_clip().unwrap(),
        &SolveOptions::default(),
        &RenderSettings::default(),
    )
    .unwrap();
    assert_eq!(renderer.ground(), -12.5);
}

#[test]
fn without_a_stage_the_ground_is_the_lowest_point_of_the_clip() {
    let rig = leg_with("").unwrap();
    assert_eq!(rig.stage().ground(), None);
    assert_eq!(rig.stage().shadows(), None);
    let renderer = ClipRenderer::new(
        &rig,
        rig.default_clip().unwrap(),
        &SolveOptions::default(),
        &RenderSettings::default(),
    )
    .unwrap();
    let ground = renderer.ground();
    let mut lowest = f32::INFINITY;
    for t in 0..renderer.frames() {
        let (_, _, art) = renderer.deform(t).unwrap();
        let low = art.bounds().unwrap().min.y;
        assert!(
            low >= ground - 0.5,
            "frame {t} reaches {low}, below the ground at {ground}"
        );
        lowest = lowest.min(low);
    }
    assert!(
        (lowest - ground).abs() < 0.5,
        "the ground {ground} is not at the lowest point {lowest}"
    );
}

#[test]
fn a_bad_stage_is_refused_with_its_place_named() {
    let e = leg_with(r#""stage": { "shadows": ["fot"] },"#)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("stage.shadows[0]") && e.contains("did you mean \"foot\""),
        "{e}"
    );
    let e = leg_with(r#""stage": { "shadows": ["foot", "foot"] },"#)
        .unwrap_err()
        .to_string();
    assert!(e.contains("stage.shadows[1]") && e.contains("duplicate"), "{e}");
    let e = leg_with(r#""stage": { "grund": 0 },"#).unwrap_err().to_string();
    // The list of known fields once came out empty (an off-by-one in the message parser).
    assert!(
        e.contains("did you mean \"ground\"") && e.contains("known fields: ground, shadows"),
        "{e}"
    );
    let e = leg_with(r#""stage": { "ground": "low" },"#)
        .unwrap_err()
        .to_string();
    assert!(e.contains("stage.ground"), "{e}");
}

#[test]
fn a_shadow_shrinks_as_its_foot_lifts() {
    // Frames of the swing clip with the foot low and high: the shadow's dark pixels count.
    let rig = leg_with(r#""stage": { "shadows": ["foot"] },"#).unwrap();
    let settings = RenderSettings {
        width: 200,
        height: 200,
        ..RenderSettings::default()
    };
    let renderer = ClipRenderer::new(
        &rig,
        rig.default_clip().unwrap(),
        &SolveOptions::default(),
        &settings,
    )
    .unwrap();
    let foot = rig.bone_id("foot").unwrap();
    let ground_px = {
        let mut p = tiny_skia::Point::from_xy(0.0, renderer.ground());
        renderer.transform(0).map_point(&mut p);
        p.y
    };
    // Shadow pixels: a band just under the ground line, darker than the background.
    let shadow = |t: usize| {
        let pixmap = renderer.frame_pixmap(t).unwrap();
        let y = (ground_px + 3.0) as u32;
        (0..pixmap.width())
            .filter(|&x| {
                let c = pixmap.pixel(x, y).unwrap();
                u16::from(c.red()) + u16::from(c.green()) + u16::from(c.blue()) < 3 * 0xe0
            })
            .count()
    };
    let height = |t: usize| {
        let (pose, _, _) = renderer.deform(t).unwrap();
        pose.bone(foot).start.y.min(pose.bone(foot).end.y)
    };
    let (low, high) = (0..renderer.frames()).fold((0, 0), |(lo, hi), t| {
        (
            if height(t) < height(lo) { t } else { lo },
            if height(t) > height(hi) { t } else { hi },
        )
    });
    assert!(height(high) - height(low) > 10.0);
    assert!(
        shadow(low) > shadow(high),
        "shadow at rest {} vs lifted {}",
        shadow(low),
        shadow(high)
    );
    assert!(shadow(low) > 5);
}
