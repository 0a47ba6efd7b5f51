//! The real-time bender against the whole-clip solve, and its smoothing and inputs.

use glam::Vec2;
use toonbend::solve::BoneFrame;
use toonbend::{
    BendTuning, ClipBends, MotionSpace, Pose, RealtimeBender, RealtimeOptions, Rig, Smoothing, SolveOptions,
    sample,
};

use crate::support::root;

fn legs() -> Rig {
    let text = std::fs::read_to_string(root().join("tests/data/rigs/legs.json")).unwrap();
    Rig::from_json(&text).unwrap()
}

/// The poses of a clip's frames `0..frames`, as a game would sample them at `1 / fps`.
fn clip_poses(rig: &Rig, clip: &str) -> Vec<Pose> {
    let id = rig.clip_id(clip).unwrap();
    (0..rig.clip(id).frames())
        .map(|t| sample(rig, Some(id), t as f32))
        .collect()
}

fn solve_clip(rig: &Rig, clip: &str, smoothing: Smoothing, space: MotionSpace) -> ClipBends {
    let options = SolveOptions {
        causal: true,
        smoothing: Some(smoothing),
        tuning: BendTuning {
            motion_space: Some(space),
            ..BendTuning::default()
        },
        ..SolveOptions::default()
    };
    ClipBends::solve(rig, rig.clip_id(clip).unwrap(), &options)
}

fn realtime(smoothing: Smoothing, space: MotionSpace) -> RealtimeOptions {
    RealtimeOptions {
        smoothing,
        tuning: BendTuning {
            motion_space: Some(space),
            ..BendTuning::default()
        },
        ..RealtimeOptions::default()
    }
}

fn assert_same(frame: usize, got: &BoneFrame, want: &BoneFrame, what: &str) {
    assert!(
        (got.bend - want.bend).abs() < 1e-5,
        "{what}, frame {frame}: bend {} vs {}",
        got.bend,
        want.bend
    );
    assert_eq!(got.hyperextended, want.hyperextended, "{what}, frame {frame}");
    assert_eq!(got.solution.kind, want.solution.kind, "{what}, frame {frame}");
    assert!((got.solution.speed - want.solution.speed).abs() < 1e-3 * want.solution.speed.max(1.0));
}

#[test]
fn causal_ticks_at_a_constant_step_are_the_causal_clip_solve() {
    let rig = legs();
    for clip in ["walk", "kick"] {
        for space in [MotionSpace::World, MotionSpace::Root] {
            let want = solve_clip(&rig, clip, Smoothing::None, space);
            let mut bender = RealtimeBender::new(&rig, realtime(Smoothing::None, space));
            assert_eq!(bender.bones(), want.bones());
            let mut hyper = [0usize; 2];
            for (t, pose) in clip_poses(&rig, clip).iter().enumerate() {
                let got = bender.update(pose, 1.0 / rig.fps()).to_vec();
                if t == 0 {
                    assert!(got.iter().all(|c| c.bend == 0.0), "the first tick has no motion");
                    continue;
                }
                for (k, &b) in want.bones().iter().enumerate() {
                    let w = want.get(t, b).unwrap();
                    assert_same(t, &got[k], w, &format!("{clip} {space:?} {}", rig.bone(b).name()));
                    hyper[usize::from(w.hyperextended)] += 1;
                }
            }
            if clip == "walk" {
                // The pair logic is exercised both ways.
                assert!(hyper[0] > 0 && hyper[1] > 0, "{hyper:?}");
            }
        }
    }
}

#[test]
fn joints_from_an_engine_give_the_same_bends_as_poses() {
    let rig = legs();
    let options = realtime(Smoothing::None, MotionSpace::World);
    let (mut from_pose, mut from_joints) = (
        RealtimeBender::new(&rig, options),
        RealtimeBender::new(&rig, options),
    );
    let mut joints: Vec<[Vec2; 2]> = Vec::new();
    let mut bent = 0;
    for pose in clip_poses(&rig, "walk") {
        joints.clear();
        joints.extend(pose.bones.iter().map(|b| [b.start, b.end]));
        let a = from_pose.update(&pose, 1.0 / 30.0).to_vec();
        let b = from_joints.update_joints(&joints, 1.0 / 30.0);
        for (x, y) in a.iter().zip(b) {
            assert!((x.bend - y.bend).abs() < 1e-5, "{} vs {}", x.bend, y.bend);
            bent += usize::from(x.bend.abs() > 1e-3);
        }
        // The pose read off the joints carries the same angle and stretch.
        for (p, q) in pose.bones.iter().zip(&from_joints.pose().bones) {
            assert!((p.axis() - q.axis()).length() < 1e-5 && (p.stretch - q.stretch).abs() < 1e-5);
        }
    }
    assert!(bent > 20, "the walk bends: {bent}");
}

#[test]
fn the_speed_follows_the_real_time_step() {
    // The same two poses a longer time apart: the same direction, a lower speed.
    let rig = legs();
    let poses = clip_poses(&rig, "walk");
    let options = realtime(Smoothing::None, MotionSpace::World);
    let solve = |dt: f32| {
        let mut bender = RealtimeBender::new(&rig, options);
        bender.update(&poses[3], 0.01);
        bender.update(&poses[4], dt).to_vec()
    };
    let (fast, slow) = (solve(1.0 / 60.0), solve(1.0 / 15.0));
    for (f, s) in fast.iter().zip(&slow) {
        assert!((f.solution.speed - 4.0 * s.solution.speed).abs() < 1e-2 * f.solution.speed.max(1.0));
        assert!((f.solution.theta - s.solution.theta).abs() < 1e-5);
        assert!(s.bend.abs() <= f.bend.abs() + 1e-6);
    }
    assert!(
        fast.iter()
            .zip(&slow)
            .any(|(f, s)| f.bend.abs() > s.bend.abs() + 1e-3)
    );
}

#[test]
fn a_tick_without_time_measures_no_motion() {
    let rig = legs();
    let poses = clip_poses(&rig, "walk");
    let mut bender = RealtimeBender::new(&rig, realtime(Smoothing::None, MotionSpace::World));
    bender.update(&poses[2], 1.0 / 24.0);
    for dt in [0.0, -1.0, f32::NAN] {
        assert!(bender.update(&poses[3], dt).iter().all(|c| c.bend == 0.0));
    }
    assert!(
        bender
            .update(&poses[4], 1.0 / 24.0)
            .iter()
            .any(|c| c.bend.abs() > 1e-3)
    );
    bender.reset();
    assert!(
        bender.update(&poses[9], 1.0 / 24.0).iter().all(|c| c.bend == 0.0),
        "a reset forgets the last pose"
    );
}

#[test]
fn the_spring_at_a_constant_step_is_the_clip_spring() {
    // A clip that does not loop: the clip's spring starts at rest on frame 0, as the bender's.
    let rig = legs();
    let spring = Smoothing::Spring { half_life: 0.05 };
    let want = solve_clip(&rig, "kick", spring, MotionSpace::World);
    let mut bender = RealtimeBender::new(
        &rig,
        realtime(Smoothing::Spring { half_life: 0.05 }, MotionSpace::World),
    );
    for (t, pose) in clip_poses(&rig, "kick").iter().enumerate() {
        let got = bender.update(pose, 1.0 / rig.fps()).to_vec();
        for (k, &b) in want.bones().iter().enumerate() {
            assert!((got[k].bend - want.bend(t, b)).abs() < 1e-5, "frame {t}");
        }
    }
}

#[test]
fn the_spring_smooths_the_raw_bends() {
    let rig = legs();
    let poses = clip_poses(&rig, "walk");
    let run = |smoothing| {
        let mut bender = RealtimeBender::new(&rig, realtime(smoothing, MotionSpace::World));
        let thigh = rig.bone_id("thigh").unwrap();
        let mut series = Vec::new();
        for pose in poses.iter().cycle().take(3 * poses.len()) {
            bender.update(pose, 1.0 / 24.0);
            series.push(bender.bend(thigh));
        }
        toonbend::BendStats::of(&series[poses.len()..], false, 24.0)
    };
    let raw = run(Smoothing::None);
    let spring = run(Smoothing::Spring { half_life: 0.06 });
    assert!(spring.max_jump < raw.max_jump, "{spring:?} vs {raw:?}");
    // Flips an eye catches (both sides 2 degrees or more) and pops; the spring may leave
    // more flips between bends of a degree or so, as it lingers near zero.
    assert!(spring.visible_flips < raw.visible_flips, "{spring:?} vs {raw:?}");
    assert!(spring.pops < raw.pops, "{spring:?} vs {raw:?}");
}

#[test]
fn the_paper_rule_one_tick_late_is_the_clip_paper_rule() {
    let rig = legs();
    for clip in ["walk", "kick"] {
        let want = solve_clip(&rig, clip, Smoothing::Paper, MotionSpace::World);
        let mut bender = RealtimeBender::new(&rig, realtime(Smoothing::Paper, MotionSpace::World));
        assert_eq!(bender.latency(), 1);
        let poses = clip_poses(&rig, clip);
        let frames = poses.len();
        for (t, pose) in poses.iter().enumerate() {
            let got = bender.update(pose, 1.0 / rig.fps()).to_vec();
            if t == 0 {
                assert_eq!(bender.pose(), pose);
                continue;
            }
            // The output is frame t - 1's, with the pose of frame t - 1.
            assert_eq!(bender.pose(), &poses[t - 1]);
            // Frame 0 of the clip solve measures motion from frame -1, which the bender never saw;
            // the last frame of a looping clip pairs with frame 0 of the next cycle.
            if t - 1 == 0 && rig.clip(rig.clip_id(clip).unwrap()).looping() {
                continue;
            }
            for (k, &b) in want.bones().iter().enumerate() {
                assert_same(t - 1, &got[k], want.get(t - 1, b).unwrap(), clip);
            }
        }
        assert!(frames > 10);
    }
}

#[test]
fn deformers_bend_the_art_and_keep_the_joints() {
    let rig = legs();
    let mut bender = RealtimeBender::new(&rig, realtime(Smoothing::None, MotionSpace::World));
    assert!(bender.deformers(&rig).is_empty(), "nothing before the first tick");
    let thigh = rig.bone_id("thigh").unwrap();
    let mut bowed = 0;
    for pose in clip_poses(&rig, "walk") {
        bender.update(&pose, 1.0 / 24.0);
        let bend = bender.bend(thigh);
        let hyper = bender.get(thigh).unwrap().hyperextended;
        let d = bender.deformers(&rig)[thigh.index()];
        let p = pose.bone(thigh);
        if !hyper {
            // The arc runs through both joints.
            assert!((d.map(Vec2::ZERO) - p.start).length() < 1e-3);
            assert!((d.map(Vec2::new(45.0, 0.0)) - p.end).length() < 1e-3);
        }
        if !hyper {
            // Its middle sits off the chord by the arc's sagitta, toward the front when convex.
            let off = (d.map(Vec2::new(22.5, 0.0)) - (p.start + p.end) * 0.5).dot(d.arc.normal());
            assert!(
                (off - 22.5 * (bend / 4.0).tan()).abs() < 1e-3,
                "{off} for bend {bend}"
            );
            bowed += usize::from(off.abs() > 0.5);
        }
    }
    assert!(bowed > 3);
}

#[test]
fn the_gaussian_looks_ahead_and_is_refused() {
    let rig = legs();
    let err = RealtimeBender::try_new(&rig, realtime(Smoothing::GAUSSIAN, MotionSpace::World))
        .expect_err("a Gaussian window needs the frames ahead");
    assert_eq!(err.smoothing, Smoothing::GAUSSIAN);
    assert!(err.to_string().contains("cannot run tick by tick"), "{err}");
    for smoothing in [Smoothing::None, Smoothing::Paper, Smoothing::SPRING] {
        let bender = RealtimeBender::try_new(&rig, realtime(smoothing, MotionSpace::World)).unwrap();
        assert_eq!(
            bender.latency(),
            u32::from(smoothing == Smoothing::Paper),
            "{smoothing}"
        );
    }
}

#[test]
#[should_panic(expected = "gaussian:3 smoothing looks at frames ahead")]
fn new_panics_on_a_smoothing_that_looks_ahead() {
    let _ = RealtimeBender::new(
        &legs(),
        realtime(Smoothing::Gaussian { sigma: 3.0 }, MotionSpace::World),
    );
}

#[test]
fn the_hyperextension_blend_in_real_time_is_the_causal_clip_blend() {
    let text = std::fs::read_to_string(root().join("examples/walk_cycle/walker.json")).unwrap();
    let rig = Rig::from_json(&text).unwrap();
    let tuning = BendTuning {
        hyper_blend: Some(12f32.to_radians()),
        ..BendTuning::default()
    };
    let options = SolveOptions {
        causal: true,
        smoothing: Some(Smoothing::None),
        tuning,
        ..SolveOptions::default()
    };
    let want = ClipBends::solve(&rig, rig.clip_id("walk").unwrap(), &options);
    let mut bender = RealtimeBender::new(
        &rig,
        RealtimeOptions {
            smoothing: Smoothing::None,
            tuning,
            ..RealtimeOptions::default()
        },
    );
    let mut blended = 0;
    for (t, pose) in clip_poses(&rig, "walk").iter().enumerate() {
        let got = bender.update(pose, 1.0 / rig.fps()).to_vec();
        if t == 0 {
            continue;
        }
        for (k, &b) in want.bones().iter().enumerate() {
            let w = want.get(t, b).unwrap();
            assert_same(t, &got[k], w, rig.bone(b).name());
            match (got[k].pair_blend, w.pair_blend) {
                (None, None) => {}
                (Some(g), Some(w)) => {
                    assert!((g.weight - w.weight).abs() < 1e-5, "frame {t}: {g:?} vs {w:?}");
                    assert!((g.bend - w.bend).abs() < 1e-5, "frame {t}: {g:?} vs {w:?}");
                    blended += 1;
                }
                (g, w) => panic!("frame {t}, {}: {g:?} vs {w:?}", rig.bone(b).name()),
            }
        }
    }
    assert!(blended > 0, "some ticks of the walk come near a knee's limit");
}
