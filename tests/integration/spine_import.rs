//! `import-spine`'s reading and posing, on Spine files written by hand for these tests: a
//! two-bone arm, a walker with Bezier curves (and shear, scale and an inherit mode), and an
//! arm with an IK constraint to refuse.

use glam::DVec2;

use crate::support::root;
use toonbend::spine::{At, Constraints, SpineImportOptions, import, pose_into, read_skeleton};
use toonbend::{Rig, sample};

fn fixture(name: &str) -> String {
    std::fs::read_to_string(root().join("tests/data/spine").join(name)).unwrap()
}

/// Every joint of the rig imported lies where Spine's world transforms put the bone's start
/// and its tip, on every frame written.
#[test]
fn the_imported_rig_puts_every_joint_where_spine_does() {
    for file in ["two_bone_arm.json", "walker_bezier.json"] {
        let skeleton = read_skeleton(&fixture(file)).unwrap();
        let imported = import(&skeleton, &SpineImportOptions::default()).unwrap();
        let rig = Rig::from_json(&imported.to_json()).unwrap();
        let mut world = Vec::new();
        let mut worst = 0.0f64;
        for anim in &skeleton.animations {
            let clip = rig.clip_id(&anim.name).unwrap();
            let frames = rig.clip(clip).frames();
            for f in 0..=frames {
                let time = (f64::from(f) / f64::from(rig.fps())).min(anim.duration);
                pose_into(
                    &skeleton,
                    Some(At {
                        animation: anim,
                        time,
                    }),
                    &mut world,
                )
                .unwrap();
                let pose = sample(&rig, Some(clip), f as f32);
                for (k, (w, p)) in world.iter().zip(&pose.bones).enumerate() {
                    let start = DVec2::new(w.x, w.y);
                    let tip = start + DVec2::new(w.a, w.c) * skeleton.bones[k].length;
                    let mut off = start.distance(p.start.as_dvec2());
                    // A handle of length 0 has no tip (the rig gives it a short length).
                    if skeleton.bones[k].length > 0.0 {
                        off = off.max(tip.distance(p.end.as_dvec2()));
                    }
                    worst = worst.max(off);
                    assert!(
                        off < 1e-3,
                        "{file} {} frame {f}: {} off by {off}",
                        anim.name,
                        skeleton.bones[k].name
                    );
                }
            }
        }
        assert!(worst >= 0.0);
    }
}

#[test]
fn curves_steps_and_shear_pose_as_the_format_says() {
    let skeleton = read_skeleton(&fixture("two_bone_arm.json")).unwrap();
    let wave = &skeleton.animations[0];
    let mut w = Vec::new();
    // Stepped: the upper arm holds 0 until 0.25 s.
    pose_into(
        &skeleton,
        Some(At {
            animation: wave,
            time: 0.2,
        }),
        &mut w,
    )
    .unwrap();
    let upper = w[2].c.atan2(w[2].a).to_degrees();
    assert!((upper - -80.0).abs() < 1e-9, "{upper}");
    // The forearm's Bezier: an ease-in from 0 to 70 over 0.5 s, slower than the line at 0.1 s.
    let fore =
        |w: &[toonbend::spine::World]| (w[3].c.atan2(w[3].a) - w[2].c.atan2(w[2].a)).to_degrees() - 10.0;
    pose_into(
        &skeleton,
        Some(At {
            animation: wave,
            time: 0.1,
        }),
        &mut w,
    )
    .unwrap();
    let eased = fore(&w);
    assert!(eased > 0.0 && eased < 14.0, "{eased}");
    pose_into(
        &skeleton,
        Some(At {
            animation: wave,
            time: 0.5,
        }),
        &mut w,
    )
    .unwrap();
    assert!((fore(&w) - 70.0).abs() < 1e-6);
    // The walker: its foot takes only its shin's translation, so its world angle is its own.
    let walker = read_skeleton(&fixture("walker_bezier.json")).unwrap();
    pose_into(&walker, None, &mut w).unwrap();
    let foot = walker.bone_index("foot_l").unwrap();
    assert!(w[foot].c.abs() < 1e-12 && (w[foot].a - 1.0).abs() < 1e-12);
    // Its torso's shear turns the y axis, not the x axis.
    let torso = walker.bone_index("torso").unwrap();
    let dot = w[torso].a * w[torso].b + w[torso].c * w[torso].d;
    assert!((dot - (-(4f64).to_radians().sin())).abs() < 1e-9, "{dot}");
}

#[test]
fn a_walk_that_ends_where_it_starts_loops_and_its_limbs_bend() {
    let skeleton = read_skeleton(&fixture("walker_bezier.json")).unwrap();
    let imported = import(&skeleton, &SpineImportOptions::default()).unwrap();
    assert_eq!(imported.report.clips, vec![("walk".to_string(), 24, true)]);
    assert_eq!(imported.report.limbs.len(), 8);
    let rig = Rig::from_json(&imported.to_json()).unwrap();
    assert_eq!(rig.bendable_bones().count(), 8);
    // The far side (its slots drawn first) is the right.
    let thigh_r = rig.strokes().iter().find(|s| s.name() == "thigh_r").unwrap();
    let thigh_l = rig.strokes().iter().find(|s| s.name() == "thigh_l").unwrap();
    assert!(thigh_r.order() < thigh_l.order());
}

#[test]
fn constraints_are_refused_by_name_unless_ignored() {
    let skeleton = read_skeleton(&fixture("ik_arm.json")).unwrap();
    let refused = import(&skeleton, &SpineImportOptions::default()).unwrap_err();
    assert_eq!(refused.place, "ik[0]");
    assert!(
        refused.message.contains("\"reach\" is an IK constraint"),
        "{refused}"
    );
    let options = SpineImportOptions {
        constraints: Constraints::Ignore,
        ..SpineImportOptions::default()
    };
    let imported = import(&skeleton, &options).unwrap();
    assert_eq!(
        imported.report.ignored_constraints,
        vec!["ik[0] \"reach\"".to_string()]
    );
}

#[test]
fn limbs_given_by_hand_and_animations_asked_for() {
    let skeleton = read_skeleton(&fixture("two_bone_arm.json")).unwrap();
    let options = SpineImportOptions {
        limbs: vec!["arm:upper_arm_r,forearm_r".parse().unwrap()],
        animations: vec!["wave".into()],
        fps: Some(12.0),
        ..SpineImportOptions::default()
    };
    let imported = import(&skeleton, &options).unwrap();
    assert_eq!(imported.report.clips[0].1, 12);
    let missing = SpineImportOptions {
        animations: vec!["wav".into()],
        ..SpineImportOptions::default()
    };
    let e = import(&skeleton, &missing).unwrap_err();
    assert!(e.to_string().contains("(did you mean \"wave\"?)"), "{e}");
    let bad_limb = SpineImportOptions {
        limbs: vec!["arm:upper_arm_r,hand_r".parse().unwrap()],
        ..SpineImportOptions::default()
    };
    assert!(
        import(&skeleton, &bad_limb)
            .unwrap_err()
            .to_string()
            .contains("is not a child")
    );
}
