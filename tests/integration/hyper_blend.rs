//! The hyperextension blend: an option of the paper's smoothing that fades a hinge into its
//! pair's one arc before the limit, instead of the paper's hard switch. (The default steady
//! smoothing fades every hinge in by its own rule: `steady.rs`.)

use toonbend::{BendTuning, ClipBends, Rig, Smoothing, SolveOptions};

use crate::support::root;

/// The paper's smoothing, which the blend is an option of.
fn paper() -> SolveOptions {
    SolveOptions {
        smoothing: Some(Smoothing::Paper),
        ..SolveOptions::default()
    }
}

fn walker() -> Rig {
    let text = std::fs::read_to_string(root().join("examples/walk_cycle/walker.json")).unwrap();
    Rig::from_json(&text).unwrap()
}

#[test]
fn without_the_option_nothing_blends() {
    let rig = walker();
    let walk = rig.clip_id("walk").unwrap();
    let bends = ClipBends::solve(&rig, walk, &paper());
    for t in 0..bends.frames() {
        for &b in bends.bones() {
            assert!(bends.get(t, b).unwrap().pair_blend.is_none());
        }
    }
}

#[test]
fn the_blend_rises_toward_the_limit_and_keeps_the_switch() {
    let rig = walker();
    let walk = rig.clip_id("walk").unwrap();
    let plain = ClipBends::solve(&rig, walk, &paper());
    let options = SolveOptions {
        tuning: BendTuning {
            hyper_blend: Some(12f32.to_radians()),
            ..BendTuning::default()
        },
        ..paper()
    };
    let blended = ClipBends::solve(&rig, walk, &options);
    let shin = rig.bone_id("shin_l").unwrap();
    let thigh = rig.bone_id("thigh_l").unwrap();
    let mut partial = 0;
    for t in 0..plain.frames() {
        let (p, q) = (plain.get(t, shin).unwrap(), blended.get(t, shin).unwrap());
        // The bends themselves and the hard switch are the paper's either way.
        assert_eq!(p.bend, q.bend, "frame {t}");
        assert_eq!(p.hyperextended, q.hyperextended, "frame {t}");
        if let Some(pair) = q.pair_blend {
            assert!(!q.hyperextended && pair.weight > 0.0 && pair.weight <= 1.0);
            assert_eq!(
                blended.get(t, thigh).unwrap().pair_blend,
                Some(pair),
                "both bones blend"
            );
            partial += 1;
        }
    }
    assert!(partial > 0, "some frames of the walk come near the knee's limit");
}

#[test]
fn a_blended_deformer_lies_between_the_own_and_the_pair_arcs() {
    let rig = walker();
    let walk = rig.clip_id("walk").unwrap();
    let options = SolveOptions {
        tuning: BendTuning {
            hyper_blend: Some(12f32.to_radians()),
            ..BendTuning::default()
        },
        ..paper()
    };
    let bends = ClipBends::solve(&rig, walk, &options);
    let shin = rig.bone_id("shin_l").unwrap();
    let t = (0..bends.frames())
        .find(|&t| bends.get(t, shin).unwrap().pair_blend.is_some())
        .unwrap();
    let pose = toonbend::sample(&rig, Some(walk), t as f32);
    let deformers = bends.deformers(&rig, &pose, t);
    let d = deformers[shin.index()];
    let (pair, w) = d.blend.expect("the shin blends on this frame");
    let local = glam::Vec2::new(10.0, 3.0);
    let straight = d.pose.to_world(local);
    let own = d.arc.frame_of_world(straight).point;
    let other = pair.frame_of_world(straight).point;
    assert!(d.map(local).distance(own.lerp(other, w)) < 1e-4);
    // The ankle stays where the skeleton puts it whatever the weight.
    let ankle = d.map(glam::Vec2::new(rig.bone(shin).length(), 0.0));
    assert!(ankle.distance(pose.bone(shin).end) < 1e-3);
}
