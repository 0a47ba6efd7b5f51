//! The hose walker as a whole: the hose adds no pops to its drawn arms (nor the motion bends
//! on top of it), with its hoses off it draws as the walker, the real-time bender draws the
//! clip's hoses, and the command line's hose flags.

use glam::Vec2;

use toonbend::solve::{FlopMode, HoseOptions};
use toonbend::{BendTuning, ClipBends, Rig, SolveOptions, sample};

use crate::hose::hose_walker;
use crate::support::root;

/// Each arm's drawn turn on every frame of `clip`: the angle from the limb's drawn tangent
/// at the shoulder to the one at the wrist, the bend a viewer reads off the whole arm.
fn drawn_turns(rig: &Rig, clip: &str, options: &SolveOptions) -> Vec<Vec<f32>> {
    let id = rig.clip_id(clip).unwrap();
    let bends = ClipBends::solve(rig, id, options);
    let arms: Vec<_> = ["l", "r"]
        .iter()
        .map(|s| {
            let (u, l) = (
                rig.bone_id(&format!("upper_arm_{s}")).unwrap(),
                rig.bone_id(&format!("forearm_{s}")).unwrap(),
            );
            (u, l, rig.bone(l).length())
        })
        .collect();
    let mut series = vec![Vec::new(); arms.len()];
    for t in 0..bends.frames() {
        let pose = sample(rig, Some(id), t as f32);
        let out = bends.deformers(rig, &pose, t);
        for (k, &(u, l, l2)) in arms.iter().enumerate() {
            let start = out[u.index()].direction(Vec2::ZERO);
            let end = out[l.index()].direction(Vec2::new(l2, 0.0));
            // Unwrapped: a hose curling past half a turn goes on past 180 degrees.
            let turn = start.angle_to(end);
            let turn = series[k].last().map_or(turn, |&prev: &f32| {
                let d = turn - prev;
                prev + (d + std::f32::consts::PI).rem_euclid(std::f32::consts::TAU) - std::f32::consts::PI
            });
            series[k].push(turn);
        }
    }
    series
}

/// The default options with every hose of the rig switched off (`--no-hose`).
fn hoses_off() -> SolveOptions {
    SolveOptions {
        hose: HoseOptions {
            off: true,
            ..HoseOptions::RIGS
        },
        ..SolveOptions::default()
    }
}

#[test]
fn the_hose_adds_no_pops_to_the_drawn_arms() {
    let rig = hose_walker();
    let off = hoses_off();
    for clip in ["walk", "run", "throw"] {
        let looping = rig.clip(rig.clip_id(clip).unwrap()).looping();
        let count = |o: &SolveOptions| -> Vec<usize> {
            drawn_turns(&rig, clip, o)
                .iter()
                .map(|s| toonbend::pops::count_pops(s, looping, rig.fps()))
                .collect()
        };
        let (paper, hose) = (count(&off), count(&SolveOptions::default()));
        let unbent = |o: &SolveOptions| SolveOptions {
            tuning: BendTuning {
                b_max: Some(0.0),
                ..BendTuning::default()
            },
            ..*o
        };
        let (skeleton, pure) = (count(&unbent(&off)), count(&unbent(&SolveOptions::default())));
        println!("{clip}: unbent {skeleton:?} as bones, {pure:?} as hoses");
        println!("{clip}: drawn-arm pops (left, right) {paper:?} as arcs, {hose:?} as hoses");
        // The motion bends add none on top of the hose.
        for (h, p) in hose.iter().zip(&pure) {
            assert!(
                h <= p,
                "{clip}: the motion bends pop the hose {h} times, {p} without them"
            );
        }
        // Where the skeleton's keys are not faster than the pop rule, the hose pops nowhere.
        // (The throw's release unfolds the elbow 28 degrees a frame; the hose's ends turn
        // about 1.65 times the elbow's angle, past the rule's 30: see the README.)
        if clip != "throw" {
            assert_eq!((paper.clone(), hose.clone()), (vec![0, 0], vec![0, 0]), "{clip}");
        }
        assert!(
            skeleton.iter().all(|&n| n == 0),
            "{clip}: the keys themselves do not pop"
        );
    }
}

#[test]
fn the_hose_walker_without_its_hoses_is_the_walker() {
    let walker =
        Rig::from_json(&std::fs::read_to_string(root().join("examples/walk_cycle/walker.json")).unwrap())
            .unwrap();
    let hosed = hose_walker();
    let off = hoses_off();
    for clip in ["walk", "run", "throw"] {
        let (a, b) = (walker.clip_id(clip).unwrap(), hosed.clip_id(clip).unwrap());
        let (ba, bb) = (
            ClipBends::solve(&walker, a, &SolveOptions::default()),
            ClipBends::solve(&hosed, b, &off),
        );
        assert!(bb.hoses().is_empty());
        for t in 0..ba.frames() {
            let pose = sample(&walker, Some(a), t as f32);
            assert_eq!(pose, sample(&hosed, Some(b), t as f32));
            assert_eq!(
                ba.deformers(&walker, &pose, t),
                bb.deformers(&hosed, &pose, t),
                "{clip} {t}"
            );
        }
    }
}

#[test]
fn the_real_time_bender_draws_the_clips_hose() {
    // Unbent (`b_max 0`), the hose is the pose's alone: the game's and the clip's agree.
    let rig = hose_walker();
    let run = rig.clip_id("run").unwrap();
    let tuning = BendTuning {
        b_max: Some(0.0),
        ..BendTuning::default()
    };
    let hose = HoseOptions {
        flop: Some(FlopMode::Hinge),
        ..HoseOptions::RIGS
    };
    let clip = ClipBends::solve(
        &rig,
        run,
        &SolveOptions {
            tuning,
            hose,
            ..SolveOptions::default()
        },
    );
    let mut bender = toonbend::RealtimeBender::new(
        &rig,
        toonbend::RealtimeOptions {
            smoothing: toonbend::Smoothing::None,
            tuning,
            hose,
            ..toonbend::RealtimeOptions::default()
        },
    );
    for t in 0..clip.frames() {
        let pose = sample(&rig, Some(run), t as f32);
        bender.update(&pose, 1.0 / rig.fps());
        let game = bender.deformers(&rig).to_vec();
        let want = clip.deformers(&rig, &pose, t);
        for h in clip.hoses() {
            for b in [h.upper, h.lower] {
                let p = Vec2::new(0.6 * rig.bone(b).length(), 3.0);
                assert!(game[b.index()].hose.is_some());
                assert!(
                    game[b.index()].map(p).distance(want[b.index()].map(p)) < 1e-4,
                    "frame {t}"
                );
            }
        }
    }
}

#[cfg(feature = "cli")]
mod cli {
    use crate::support::{scratch, toonbend};

    #[test]
    fn sweep_sets_roundnesses_and_lengths_side_by_side() {
        let dir = scratch("hose_sweep");
        for (flag, values) in [("--roundness", "0,0.5,1"), ("--hose-length", "40,auto")] {
            let png = dir.join(format!("{}.png", &flag[2..]));
            let shown = png.display().to_string();
            let out = toonbend(&[
                "sweep",
                "builtin:walker",
                "--clip",
                "run",
                "--frame",
                "4",
                flag,
                values,
                "-o",
                &shown,
                "--force",
            ]);
            assert_eq!(
                out.status.code(),
                Some(0),
                "{}",
                String::from_utf8_lossy(&out.stderr)
            );
            let img = image::open(&png).unwrap();
            assert!(img.width() > 0);
        }
    }

    #[test]
    fn bad_hose_flags_are_usage_errors_that_say_what_was_expected() {
        for (args, expected) in [
            (
                &["--hose", "--roundness", "1.5"][..],
                "--roundness: expected a number from 0 to 1",
            ),
            (
                &["--hose", "--hose-length", "-3"][..],
                "--hose-length: expected a length above 0",
            ),
            (
                &["--hose", "--realism", "nan"][..],
                "--realism: expected a number from 0 to 1",
            ),
            (
                &["--hose", "--flop-frames", "0"][..],
                "--flop-frames: expected frames from 1 to 1000",
            ),
        ] {
            let mut all = vec!["inspect", "builtin:walker", "--summary"];
            all.extend_from_slice(args);
            let out = toonbend(&all);
            let err = String::from_utf8_lossy(&out.stderr);
            assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
            assert!(err.contains(expected), "{args:?}: {err}");
        }
        let out = toonbend(&[
            "inspect",
            "builtin:walker",
            "--summary",
            "--hose",
            "--flop",
            "auto",
        ]);
        assert_eq!(out.status.code(), Some(0));
    }
}
