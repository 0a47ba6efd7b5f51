//! Rubber-hose chains on whole clips: the hose walker's arms keep their length and their
//! joints, roundness 0 is the straight two-bone drawing, an automatic flop passes through the
//! straight limb, a stretched hose keeps its area, and the loader names a bad hose.

use glam::Vec2;

#[cfg(feature = "render")]
use toonbend::geom::{PreparedRig, signed_area2};
use toonbend::solve::{FlopMode, HoseOptions};
use toonbend::{BendTuning, BoneDeform, ClipBends, Rig, SolveOptions, sample};

use crate::support::root;

pub(crate) fn hose_walker() -> Rig {
    let text = std::fs::read_to_string(root().join("examples/walk_cycle/walker_hose.json")).unwrap();
    Rig::from_json(&text).unwrap()
}

/// The drawn length of a hose along its first bone's deformer and its second's.
fn drawn_length(upper: &BoneDeform, lower: &BoneDeform, l1: f32, l2: f32) -> f32 {
    let n = 600;
    let mut last = upper.map(Vec2::ZERO);
    let mut total = 0.0;
    for i in 1..=n {
        let x = (l1 + l2) * i as f32 / n as f32;
        let p = if x <= l1 {
            upper.map(Vec2::new(x, 0.0))
        } else {
            lower.map(Vec2::new(x - l1, 0.0))
        };
        total += p.distance(last);
        last = p;
    }
    total
}

#[test]
fn the_hose_walkers_arms_keep_their_length_and_their_joints() {
    let rig = hose_walker();
    let mut checked = 0;
    for clip in ["walk", "run", "throw"] {
        let id = rig.clip_id(clip).unwrap();
        let bends = ClipBends::solve(&rig, id, &SolveOptions::default());
        assert_eq!(bends.hoses().len(), 2, "both arms are hoses, the legs are not");
        for t in 0..bends.frames() {
            let pose = sample(&rig, Some(id), t as f32);
            let out = bends.deformers(&rig, &pose, t);
            for h in bends.hoses() {
                let (u, l) = (h.upper, h.lower);
                let (l1, l2) = (rig.bone(u).length(), rig.bone(l).length());
                let (shoulder, wrist) = (pose.bone(u).start, pose.bone(l).end);
                let (du, dl) = (&out[u.index()], &out[l.index()]);
                assert!(du.hose.is_some() && dl.hose.is_some());
                assert!(
                    du.map(Vec2::ZERO).distance(shoulder) < 1e-3,
                    "{clip} {t}: the root"
                );
                assert!(
                    dl.map(Vec2::new(l2, 0.0)).distance(wrist) < 1e-3,
                    "{clip} {t}: the end"
                );
                let reach = shoulder.distance(wrist) / (l1 + l2);
                if reach < 0.999 {
                    let drawn = drawn_length(du, dl, l1, l2);
                    // Realism softens the last of the straightening by shortening the hose a
                    // little; below that zone the length is the set length.
                    if reach < 1.0 - 0.35 * (1.0 - h.hose.settings.realism) {
                        assert!(
                            (drawn / (l1 + l2) - 1.0).abs() < 0.005,
                            "{clip} {t}: drawn {drawn}"
                        );
                        checked += 1;
                    } else {
                        assert!(drawn <= (l1 + l2) * 1.005, "{clip} {t}: drawn {drawn}");
                    }
                }
            }
        }
    }
    assert!(checked > 40, "{checked} frames checked");
}

#[test]
fn roundness_zero_unbent_is_the_straight_two_bone_drawing() {
    let rig = hose_walker();
    let run = rig.clip_id("run").unwrap();
    let straight = SolveOptions {
        straight: true,
        hose: HoseOptions {
            off: true,
            ..HoseOptions::RIGS
        },
        ..SolveOptions::default()
    };
    // `b_max 0`: no motion bend on the hose.
    let sharp = SolveOptions {
        tuning: BendTuning {
            b_max: Some(0.0),
            ..BendTuning::default()
        },
        hose: HoseOptions {
            roundness: Some(0.0),
            ..HoseOptions::RIGS
        },
        ..SolveOptions::default()
    };
    let (a, b) = (
        ClipBends::solve(&rig, run, &straight),
        ClipBends::solve(&rig, run, &sharp),
    );
    for t in 0..a.frames() {
        let pose = sample(&rig, Some(run), t as f32);
        let (da, db) = (a.deformers(&rig, &pose, t), b.deformers(&rig, &pose, t));
        for h in b.hoses() {
            for bone in [h.upper, h.lower] {
                let l = rig.bone(bone).length();
                for (x, y) in [
                    (0.0, 0.0),
                    (0.3 * l, 4.0),
                    (0.7 * l, -4.0),
                    (l, 0.0),
                    (0.5 * l, 6.0),
                ] {
                    let p = Vec2::new(x, y);
                    let (want, got) = (da[bone.index()].map(p), db[bone.index()].map(p));
                    assert!(
                        got.distance(want) < 2e-3,
                        "frame {t} bone {bone:?} at {p}: {got} vs {want}"
                    );
                }
            }
        }
    }
}

/// Two bones in a chain whose elbow folds one way, then the other, while the wrist stays
/// where it is near the shoulder: the skeleton's hinge side snaps from one frame to the
/// next.
const FLOPPING: &str = r##"{
  "format": "toonbend/1", "fps": 24,
  "bones": [
    { "name": "root", "length": 1 },
    { "name": "upper", "parent": "root", "rotation": -90, "length": 30,
      "bend": { "front": 1, "child": "lower", "hose": { "flop": "auto", "flop_frames": 6 } } },
    { "name": "lower", "parent": "upper", "x": 30, "length": 30, "bend": { "front": 1 } }
  ],
  "strokes": [
    { "name": "arm", "bones": ["upper", "lower"], "kind": "limb", "path": "M 0 0 L 60 0",
      "width": [8, 6], "fill": "#ffcc99", "ink": "#000000" }
  ],
  "clips": { "fold": { "frames": 24, "loop": false, "timelines": {
    "upper": { "rotate": [ { "frame": 0, "value": -40 }, { "frame": 11, "value": -40, "curve": "stepped" },
                           { "frame": 12, "value": 40 } ] },
    "lower": { "rotate": [ { "frame": 0, "value": 80 }, { "frame": 11, "value": 80, "curve": "stepped" },
                           { "frame": 12, "value": -80 } ] }
  } } }
}"##;

#[test]
fn an_automatic_flop_passes_through_the_straight_limb() {
    let rig = Rig::from_json(FLOPPING).unwrap();
    let clip = rig.clip_id("fold").unwrap();
    let options = SolveOptions::default();
    let bends = ClipBends::solve(&rig, clip, &options);
    let step = 2.0 / 6.0;
    let mut sides = Vec::new();
    for t in 0..bends.frames() {
        let s = bends.hose_side(t, 0);
        if let Some(&prev) = sides.last() {
            let jump: f32 = s - prev;
            assert!(jump.abs() <= step + 1e-5, "frame {t}: the side jumps {jump}");
        }
        sides.push(s);
    }
    assert!(sides[0] * sides[23] < 0.0, "it flops: {sides:?}");
    assert!(
        sides.iter().any(|s| s.abs() < step),
        "through straight: {sides:?}"
    );
    // The drawn hose: its middle leaves the chord by no more than the step allows each frame.
    let (upper, lower) = (rig.bone_id("upper").unwrap(), rig.bone_id("lower").unwrap());
    let mut last: Option<f32> = None;
    for t in 0..bends.frames() {
        let pose = sample(&rig, Some(clip), t as f32);
        let out = bends.deformers(&rig, &pose, t);
        let (root, end) = (pose.bone(upper).start, pose.bone(lower).end);
        let mid = out[upper.index()].map(Vec2::new(30.0, 0.0));
        let bulge = (end - root).normalize().perp_dot(mid - root);
        if let Some(prev) = last {
            assert!(
                (bulge - prev).abs() < 0.45 * 30.0,
                "frame {t}: the bulge jumps {prev} to {bulge}"
            );
        }
        last = Some(bulge);
    }
    // The hinge flop snaps where the skeleton does.
    let hinge = SolveOptions {
        hose: HoseOptions {
            flop: Some(FlopMode::Hinge),
            ..HoseOptions::RIGS
        },
        ..SolveOptions::default()
    };
    let snap = ClipBends::solve(&rig, clip, &hinge);
    assert_eq!(snap.hose_side(11, 0) * snap.hose_side(12, 0), -1.0);
}

/// The tube's area: its pieces are one outline when the limb is straight.
#[cfg(feature = "render")]
fn tube_area(rig: &Rig, options: &SolveOptions, frame: usize) -> f32 {
    let clip = rig.clip_id("pull").unwrap();
    let bends = ClipBends::solve(rig, clip, options);
    let pose = sample(rig, Some(clip), frame as f32);
    let prepared = PreparedRig::new(rig);
    let drawn = prepared.deform(&bends.deformers(rig, &pose, frame), 0.01);
    let body = &drawn.strokes()[0].body;
    assert_eq!(body.runs().count(), 1, "one outline");
    body.runs().map(|(run, _)| 0.5 * signed_area2(run).abs()).sum()
}

#[cfg(feature = "render")]
#[test]
fn a_stretched_hose_keeps_its_area() {
    // The chain pulled to 1.2 times its length by its bones' stretch.
    let rig = Rig::from_json(&FLOPPING.replace(
        r#""clips": { "fold""#,
        r#""clips": { "pull": { "frames": 10, "timelines": {
            "upper": { "rotate": [ { "frame": 0, "value": 0 } ],
                       "stretch": [ { "frame": 0, "value": 1 }, { "frame": 9, "value": 1.2 } ] },
            "lower": { "rotate": [ { "frame": 0, "value": 0 } ],
                       "stretch": [ { "frame": 0, "value": 1 }, { "frame": 9, "value": 1.2 } ] } } },
          "fold""#,
    ))
    .unwrap();
    let options = SolveOptions {
        tuning: BendTuning {
            b_max: Some(0.0),
            ..BendTuning::default()
        },
        ..SolveOptions::default()
    };
    let rest = tube_area(&rig, &options, 0);
    let pulled = tube_area(&rig, &options, 9);
    println!("tube area: {rest} straight at its length, {pulled} stretched 1.2 times");
    assert!((pulled / rest - 1.0).abs() < 0.02, "area {rest} then {pulled}");
    // Without the hose the paper's bone stretch makes the limb longer at its width.
    let paper = SolveOptions {
        hose: HoseOptions {
            off: true,
            ..HoseOptions::RIGS
        },
        ..options
    };
    assert!(tube_area(&rig, &paper, 9) / tube_area(&rig, &paper, 0) > 1.1);
}

#[test]
fn a_bad_hose_is_named_with_its_place_and_what_was_expected() {
    let bad = FLOPPING.replace(r#""flop": "auto""#, r#""flop": "auto", "roundness": 2"#);
    let e = Rig::from_json(&bad).unwrap_err().to_string();
    assert!(
        e.contains("bones[1].bend.hose.roundness") && e.contains("from 0 to 1"),
        "{e}"
    );
    // The child named does not bend: no chain.
    let lone = FLOPPING.replace(r#""length": 30, "bend": { "front": 1 } }"#, r#""length": 30 }"#);
    let e = Rig::from_json(&lone).unwrap_err().to_string();
    assert!(
        e.contains("bones[1].bend.hose") && e.contains("two-bone chain"),
        "{e}"
    );
    let word = FLOPPING.replace(r#""flop": "auto""#, r#""flop": "sideways""#);
    let e = Rig::from_json(&word).unwrap_err().to_string();
    assert!(
        e.contains("bones[1].bend.hose.flop") && e.contains(r#""hinge", "auto" or a list of keys"#),
        "{e}"
    );
}

#[test]
fn a_keyed_flop_multiplies_the_hinges_side() {
    // The elbow folds one way all clip long; the keys flop the hose over and back.
    let keyed = FLOPPING
        .replace(
            r#""flop": "auto", "flop_frames": 6"#,
            r#""flop": [ { "frame": 0, "value": 1 }, { "frame": 4, "value": 1 }, { "frame": 8, "value": -1 } ]"#,
        )
        .replace(r#"{ "frame": 12, "value": 40 }"#, r#"{ "frame": 12, "value": -40 }"#)
        .replace(r#"{ "frame": 12, "value": -80 }"#, r#"{ "frame": 12, "value": 80 }"#);
    let rig = Rig::from_json(&keyed).unwrap();
    let clip = rig.clip_id("fold").unwrap();
    let bends = ClipBends::solve(&rig, clip, &SolveOptions::default());
    let hinge = bends.hose_side(0, 0);
    assert_eq!(hinge.abs(), 1.0);
    assert_eq!(bends.hose_side(4, 0), hinge);
    assert!(
        (bends.hose_side(6, 0)).abs() < 1e-6,
        "halfway through the flop: straight"
    );
    assert_eq!(bends.hose_side(8, 0), -hinge);
    assert_eq!(bends.hose_side(20, 0), -hinge, "the last key holds");
}

#[test]
fn a_clamped_hose_stays_at_its_length_and_the_hand_follows_its_end() {
    let rig = Rig::from_json(
        &FLOPPING
            .replace(
                r#""bend": { "front": 1 } }"#,
                r#""bend": { "front": 1 } },
    { "name": "hand", "parent": "lower", "x": 30, "length": 8 }"#,
            )
            .replace(r#""flop": "auto""#, r#""flop": "auto", "overshoot": "clamp""#)
            .replace(
                r#""clips": { "fold""#,
                r#""clips": { "pull": { "frames": 10, "timelines": {
            "upper": { "stretch": [ { "frame": 0, "value": 1 }, { "frame": 9, "value": 1.2 } ] },
            "lower": { "stretch": [ { "frame": 0, "value": 1 }, { "frame": 9, "value": 1.2 } ] } } },
          "fold""#,
            ),
    )
    .unwrap();
    let clip = rig.clip_id("pull").unwrap();
    let bends = ClipBends::solve(&rig, clip, &SolveOptions::default());
    let pose = sample(&rig, Some(clip), 9.0);
    let out = bends.deformers(&rig, &pose, 9);
    let (upper, lower, hand) = (
        rig.bone_id("upper").unwrap(),
        rig.bone_id("lower").unwrap(),
        rig.bone_id("hand").unwrap(),
    );
    let root = pose.bone(upper).start;
    let wrist = pose.bone(lower).end;
    assert!(
        (root.distance(wrist) - 72.0).abs() < 1e-3,
        "the joints are pulled 1.2 times apart"
    );
    let end = out[lower.index()].map(Vec2::new(30.0, 0.0));
    let want = root + (wrist - root).normalize() * 60.0;
    assert!(
        end.distance(want) < 1e-3,
        "the hose ends at its length: {end} vs {want}"
    );
    assert!(
        out[hand.index()].pose.start.distance(end) < 1e-3,
        "the hand hangs from the hose's end"
    );
}
