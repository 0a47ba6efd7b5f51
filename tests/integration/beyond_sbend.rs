//! S- and C-bends (`SolveOptions::sbend`): each limb of the walker drawn as one curve with one
//! tangent at the knee or elbow, measured on the drawn geometry.

use glam::Vec2;

use toonbend::geom::{DeformedFrame, PreparedRig, distance_to_polyline};
use toonbend::{BoneDeform, ClipBends, Rig, Smoothing, SolveOptions, anim, solve};

use crate::support::root;

fn walker() -> Rig {
    let text = std::fs::read_to_string(root().join("examples/walk_cycle/walker.json")).unwrap();
    Rig::from_json(&text).unwrap()
}

/// Drawing tolerance in world units (the walker is about 170 units tall: a 500 px frame draws
/// to 0.03 units).
const TOLERANCE: f32 = 0.002;

/// The limbs: stroke name, upper bone, lower bone.
const LIMBS: [(&str, &str, &str); 4] = [
    ("leg_l", "thigh_l", "shin_l"),
    ("leg_r", "thigh_r", "shin_r"),
    ("arm_l", "upper_arm_l", "forearm_l"),
    ("arm_r", "upper_arm_r", "forearm_r"),
];

fn frame(rig: &Rig, bends: &ClipBends, t: usize) -> (anim::Pose, Vec<BoneDeform>, DeformedFrame) {
    let pose = anim::sample(rig, Some(bends.clip()), t as f32);
    let d = bends.deformers(rig, &pose, t);
    let art = PreparedRig::new(rig).deform(&d, TOLERANCE);
    (pose, d, art)
}

fn centreline<'a>(rig: &Rig, art: &'a DeformedFrame, name: &str) -> &'a [Vec2] {
    let s = art
        .strokes()
        .iter()
        .find(|s| rig.strokes()[s.stroke].name() == name)
        .unwrap();
    let mut runs = s.centreline.runs();
    let (run, _) = runs.next().unwrap();
    assert!(runs.next().is_none(), "{name}: one run");
    run
}

/// The point `dist` along `line` from its vertex `i`, forward or backward.
fn walk_from(line: &[Vec2], i: usize, dist: f32, forward: bool) -> Vec2 {
    let mut left = dist;
    let mut k = i;
    loop {
        let next = if forward { k + 1 } else { k.wrapping_sub(1) };
        let Some(&q) = line.get(next) else {
            return line[k];
        };
        let step = line[k].distance(q);
        if step >= left {
            return line[k].lerp(q, left / step);
        }
        left -= step;
        k = next;
    }
}

/// How much the drawn centreline turns at the joint nearest `joint` (degrees): the turn
/// between the chords from the joint to the points `d` and `2d` along the line on each side,
/// extrapolated to a zero distance (`2 turn(d) - turn(2d)`), so that a smooth bend counts
/// nothing and a corner its full angle.
fn kink_at(line: &[Vec2], joint: Vec2, d: f32) -> f32 {
    let (i, _) = line
        .iter()
        .enumerate()
        .map(|(i, p)| (i, p.distance(joint)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap();
    let turn = |dist: f32| {
        let before = line[i] - walk_from(line, i, dist, false);
        let after = walk_from(line, i, dist, true) - line[i];
        before.angle_to(after).to_degrees()
    };
    (2.0 * turn(d) - turn(2.0 * d)).abs()
}

/// Whether neither bone of a limb is hyperextended or blending into its pair on frame `t`
/// (those frames keep the paper's one arc over the pair).
fn own_arcs(bends: &ClipBends, t: usize, upper: toonbend::BoneId, lower: toonbend::BoneId) -> bool {
    [upper, lower].iter().all(|&b| {
        let c = bends.get(t, b).unwrap();
        !c.hyperextended && c.pair_blend.is_none()
    })
}

#[test]
fn sbend_limbs_are_smooth_at_the_middle_joint_and_keep_every_joint() {
    let rig = walker();
    // Against the paper's own arcs (its smoothing, its hard switch at a hinge's limit).
    let plain = SolveOptions {
        smoothing: Some(Smoothing::Paper),
        ..SolveOptions::default()
    };
    let sbend = SolveOptions { sbend: true, ..plain };
    let (mut checked, mut paper_kinks) = (0, 0);
    for clip in ["walk", "run", "throw"] {
        let id = rig.clip_id(clip).unwrap();
        let (paper, bent) = (
            ClipBends::solve(&rig, id, &plain),
            ClipBends::solve(&rig, id, &sbend),
        );
        assert_eq!(
            paper.series(rig.bone_id("shin_l").unwrap()),
            bent.series(rig.bone_id("shin_l").unwrap()),
            "the bends are the paper's"
        );
        for t in 0..bent.frames() {
            let (pose, _, art) = frame(&rig, &bent, t);
            let (_, _, paper_art) = frame(&rig, &paper, t);
            for (stroke, upper, lower) in LIMBS {
                let (u, l) = (rig.bone_id(upper).unwrap(), rig.bone_id(lower).unwrap());
                if !own_arcs(&bent, t, u, l) {
                    continue;
                }
                let line = centreline(&rig, &art, stroke);
                let (start, joint, end) = (pose.bone(u).start, pose.bone(l).start, pose.bone(l).end);
                for (what, p) in [("start", start), ("middle", joint), ("end", end)] {
                    let off = distance_to_polyline(p, line);
                    assert!(
                        off < 2.0 * TOLERANCE,
                        "{clip} {t} {stroke}: the {what} joint is {off} off the line"
                    );
                }
                let kink = kink_at(line, joint, 1.0);
                assert!(
                    kink < 1.0,
                    "{clip} {t} {stroke}: the line turns {kink} degrees at the joint"
                );
                let paper_kink = kink_at(centreline(&rig, &paper_art, stroke), joint, 1.0);
                if paper_kink > 10.0 {
                    paper_kinks += 1;
                }
                checked += 1;
            }
        }
    }
    assert!(checked > 200, "{checked} limbs checked");
    assert!(
        paper_kinks > checked / 4,
        "the paper's limbs do kink at the joint ({paper_kinks} of {checked})"
    );
}

#[test]
fn sbend_strokes_follow_the_curve_within_the_tolerance() {
    let rig = walker();
    let id = rig.clip_id("run").unwrap();
    let bent = ClipBends::solve(
        &rig,
        id,
        &SolveOptions {
            sbend: true,
            ..SolveOptions::default()
        },
    );
    for t in 0..bent.frames() {
        let (pose, d, art) = frame(&rig, &bent, t);
        for (stroke, upper, lower) in LIMBS {
            let (u, l) = (rig.bone_id(upper).unwrap(), rig.bone_id(lower).unwrap());
            if !own_arcs(&bent, t, u, l) {
                continue;
            }
            let line = centreline(&rig, &art, stroke);
            for b in [u, l] {
                let span = d[b.index()].span.expect("a limb bone has a span");
                let chord = pose.bone(b).length();
                for i in 0..=200 {
                    let p = span.frame(chord * i as f32 / 200.0, 0.0).point;
                    let off = distance_to_polyline(p, line);
                    assert!(
                        off <= 1.5 * TOLERANCE,
                        "{stroke} frame {t}: {off} from the true curve"
                    );
                }
            }
        }
    }
}

#[test]
fn opposite_bends_draw_an_s_and_like_bends_a_c() {
    // A straight leg hanging down, its two bones bent by hand through the deformer API.
    let rig = Rig::from_json(
        r##"{ "format": "toonbend/1", "fps": 24,
          "bones": [
            { "name": "hip", "length": 10 },
            { "name": "thigh", "parent": "hip", "rotation": -90, "length": 50, "bend": { "front": 1, "child": "shin" } },
            { "name": "shin", "parent": "thigh", "x": 50, "length": 50, "bend": { "front": 1 } } ],
          "strokes": [ { "name": "leg", "bones": ["thigh", "shin"], "kind": "limb", "path": "M0,0 L100,0",
                         "width": [10, 8], "fill": "#2f4b8f" } ] }"##,
    )
    .unwrap();
    let pose = anim::sample(&rig, None, 0.0);
    let side = |bends: [f32; 2]| {
        let cell = |b: toonbend::BoneId| {
            (b.index() > 0).then(|| toonbend::BoneFrame {
                bend: bends[b.index() - 1],
                ..toonbend::BoneFrame::STILL
            })
        };
        let mut d = Vec::new();
        solve::deformers_into(&rig, &pose, cell, &mut d);
        solve::apply_sbends(&rig, &pose, cell, &mut d);
        let art = PreparedRig::new(&rig).deform(&d, TOLERANCE);
        let line = centreline(&rig, &art, "leg");
        // The front is +x for a leg hanging down with front +1 (perp of -y is +x).
        let at = |y: f32| {
            line.iter()
                .min_by(|a, b| (a.y - y).abs().total_cmp(&(b.y - y).abs()))
                .unwrap()
                .x
        };
        (at(-25.0), at(-75.0), kink_at(line, Vec2::new(0.0, -50.0), 1.0))
    };
    let (upper, lower, kink) = side([0.6, -0.6]);
    assert!(upper > 1.0 && lower < -1.0, "an S: {upper}, {lower}");
    assert!(kink < 1.0, "{kink}");
    let (upper, lower, kink) = side([0.6, 0.6]);
    assert!(upper > 1.0 && lower > 1.0, "a C: {upper}, {lower}");
    assert!(kink < 1.0, "{kink}");
    let (upper, lower, _) = side([0.0, 0.0]);
    assert!(
        upper.abs() < 1e-3 && lower.abs() < 1e-3,
        "straight stays straight"
    );
}

#[test]
fn sbend_leaves_lone_bones_and_hyperextended_pairs_on_their_arcs() {
    let rig = walker();
    let id = rig.clip_id("walk").unwrap();
    // With the paper's smoothing and the default one, which fades the knee into the pair's
    // arc and marks only the lower bone hyperextended once it is whole.
    for smoothing in [Smoothing::Paper, Smoothing::STEADY] {
        let bent = ClipBends::solve(
            &rig,
            id,
            &SolveOptions {
                sbend: true,
                smoothing: Some(smoothing),
                ..SolveOptions::default()
            },
        );
        let mut hyper = 0;
        for t in 0..bent.frames() {
            let pose = anim::sample(&rig, Some(id), t as f32);
            let d = bent.deformers(&rig, &pose, t);
            for b in rig.bone_ids() {
                let name = rig.bone(b).name();
                let limb = LIMBS.iter().find(|l| [l.1, l.2].contains(&name));
                // A limb whose lower bone is hyperextended is drawn on the pair's one arc.
                let h = limb.is_some_and(|l| {
                    let lower = rig.bone_id(l.2).unwrap();
                    bent.get(t, lower).is_some_and(|c| c.hyperextended)
                });
                hyper += usize::from(h);
                assert_eq!(
                    d[b.index()].span.is_some(),
                    limb.is_some() && !h,
                    "{smoothing}: {name} frame {t}"
                );
            }
        }
        assert!(hyper > 0, "{smoothing}: the walk's knees reach their limit");
    }
}
