//! The format documentation's example is a valid rig that does what the text says.

use toonbend::{ClipBends, Rig, SolveOptions};

use crate::support::root;

fn doc_example() -> String {
    let doc = std::fs::read_to_string(root().join("docs/format.md")).unwrap();
    let start = doc.find("```json\n").expect("docs/format.md has a json block") + 8;
    let end = start + doc[start..].find("```").expect("the json block ends");
    doc[start..end].to_string()
}

#[test]
fn format_doc_example_loads_and_bends() {
    let rig = Rig::from_json(&doc_example()).unwrap_or_else(|e| panic!("docs/format.md example: {e}"));
    assert_eq!(rig.bones().len(), 4);
    let clip = rig.clip_id("swing").unwrap();
    let bends = ClipBends::solve(&rig, clip, &SolveOptions::default());
    let thigh = rig.bone_id("thigh").unwrap();
    assert!(bends.series(thigh).iter().any(|b| b.abs() > 1f32.to_radians()));
}

#[test]
fn format_doc_example_travels_across_cycles() {
    let rig = Rig::from_json(&doc_example()).unwrap();
    let clip = rig.clip_id("swing");
    let hip = rig.bone_id("hip").unwrap();
    let at = |f: f32| toonbend::sample(&rig, clip, f).bone(hip).start;
    assert!((at(24.0) - at(0.0)).x > 119.0, "one cycle travels 120");
    assert!((at(48.0) - at(24.0)).x > 119.0, "and the next cycle too");
    assert!((at(36.0) - at(12.0)).x > 119.0);
}

#[test]
fn walker_example_is_valid_and_bends_visibly() {
    let text = std::fs::read_to_string(root().join("examples/walk_cycle/walker.json")).unwrap();
    let rig = Rig::from_json(&text).unwrap_or_else(|e| panic!("walker.json: {e}"));
    for name in ["walk", "run", "throw"] {
        assert!(rig.clip_id(name).is_some(), "walker has a {name} clip");
    }
    let walk = rig.clip_id("walk").unwrap();
    let bends = ClipBends::solve(&rig, walk, &SolveOptions::default());
    for limb in ["thigh_l", "shin_l", "upper_arm_l", "forearm_l"] {
        let series = bends.series(rig.bone_id(limb).unwrap());
        let visible = series.iter().filter(|b| b.abs() > 1f32.to_radians()).count();
        let largest = series.iter().fold(0.0f32, |m, b| m.max(b.abs()));
        assert!(
            largest > 10f32.to_radians(),
            "{limb} bends tens of degrees somewhere"
        );
        assert!(
            visible * 2 > series.len() / 2,
            "{limb} bends visibly on many frames: {visible}"
        );
    }
}
