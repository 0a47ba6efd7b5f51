//! Deformation measured: how far the drawn polylines stray from the true bent curves, the
//! width of a bent tube, chains across joints and hyperextended pairs.

use glam::Vec2;

use super::*;
use crate::anim;
use crate::bend::BendSolution;
use crate::rig2d::Rig;
use crate::solve::{BoneDeform, BoneFrame, deformers_into};

/// A hip with a thigh hanging down (rotation -90) and a shin, each `len` long, and the strokes.
fn leg(knee_deg: f32, hinge: bool, strokes: &str) -> Rig {
    let hinge = if hinge { r#", "hinge_limit_deg": 180"# } else { "" };
    Rig::from_json(&format!(
        r#"{{ "format": "toonbend/1", "fps": 24,
          "bones": [
            {{ "name": "hip", "length": 10 }},
            {{ "name": "thigh", "parent": "hip", "rotation": -90, "length": 50, "bend": {{ "front": 1 }} }},
            {{ "name": "shin", "parent": "thigh", "x": 50, "rotation": {knee_deg}, "length": 50,
              "bend": {{ "front": 1 {hinge} }} }}
          ],
          "strokes": [ {strokes} ] }}"#
    ))
    .unwrap()
}

/// The setup pose's deformers with the given bends (thigh, shin) and hyperextension flag.
fn deformers(rig: &Rig, bends: [f32; 2], hyper: bool) -> Vec<BoneDeform> {
    let pose = anim::sample(rig, None, 0.0);
    let mut out = Vec::new();
    deformers_into(
        rig,
        &pose,
        |b| {
            (b.index() > 0).then(|| BoneFrame {
                solution: BendSolution::STILL,
                bend: bends[b.index() - 1],
                hyperextended: hyper,
                pair_blend: None,
            })
        },
        &mut out,
    );
    out
}

/// The larger of the two one-sided distances between a polyline and a densely sampled curve.
fn hausdorff(line: &[Vec2], curve: &[Vec2]) -> f32 {
    let there = curve
        .iter()
        .map(|&c| distance_to_polyline(c, line))
        .fold(0.0, f32::max);
    let mut back = 0.0f32;
    for w in line.windows(2) {
        for i in 0..=20 {
            let p = w[0].lerp(w[1], i as f32 / 20.0);
            back = back.max(distance_to_polyline(p, curve));
        }
    }
    there.max(back)
}

fn only_run(lines: &Polylines) -> Vec<Vec2> {
    assert_eq!(lines.run_count(), 1, "one run");
    lines.runs().next().unwrap().0.to_vec()
}

const TOL: f32 = 0.05;

#[test]
fn a_straight_segment_on_a_bent_bone_is_an_arc_within_the_tolerance() {
    let rig = leg(
        0.0,
        false,
        r#"{ "name": "s", "bones": ["thigh"], "kind": "line", "path": "M0,0 L50,0" }"#,
    );
    let prepared = PreparedRig::new(&rig);
    for bend in [1.2f32, 0.3, -0.7] {
        let d = deformers(&rig, [bend, 0.0], false);
        let frame = prepared.deform(&d, TOL);
        let line = only_run(&frame.strokes()[0].centreline);
        let thigh = &d[1];
        let truth: Vec<Vec2> = (0..=5000)
            .map(|i| thigh.map(Vec2::new(i as f32 * 0.01, 0.0)))
            .collect();
        let err = hausdorff(&line, &truth);
        assert!(
            err <= TOL * 1.01,
            "bend {bend}: drawn curve is {err} from the true arc"
        );
        // Not one kinked chord: the arc's sagitta is far above the tolerance.
        assert!(line.len() > 4, "bend {bend}: {} points", line.len());
        assert!(line.len() < 200, "bend {bend}: {} points is wasteful", line.len());
    }
}

#[test]
fn a_straight_bone_gives_a_straight_line() {
    let rig = leg(
        0.0,
        false,
        r#"{ "name": "s", "bones": ["thigh"], "kind": "line", "path": "M0,0 L50,0" }"#,
    );
    let frame = PreparedRig::new(&rig).deform(&deformers(&rig, [0.0, 0.0], false), TOL);
    assert_eq!(only_run(&frame.strokes()[0].centreline).len(), 2);
}

#[test]
fn a_curve_on_a_chain_across_a_bent_joint_is_within_the_tolerance_and_continuous() {
    let rig = leg(
        35.0,
        false,
        r#"{ "name": "s", "bones": ["thigh", "shin"], "kind": "line", "path": "M0,0 C30,9 70,-9 100,0" }"#,
    );
    let d = deformers(&rig, [0.6, -0.5], false);
    let frame = PreparedRig::new(&rig).deform(&d, TOL);
    let line = only_run(&frame.strokes()[0].centreline);
    let bones = rig.strokes()[0].bones();
    let chain = ChainMap::new(&d, bones, &[0.0, 50.0]);
    let bez = |t: f32| {
        let m = 1.0 - t;
        let (p0, p1, p2, p3) = (
            Vec2::ZERO,
            Vec2::new(30.0, 9.0),
            Vec2::new(70.0, -9.0),
            Vec2::new(100.0, 0.0),
        );
        p0 * m * m * m + p1 * 3.0 * m * m * t + p2 * 3.0 * m * t * t + p3 * t * t * t
    };
    let truth: Vec<Vec2> = (0..=20000).map(|i| chain.map(bez(i as f32 / 20000.0))).collect();
    let err = hausdorff(&line, &truth);
    // The curve crosses the joint at y != 0, where the two bones place it apart: the
    // connector between them is part of the drawn path but not of either bone's curve.
    let knee = d[2].pose.start;
    let gap = truth.windows(2).map(|w| w[0].distance(w[1])).fold(0.0, f32::max);
    assert!(
        err <= TOL * 1.01 + gap,
        "drawn curve is {err} from the true bent curve"
    );
    assert!(line.first().unwrap().distance(d[1].pose.start) < 1e-3);
    assert!(line.last().unwrap().distance(d[2].pose.end) < 1e-3);
    assert!(
        line.iter().any(|p| p.distance(knee) < 1.0),
        "passes near the knee"
    );
}

#[test]
fn a_centreline_on_a_chain_passes_through_the_joint() {
    let rig = leg(
        60.0,
        false,
        r#"{ "name": "s", "bones": ["thigh", "shin"], "kind": "line", "path": "M0,0 L100,0" }"#,
    );
    let d = deformers(&rig, [0.5, 0.4], false);
    let frame = PreparedRig::new(&rig).deform(&d, TOL);
    let line = only_run(&frame.strokes()[0].centreline);
    let knee = d[2].pose.start;
    let nearest = line
        .iter()
        .map(|p| p.distance(knee))
        .fold(f32::INFINITY, f32::min);
    assert!(nearest < 1e-3, "the centreline misses the knee by {nearest}");
}

#[test]
fn a_bent_limb_keeps_its_width() {
    let rig = leg(
        0.0,
        false,
        r##"{ "name": "s", "bones": ["thigh"], "kind": "limb", "path": "M0,0 L50,0", "width": [10, 10],
             "fill": "#ffffff", "ink": "#000000", "ink_width": 2 }"##,
    );
    let prepared = PreparedRig::new(&rig);
    for bend in [0.0f32, 0.9, -1.4] {
        let frame = prepared.deform(&deformers(&rig, [bend, 0.0], false), TOL);
        let s = &frame.strokes()[0];
        let centre = only_run(&s.centreline);
        for (body, half) in [(&s.body, 5.0), (&s.ink_body, 7.0)] {
            assert_eq!(body.run_count(), 1, "bend {bend}: one piece");
            for (run, closed) in body.runs() {
                assert!(closed);
                assert!(signed_area2(run) < 0.0);
                for &p in run {
                    let dist = distance_to_polyline(p, &centre);
                    assert!(
                        (dist - half).abs() <= TOL,
                        "bend {bend}: {p} is {dist} from the centreline"
                    );
                }
            }
        }
    }
}

#[test]
fn a_taper_runs_by_arc_length_and_does_not_change_with_the_bend() {
    let rig = leg(
        0.0,
        false,
        r##"{ "name": "s", "bones": ["thigh"], "kind": "limb", "path": "M0,0 L50,0", "width": [12, 4],
             "fill": "#ffffff" }"##,
    );
    let prepared = PreparedRig::new(&rig);
    for bend in [0.0f32, 1.0] {
        let d = deformers(&rig, [bend, 0.0], false);
        let frame = prepared.deform(&d, TOL);
        let s = &frame.strokes()[0];
        let (run, _) = s.body.runs().next().unwrap();
        // The first left offset sits at the start, the half-width there 6; the widest point
        // of the outline from the end joint is 2 away.
        assert!(
            (run[0].distance(d[1].pose.start) - 6.0).abs() < 1e-3,
            "bend {bend}"
        );
        let end = d[1].pose.end;
        let at_end = run.iter().map(|p| p.distance(end)).fold(f32::INFINITY, f32::min);
        assert!((at_end - 2.0).abs() < TOL, "bend {bend}: {at_end}");
    }
}

#[test]
fn a_folded_joint_cuts_the_tube_and_every_piece_winds_alike() {
    let rig = leg(
        100.0,
        false,
        r##"{ "name": "s", "bones": ["thigh", "shin"], "kind": "limb", "path": "M0,0 L100,0",
             "width": [10, 8], "fill": "#ffffff" }"##,
    );
    let frame = PreparedRig::new(&rig).deform(&deformers(&rig, [0.4, -0.3], false), TOL);
    let body = &frame.strokes()[0].body;
    assert!(body.run_count() >= 2);
    assert!(body.runs().all(|(r, c)| c && signed_area2(r) < 0.0));
}

#[test]
fn a_hyperextended_pair_is_one_smooth_arc_across_the_joint() {
    let rig = leg(
        0.0,
        true,
        r##"{ "name": "s", "bones": ["thigh", "shin"], "kind": "limb", "path": "M0,0 L100,0",
             "width": [10, 8], "fill": "#ffffff" }"##,
    );
    let d = deformers(&rig, [0.8, 0.8], true);
    assert_eq!(d[1].arc, d[2].arc, "the pair shares one arc");
    let frame = PreparedRig::new(&rig).deform(&d, TOL);
    let s = &frame.strokes()[0];
    let line = only_run(&s.centreline);
    let dirs: Vec<Vec2> = line.windows(2).map(|w| (w[1] - w[0]).normalize()).collect();
    let sharpest = dirs
        .windows(2)
        .map(|w| w[0].dot(w[1]).clamp(-1.0, 1.0).acos())
        .fold(0.0, f32::max);
    assert!(sharpest < 0.1, "a turn of {sharpest} rad along the pair's arc");
    assert_eq!(s.body.run_count(), 1, "no cut at the joint");
    // The knee is not on the combined arc's chord but bowed off it, with the arc.
    let arc = d[1].arc;
    assert!(line.iter().any(|p| p.distance(arc.point(50.0, 0.0)) < 1e-2));
}

#[test]
fn a_shape_on_a_rigid_bone_follows_its_pose() {
    let rig = Rig::from_json(
        r##"{ "format": "toonbend/1", "fps": 24,
          "bones": [ { "name": "head", "x": 5, "y": 7, "rotation": 30, "length": 20 } ],
          "strokes": [ { "name": "s", "bones": ["head"], "kind": "shape",
                         "path": "M0,0 L10,0 L10,10 Z", "fill": "#ff0000", "ink": "#000000" } ] }"##,
    )
    .unwrap();
    let pose = anim::sample(&rig, None, 0.0);
    let mut d = Vec::new();
    deformers_into(&rig, &pose, |_| None, &mut d);
    let frame = PreparedRig::new(&rig).deform(&d, TOL);
    let (run, closed) = frame.strokes()[0].centreline.runs().next().unwrap();
    assert!(closed);
    let want = [Vec2::ZERO, Vec2::new(10.0, 0.0), Vec2::new(10.0, 10.0)].map(|p| pose.bones[0].to_world(p));
    assert_eq!(run.len(), 3);
    for (got, want) in run.iter().zip(want) {
        assert!(got.distance(want) < 1e-4, "{got} vs {want}");
    }
}
