//! The rigid art at a bent limb's end (a hand, a shoe) turns with the limb by default, about
//! the joint; `follow_ends: false` carries it by its bone, as the paper does.

use glam::Vec2;

use toonbend::{BoneDeform, ClipBends, Rig, SolveOptions, sample};

use crate::support::root;

fn walker() -> Rig {
    let text = std::fs::read_to_string(root().join("examples/walk_cycle/walker.json")).unwrap();
    Rig::from_json(&text).unwrap()
}

/// The derivative of `d.map` along the bone at `u`, by a central difference (a step large
/// enough for the f32 rounding of world coordinates in the hundreds).
fn drawn_direction(d: &BoneDeform, u: f32) -> Vec2 {
    (d.map(Vec2::new(u + 0.1, 0.0)) - d.map(Vec2::new(u - 0.1, 0.0))).normalize()
}

#[test]
fn a_deformers_direction_is_the_derivative_of_its_mapping() {
    let rig = walker();
    let walk = rig.clip_id("walk").unwrap();
    let bends = ClipBends::solve(&rig, walk, &SolveOptions::default());
    let (mut blended, mut checked) = (0, 0);
    for t in 0..bends.frames() {
        let pose = sample(&rig, Some(walk), t as f32);
        for (b, d) in bends.deformers(&rig, &pose, t).iter().enumerate() {
            let length = rig.bones()[b].length();
            for u in [0.5 * length, length] {
                let (got, want) = (d.direction(Vec2::new(u, 0.0)).normalize(), drawn_direction(d, u));
                assert!(
                    got.angle_to(want).abs() < 2e-3,
                    "bone {b} frame {t} at {u}: {got} vs {want}"
                );
                checked += 1;
            }
            blended += usize::from(d.blend.is_some());
        }
    }
    assert!(blended > 0 && checked > 500, "{blended} blended of {checked}");
}

#[test]
fn a_shoe_meets_its_bent_shin_without_a_corner_and_keeps_its_ankle() {
    let rig = walker();
    let walk = rig.clip_id("walk").unwrap();
    let (shin, foot) = (rig.bone_id("shin_l").unwrap(), rig.bone_id("foot_l").unwrap());
    let follow = ClipBends::solve(&rig, walk, &SolveOptions::default());
    let rigid = ClipBends::solve(
        &rig,
        walk,
        &SolveOptions {
            follow_ends: false,
            ..SolveOptions::default()
        },
    );
    // The frame where the near shin bends most.
    let t = (0..follow.frames())
        .max_by(|&a, &b| follow.bend(a, shin).abs().total_cmp(&follow.bend(b, shin).abs()))
        .unwrap();
    assert!(
        follow.bend(t, shin).abs() > 60f32.to_radians(),
        "{}",
        follow.bend(t, shin)
    );
    let pose = sample(&rig, Some(walk), t as f32);
    // The angle at the ankle between the drawn shin's end and the shoe, against the
    // skeleton's own angle there.
    let corner = |bends: &ClipBends| {
        let d = bends.deformers(&rig, &pose, t);
        let end = d[shin.index()].direction(Vec2::new(rig.bone(shin).length(), 0.0));
        let shoe = d[foot.index()].pose.axis();
        let ankle = d[foot.index()].map(Vec2::ZERO);
        (end.angle_to(shoe), ankle)
    };
    let rest = pose.bone(shin).axis().angle_to(pose.bone(foot).axis());
    let (turned, ankle) = corner(&follow);
    let (kinked, rigid_ankle) = corner(&rigid);
    assert!((turned - rest).abs() < 1e-3, "follow: {turned} against {rest}");
    // Carried rigidly the shoe meets the curve at a corner of half the bend.
    assert!(
        (kinked - rest).abs() > 25f32.to_radians(),
        "rigid: {kinked} against {rest}"
    );
    // The ankle stays where the skeleton puts it, either way.
    assert!(ankle.distance(pose.bone(shin).end) < 1e-3 && rigid_ankle.distance(ankle) < 1e-3);
}
