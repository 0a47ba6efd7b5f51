//! The line of action on the walker: from the supporting foot, through the hips, to the head.

use toonbend::{Rig, line_of_action};

use crate::support::root;

#[test]
fn walker_line_of_action_runs_from_the_low_foot_to_the_head() {
    let text = std::fs::read_to_string(root().join("examples/walk_cycle/walker.json")).unwrap();
    let rig = Rig::from_json(&text).unwrap();
    let spine = line_of_action::spine_chain(&rig);
    let names: Vec<&str> = spine.iter().map(|&b| rig.bone(b).name()).collect();
    assert_eq!(names, ["hips", "torso", "head"]);
    let clip = rig.clip_id("walk");
    let head = rig.bone_id("head").unwrap();
    for frame in 0..28 {
        let pose = toonbend::sample(&rig, clip, frame as f32);
        let line = line_of_action::line_of_action(&rig, &pose).expect("the walker has a line");
        let lowest_foot = ["shin_l", "shin_r"]
            .iter()
            .map(|n| pose.bone(rig.bone_id(n).unwrap()).end)
            .min_by(|a, b| a.y.total_cmp(&b.y))
            .unwrap();
        assert!(
            line.points[0].distance(lowest_foot) < 1e-3,
            "frame {frame} starts at the low foot"
        );
        assert!(
            line.points[3].distance(pose.bone(head).end) < 1e-3,
            "frame {frame} ends at the head"
        );
    }
}
