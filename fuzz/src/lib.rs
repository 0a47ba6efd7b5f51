//! What every fuzz target does with a rig once it loads: solve every clip, sample and deform
//! its poses, and check that everything that comes out is finite.

use glam::Vec2;
use toonbend::bend::MAX_BEND;
use toonbend::{BendTuning, ClipBends, Limits, Rig, Smoothing, SolveOptions};

pub mod extreme;

pub use glam;

/// Limits small enough that one run takes milliseconds; a file may not raise them.
pub fn limits() -> Limits {
    Limits {
        max_file_bytes: 1 << 20,
        max_bones: 64,
        max_strokes: 64,
        max_clips: 8,
        max_keys: 4096,
        max_frames: 2000,
        max_bone_frames: 20_000,
        max_path_segments: 256,
        file_may_raise: false,
        ..Limits::default()
    }
}

/// The solve settings each clip is run with: the rig's own, and the other choices of each
/// setting at once (causal, every smoothing, every curve).
pub fn option_sets() -> [SolveOptions; 4] {
    [
        SolveOptions::default(),
        SolveOptions {
            causal: true,
            smoothing: Some(Smoothing::SPRING),
            tuning: BendTuning {
                curve: Some(toonbend::Curve::Sin2),
                motion_space: Some(toonbend::MotionSpace::Root),
                ..BendTuning::default()
            },
            ..SolveOptions::default()
        },
        SolveOptions {
            smoothing: Some(Smoothing::GAUSSIAN),
            tuning: BendTuning {
                curve: Some(toonbend::Curve::Smoothstep),
                b_max: Some(std::f32::consts::PI),
                v_max: Some(1e-3),
                ..BendTuning::default()
            },
            ..SolveOptions::default()
        },
        SolveOptions {
            smoothing: Some(Smoothing::None),
            straight: true,
            ..SolveOptions::default()
        },
    ]
}

fn finite(v: Vec2) -> bool {
    v.is_finite()
}

/// Solves, samples and deforms every clip of `rig`; panics on anything not finite.
pub fn exercise(rig: &Rig) {
    for c in rig.clips() {
        let Some(clip) = rig.clip_id(c.name()) else {
            panic!("clip {} cannot be found by its name", c.name());
        };
        for options in option_sets() {
            let bends = ClipBends::solve(rig, clip, &options);
            assert_eq!(bends.frames(), rig.clip(clip).frames() as usize);
            check_bends(rig, &bends);
            let mut pose = toonbend::Pose::default();
            let mut deform = Vec::new();
            // Every frame of a short clip, a spread of a long one.
            let step = (bends.frames() / 64).max(1);
            for t in (0..bends.frames()).step_by(step) {
                toonbend::sample_into(rig, Some(clip), t as f32, &mut pose);
                for (i, b) in pose.bones.iter().enumerate() {
                    assert!(
                        finite(b.start) && finite(b.end) && b.angle.is_finite(),
                        "bone {i} frame {t}: {b:?}"
                    );
                }
                bends.deformers_into(rig, &pose, t, &mut deform);
                for (i, d) in deform.iter().enumerate() {
                    let length = rig.bones()[i].length();
                    for local in [
                        Vec2::ZERO,
                        Vec2::new(length * 0.5, length),
                        Vec2::new(length, -3.0),
                        Vec2::new(-1e6, 1e6),
                    ] {
                        let f = d.map_frame(local);
                        assert!(
                            finite(f.point) && finite(f.tangent) && finite(f.normal),
                            "bone {i} frame {t} local {local}: {f:?} from {d:?}"
                        );
                    }
                }
                // Render: when the renderer lands, draw this frame small (64 x 64) here.
            }
        }
        // Sampling is defined at any time, fractional, negative or not a number.
        for t in [-1e9, -0.5, 0.25, 1e9, f32::NAN, f32::INFINITY] {
            let pose = toonbend::sample(rig, Some(clip), t);
            for b in &pose.bones {
                assert!(finite(b.start) && finite(b.end), "frame {t}: {b:?}");
            }
        }
    }
}

fn check_bends(rig: &Rig, bends: &ClipBends) {
    for &b in bends.bones() {
        for t in 0..bends.frames() {
            let Some(cell) = bends.get(t, b) else {
                panic!("bendable bone {} has no frame {t}", rig.bone(b).name());
            };
            let s = &cell.solution;
            for (what, v) in [
                ("bend", cell.bend),
                ("speed", s.speed),
                ("theta", s.theta),
                ("gamma", s.gamma),
                ("skew", s.skew),
                ("raw", s.raw),
                ("factor", s.factor),
                ("solution bend", s.bend),
            ] {
                assert!(
                    v.is_finite(),
                    "{what} of {} on frame {t}: {cell:?}",
                    rig.bone(b).name()
                );
            }
            assert!(cell.bend.abs() <= MAX_BEND, "{cell:?}");
        }
        let stats = toonbend::BendStats::of(&bends.series(b), true, rig.fps());
        assert!(stats.mean_abs.is_finite() && stats.max_jump.is_finite());
    }
}
