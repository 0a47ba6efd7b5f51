//! Property tests of the whole solve: a random finite rig, keyed and set at random, loads,
//! and its clip solves, samples and deforms to finite numbers, within `b_max`, with every
//! joint kept where the skeleton puts it.

use glam::Vec2;
use proptest::prelude::*;
use serde_json::{Value, json};
use toonbend::{BendTuning, ClipBends, Curve, MotionSpace, Rig, Smoothing, SolveOptions};

/// A number spread over orders of magnitude: `10^e` for `e` in `lo..hi`.
fn log_uniform(lo: f32, hi: f32) -> impl Strategy<Value = f32> {
    (lo..hi).prop_map(|e| 10f32.powf(e))
}

#[derive(Debug, Clone)]
struct BoneSpec {
    parent: usize,
    length: f32,
    x: f32,
    rotation: f32,
    bends: bool,
    front: bool,
    bias: bool,
    hinge: Option<f32>,
    b_max_deg: f32,
    keys: Vec<(f32, f32)>,
}

fn bone() -> impl Strategy<Value = BoneSpec> {
    (
        (
            any::<prop::sample::Index>(),
            log_uniform(-3.0, 4.0),
            -100.0f32..100.0,
            -180.0f32..180.0,
        ),
        (any::<bool>(), any::<bool>(), any::<bool>()),
        (prop::option::of(90.0f32..=180.0), 0.0f32..=180.0),
        prop::collection::vec((0.0f32..1.0, -720.0f32..720.0), 0..5),
    )
        .prop_map(
            |((parent, length, x, rotation), (bends, front, bias), (hinge, b_max_deg), keys)| BoneSpec {
                parent: parent.index(usize::MAX),
                length,
                x,
                rotation,
                bends,
                front,
                bias,
                hinge,
                b_max_deg,
                keys,
            },
        )
}

#[derive(Debug, Clone)]
struct RigSpec {
    bones: Vec<BoneSpec>,
    fps: f32,
    frames: u32,
    looping: bool,
    v_max: f32,
    smoothing: &'static str,
    space: &'static str,
    root_travel: f32,
}

fn rig_spec() -> impl Strategy<Value = RigSpec> {
    (
        prop::collection::vec(bone(), 1..7),
        1.0f32..240.0,
        1u32..60,
        any::<bool>(),
        log_uniform(-3.0, 6.0),
        prop::sample::select(vec!["none", "paper", "gaussian", "spring"]),
        prop::sample::select(vec!["world", "root"]),
        -1000.0f32..1000.0,
    )
        .prop_map(
            |(bones, fps, frames, looping, v_max, smoothing, space, root_travel)| RigSpec {
                bones,
                fps,
                frames,
                looping,
                v_max,
                smoothing,
                space,
                root_travel,
            },
        )
}

/// The spec as a `toonbend/1` file: bone 0 is the root, each other bone's parent is an earlier
/// bone, and a hinge limit only where the parent bends.
fn to_json(spec: &RigSpec) -> Value {
    let mut bendable = Vec::new();
    let mut bones = Vec::new();
    let mut timelines = serde_json::Map::new();
    for (i, b) in spec.bones.iter().enumerate() {
        let mut bone = json!({
            "name": format!("b{i}"),
            "length": b.length,
            "x": b.x,
            "rotation": b.rotation,
        });
        let parent = (i > 0).then(|| b.parent % i);
        if let Some(p) = parent {
            bone["parent"] = json!(format!("b{p}"));
        }
        if b.bends && i > 0 {
            let mut bend = json!({
                "front": if b.front { 1 } else { -1 },
                "child_bias": if b.bias { 1 } else { -1 },
                "b_max_deg": b.b_max_deg,
            });
            if let (Some(h), Some(p)) = (b.hinge, parent)
                && bendable.contains(&p)
            {
                bend["hinge_limit_deg"] = json!(h);
            }
            bone["bend"] = bend;
            bendable.push(i);
        }
        bones.push(bone);
        // Keys at increasing frames within the clip, some repeating (no motion).
        let mut keys: Vec<(f32, f32)> = b.keys.clone();
        keys.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut rotate = Vec::new();
        let mut last = -1.0f32;
        for (t, v) in keys {
            let frame = (t * spec.frames as f32).floor();
            if frame > last {
                rotate.push(json!({ "frame": frame, "value": v }));
                last = frame;
            }
        }
        let mut t = json!({ "rotate": rotate });
        if i == 0 {
            t["translate"] = json!([
                { "frame": 0, "value": [0, 0] },
                { "frame": spec.frames, "value": [spec.root_travel, 0] }
            ]);
        }
        timelines.insert(format!("b{i}"), t);
    }
    json!({
        "format": "toonbend/1",
        "fps": spec.fps,
        "bend": { "v_max": spec.v_max, "smoothing": spec.smoothing, "motion_space": spec.space },
        "bones": bones,
        "clips": { "c": { "frames": spec.frames, "loop": spec.looping, "timelines": timelines } },
    })
}

fn options() -> impl Strategy<Value = SolveOptions> {
    (
        any::<bool>(),
        prop::option::of(prop::sample::select(vec![
            Smoothing::None,
            Smoothing::Paper,
            Smoothing::GAUSSIAN,
            Smoothing::SPRING,
        ])),
        prop::option::of(prop::sample::select(vec![
            Curve::Paper,
            Curve::Sin2,
            Curve::Smoothstep,
        ])),
        prop::option::of(prop::sample::select(vec![MotionSpace::World, MotionSpace::Root])),
        prop::option::of(0.0f32..=std::f32::consts::PI),
        prop::option::of(log_uniform(-3.0, 6.0)),
    )
        .prop_map(
            |(causal, smoothing, curve, motion_space, b_max, v_max)| SolveOptions {
                tuning: BendTuning {
                    b_max,
                    v_max,
                    curve,
                    motion_space,
                    ..BendTuning::default()
                },
                smoothing,
                causal,
                ..SolveOptions::default()
            },
        )
}

fn near(a: Vec2, b: Vec2, scale: f32) -> bool {
    a.distance(b) <= 1e-3 * scale.max(1.0)
}

proptest! {
    #[test]
    fn finite_rig_in_finite_bends_out(spec in rig_spec(), options in options()) {
        let text = to_json(&spec).to_string();
        let rig = Rig::from_json(&text).map_err(|e| TestCaseError::fail(format!("{e}\n{text}")))?;
        let clip = rig.clip_id("c").unwrap();
        let bends = ClipBends::solve(&rig, clip, &options);
        prop_assert_eq!(bends.frames(), spec.frames as usize);
        let mut deform = Vec::new();
        for t in 0..bends.frames() {
            for &b in bends.bones() {
                let cell = bends.get(t, b).unwrap();
                let s = &cell.solution;
                for v in [cell.bend, s.speed, s.theta, s.gamma, s.skew, s.raw, s.factor, s.bend] {
                    prop_assert!(v.is_finite(), "frame {t} bone {}: {cell:?}", b.index());
                }
                prop_assert!(s.raw.abs() <= 1.0 && (0.0..=1.0).contains(&s.factor), "{cell:?}");
                // No overrides: the drawn bend is within b_max after any smoothing: the bone's,
                // or its hinged child's (a hyperextended pair bends with the child's settings).
                let own = |id: toonbend::BoneId| rig.bone(id).bend().map_or(0.0, |s| s.b_max);
                let hinged = rig.bone(b).children().iter().filter(|&&c| {
                    rig.bone(c).bend().is_some_and(|s| s.hinge_limit.is_some())
                });
                let b_max = options
                    .tuning
                    .b_max
                    .unwrap_or_else(|| hinged.fold(own(b), |m, &c| m.max(own(c))));
                prop_assert!(cell.bend.abs() <= b_max + 1e-5, "{} > {b_max}", cell.bend);
            }
            let pose = toonbend::sample(&rig, Some(clip), t as f32);
            bends.deformers_into(&rig, &pose, t, &mut deform);
            for (i, d) in deform.iter().enumerate() {
                let p = pose.bones[i];
                prop_assert!(p.start.is_finite() && p.end.is_finite());
                let length = rig.bones()[i].length();
                let scale = length + p.start.length() + p.end.length();
                for local in [Vec2::ZERO, Vec2::new(length * 0.5, length * 0.2), Vec2::new(length, 0.0)] {
                    let f = d.map_frame(local);
                    prop_assert!(f.point.is_finite() && f.tangent.is_finite() && f.normal.is_finite());
                }
                // A bone on its own arc keeps its joints.
                let own_arc = rig.bone_ids().nth(i).and_then(|id| bends.get(t, id)).is_none_or(|c| !c.hyperextended)
                    && !rig.bones()[i].children().iter().any(|&c| bends.get(t, c).is_some_and(|c| c.hyperextended));
                if own_arc {
                    prop_assert!(near(d.map(Vec2::ZERO), p.start, scale), "bone {i}: {} vs {}", d.map(Vec2::ZERO), p.start);
                    prop_assert!(near(d.map(Vec2::new(length, 0.0)), p.end, scale), "bone {i}: {} vs {}", d.map(Vec2::new(length, 0.0)), p.end);
                }
            }
        }
    }
}
