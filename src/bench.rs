//! Benchmark support: the render pipeline timed stage by stage, the bend solve timed alone,
//! and rigs of any number of limbs made up for measuring how the cost grows.
//!
//! What `toonbend bench` and the Criterion benches (`benches/`) share. Timings here are
//! measurements of this machine, never checked by a test.

use std::time::{Duration, Instant};

use crate::anim::{self, Pose};
use crate::bend::{self, BoneMotion};
use crate::encode::{EncodeError, PngFrameWorker};
use crate::realtime::{RealtimeBender, RealtimeOptions};
use crate::render::{ClipRenderer, RenderError};
use crate::rig2d::{ClipId, Rig};
use crate::smoothing::Smoothing;
use crate::solve::{self, BoneFrame, ClipBends, FrameSolver, SolveOptions};

/// The stages of one frame, in the order they run.
pub const STAGES: [&str; 5] = ["sample", "bend", "deform", "raster", "encode"];

/// How long each stage of one frame took, in the order of [`STAGES`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StageTimes(pub [Duration; 5]);

impl StageTimes {
    /// The whole frame.
    #[must_use]
    pub fn total(&self) -> Duration {
        self.0.iter().sum()
    }
}

/// Why a timed frame failed: it did not render, or did not encode.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TimedFrameError {
    /// A stage of the renderer failed.
    #[error(transparent)]
    Render(#[from] RenderError),
    /// The PNG encoder failed.
    #[error(transparent)]
    Encode(#[from] EncodeError),
}

/// Renders `frame` with `worker` and encodes it into [`PngFrameWorker::png`] at the worker's
/// compression, timing each stage.
///
/// # Errors
/// As [`ClipRenderer::render_with`] and [`PngFrameWorker::encode`].
pub fn timed_frame(
    worker: &mut PngFrameWorker,
    renderer: &ClipRenderer<'_>,
    frame: usize,
) -> Result<StageTimes, TimedFrameError> {
    let mut times = StageTimes::default();
    let mut clock = Instant::now();
    let mut lap = |i: usize| {
        let now = Instant::now();
        times.0[i] = now - clock;
        clock = now;
    };
    let w = &mut worker.frame;
    renderer.sample_into(frame, &mut w.scratch)?;
    lap(0);
    renderer.bend_into(&mut w.scratch);
    lap(1);
    renderer.deform_into(&mut w.scratch);
    lap(2);
    renderer.paint(&w.scratch, &mut w.pixmap.as_mut())?;
    lap(3);
    worker.encode()?;
    lap(4);
    Ok(times)
}

/// The median of `values` (the mean of the middle two for an even count); 0 when empty.
#[must_use]
pub fn median(values: &mut [f64]) -> f64 {
    if values.is_empty() {
        return 0.0;
    }
    values.sort_by(f64::total_cmp);
    let n = values.len();
    if n % 2 == 1 {
        values[n / 2]
    } else {
        0.5 * (values[n / 2 - 1] + values[n / 2])
    }
}

/// The bend solve, timed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BendTiming {
    /// Bendable bones of the rig.
    pub bones: usize,
    /// Frames solved per pass.
    pub frames: usize,
    /// Nanoseconds per bone per frame of the paper's math alone ([`bend::solve`]:
    /// steps 1 to 9 with the child skew), on joint motions read off the poses beforehand.
    pub math_ns_per_bone_frame: f64,
    /// Nanoseconds per bone per frame of the frame rule (the math, plus the hinge checks and
    /// hyperextended pairs), on poses sampled beforehand.
    pub ns_per_bone_frame: f64,
    /// Nanoseconds per bone per frame of a whole clip's solve ([`ClipBends::solve`]: the
    /// sampling of every pose, the frame rule, smoothing and overrides).
    pub clip_ns_per_bone_frame: f64,
}

/// Times the bend solve of `clip` over at least `budget` for each of the two measures.
///
/// The poses are sampled once into the motion space, then the frame rule is run over every
/// frame again and again: the median of the passes is taken.
#[must_use]
pub fn time_bend_solve(rig: &Rig, clip: ClipId, options: &SolveOptions, budget: Duration) -> BendTiming {
    let c = rig.clip(clip);
    let frames = c.frames() as usize;
    let space = options.tuning.motion_space_of(rig);
    let solver = FrameSolver::new(rig, &options.tuning);
    let nb = solver.bones().len();
    let poses: Vec<Pose> = (0..=frames)
        .map(|t| {
            let mut p = anim::sample(rig, Some(clip), t as f32);
            solve::into_motion_space(&mut p, space);
            p
        })
        .collect();
    let mut out = vec![BoneFrame::STILL; nb];
    let cells = (nb * frames).max(1) as f64;
    // Each bone's motion on each frame, and its settings, for the math alone.
    let mut motions = Vec::with_capacity(nb * frames);
    for t in 0..frames {
        let (now, next) = (&poses[t], &poses[t + 1]);
        for b in rig.bendable_bones() {
            let s = rig.bone(b).bend().expect("a bendable bone has bend settings");
            let motion = BoneMotion {
                j1: now.bone(b).start,
                j2: now.bone(b).end,
                j2_next: next.bone(b).end,
                j3: s.child.map(|c| now.bone(c).end),
            };
            motions.push((motion, options.tuning.params(rig, s)));
        }
    }
    let math = repeat_median(budget, || {
        for (m, p) in &motions {
            std::hint::black_box(bend::solve(std::hint::black_box(m), p));
        }
    });
    let rule = repeat_median(budget, || {
        for t in 0..frames {
            solver.solve_frame(&poses[t], Some((&poses[t + 1], true)), rig.fps(), &mut out);
            std::hint::black_box(&out);
        }
    });
    let whole = repeat_median(budget, || {
        std::hint::black_box(ClipBends::solve(rig, clip, options));
    });
    BendTiming {
        bones: nb,
        frames,
        math_ns_per_bone_frame: math.as_nanos() as f64 / cells,
        ns_per_bone_frame: rule.as_nanos() as f64 / cells,
        clip_ns_per_bone_frame: whole.as_nanos() as f64 / cells,
    }
}

/// The real-time bender, timed tick by tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RealtimeTiming {
    /// Bendable bones bent on every tick.
    pub bones_per_tick: usize,
    /// Nanoseconds per tick (`update` with a pose sampled beforehand), with the default
    /// (steady) smoothing.
    pub ns_per_tick: f64,
    /// Ticks per second, one thread.
    pub ticks_per_second: f64,
    /// Nanoseconds per tick with the paper's rule (one tick late), for comparison: the steady
    /// smoothing also filters the motion and solves each hinge's pair on every tick.
    pub paper_ns_per_tick: f64,
}

/// Times [`RealtimeBender::update`] at 60 ticks a second over `clip`, for at least `budget`,
/// with the default smoothing and with the paper's rule.
#[must_use]
pub fn time_realtime(rig: &Rig, clip: ClipId, budget: Duration) -> RealtimeTiming {
    let ticks = 240;
    let poses: Vec<Pose> = (0..ticks)
        .map(|i| anim::sample(rig, Some(clip), i as f32 * rig.fps() / 60.0))
        .collect();
    let time = |smoothing: Smoothing| {
        let options = RealtimeOptions {
            smoothing,
            ..RealtimeOptions::default()
        };
        let mut bender = RealtimeBender::new(rig, options);
        let pass = repeat_median(budget, || {
            for p in &poses {
                std::hint::black_box(bender.update(p, 1.0 / 60.0));
            }
        });
        (pass.as_nanos() as f64 / ticks as f64, bender.bones().len())
    };
    let (ns, bones) = time(RealtimeOptions::default().smoothing);
    let (paper, _) = time(Smoothing::Paper);
    RealtimeTiming {
        bones_per_tick: bones,
        ns_per_tick: ns,
        ticks_per_second: 1e9 / ns.max(1e-9),
        paper_ns_per_tick: paper,
    }
}

/// Runs `pass` until `budget` is spent (three times at least) and gives the median pass.
fn repeat_median(budget: Duration, mut pass: impl FnMut()) -> Duration {
    let start = Instant::now();
    let mut times = Vec::new();
    while times.len() < 3 || start.elapsed() < budget {
        let t = Instant::now();
        pass();
        times.push(t.elapsed().as_secs_f64());
    }
    Duration::from_secs_f64(median(&mut times))
}

/// A made-up character of `limbs` two-bone limbs around a travelling hip, each with a tapered
/// limb stroke and a round hand, swinging out of phase over a looping clip "swing" of
/// `frames` frames: for measuring how the cost grows with limbs and with frames.
///
/// # Errors
/// A [`crate::load::RigError`] when the rig is past the default limits (over 499 limbs, or more
/// bone-frames than allowed).
pub fn limb_rig(limbs: usize, frames: u32) -> Result<Rig, crate::load::RigError> {
    use serde_json::json;
    let frames = frames.max(2);
    let (upper, lower) = (30.0, 28.0);
    let mut bones = vec![json!({ "name": "hip", "length": 10 })];
    let mut strokes = vec![json!({
        "name": "body", "bones": ["hip"], "kind": "shape",
        "path": "M-14,0 A14,14 0 1,1 14,0 A14,14 0 1,1 -14,0 Z",
        "fill": "#d9553f", "ink": "#1d1a1f", "ink_width": 1.8, "order": 50
    })];
    let mut timelines = serde_json::Map::new();
    timelines.insert(
        "hip".into(),
        json!({ "translate": [ { "frame": 0, "value": [0, 0] },
                               { "frame": frames, "value": [f64::from(frames) * 3.0, 0] } ] }),
    );
    for i in 0..limbs {
        let (u, l) = (format!("upper_{i}"), format!("lower_{i}"));
        let around = 360.0 * i as f64 / limbs.max(1) as f64;
        bones.push(
            json!({ "name": u, "parent": "hip", "rotation": around - 90.0, "length": upper,
                           "bend": { "front": 1, "child": l } }),
        );
        bones.push(json!({ "name": l, "parent": u, "x": upper, "length": lower,
                           "bend": { "front": 1 } }));
        strokes.push(json!({
            "name": format!("limb_{i}"), "bones": [u, l], "kind": "limb",
            "path": format!("M0,0 L{},0", upper + lower), "width": [11, 7],
            "fill": "#2f4b8f", "ink": "#1d1a1f", "ink_width": 1.8, "order": i
        }));
        let x = lower;
        strokes.push(json!({
            "name": format!("hand_{i}"), "bones": [l], "kind": "shape",
            "path": format!("M{},0 A6,6 0 1,1 {},0 A6,6 0 1,1 {},0 Z", x + 6.0, x - 6.0, x + 6.0),
            "fill": "#f7f3ec", "ink": "#1d1a1f", "ink_width": 1.6, "order": limbs + i
        }));
        // Each limb swings on its own phase: a quarter of the clip later than the last.
        let keys = |amplitude: f64, phase: f64| -> Vec<serde_json::Value> {
            (0..4)
                .map(|k| {
                    let at = (k as f64 + phase) * std::f64::consts::FRAC_PI_2;
                    json!({ "frame": k * frames / 4, "value": amplitude * at.sin() })
                })
                .collect()
        };
        let phase = (i % 4) as f64;
        timelines.insert(u.clone(), json!({ "rotate": keys(35.0, phase) }));
        timelines.insert(l.clone(), json!({ "rotate": keys(40.0, phase + 1.0) }));
    }
    let rig = json!({
        "format": "toonbend/1", "name": format!("limbs_{limbs}"), "fps": 24,
        "bones": bones, "strokes": strokes,
        "clips": { "swing": { "frames": frames, "loop": true, "timelines": timelines } }
    });
    Rig::from_json(&rig.to_string())
}

/// One cycle of a clip exported as a Lottie animation, timed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LottieTiming {
    /// Frames exported (the clip's).
    pub frames: usize,
    /// The median milliseconds of one export of every frame (the renderer built beforehand).
    pub ms: f64,
    /// The file's size in bytes.
    pub bytes: usize,
    /// How many exports were timed.
    pub runs: usize,
}

/// Times [`lottie_json`](crate::export::lottie_json) of every frame of `renderer`'s clip, over
/// at least `budget` (three runs at least), and takes the median.
///
/// # Errors
/// As [`lottie_json`](crate::export::lottie_json).
pub fn time_lottie(renderer: &ClipRenderer<'_>, budget: Duration) -> Result<LottieTiming, RenderError> {
    let options = crate::export::LottieOptions::default();
    let frames = renderer.frames();
    let (mut runs, mut bytes) = (Vec::new(), 0);
    let start = Instant::now();
    while runs.len() < 3 || start.elapsed() < budget {
        let t = Instant::now();
        bytes = crate::export::lottie_json(renderer, 0..frames, &options)?.len();
        runs.push(t.elapsed().as_secs_f64() * 1e3);
    }
    Ok(LottieTiming {
        frames,
        runs: runs.len(),
        ms: median(&mut runs),
        bytes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::encode::{PngCompression, encode_png};
    use crate::render::RenderSettings;

    #[test]
    fn medians_of_odd_and_even_counts() {
        assert_eq!(median(&mut [3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&mut [4.0, 1.0, 3.0, 2.0]), 2.5);
        assert_eq!(median(&mut []), 0.0);
    }

    #[test]
    fn a_limb_rig_has_the_limbs_asked_and_they_bend() {
        for limbs in [1, 4, 16] {
            let rig = limb_rig(limbs, 24).unwrap();
            assert_eq!(rig.bendable_bones().count(), 2 * limbs);
            assert_eq!(rig.strokes().len(), 1 + 2 * limbs);
            let clip = rig.clip_id("swing").unwrap();
            let bends = ClipBends::solve(&rig, clip, &SolveOptions::default());
            assert_eq!(bends.frames(), 24);
            let bent = rig
                .bendable_bones()
                .filter(|&b| bends.series(b).iter().any(|v| v.abs() > 0.05))
                .count();
            assert_eq!(bent, 2 * limbs, "every limb bone bends somewhere");
        }
    }

    #[test]
    fn a_timed_frame_encodes_the_pixels_render_with_draws() {
        let rig = limb_rig(3, 12).unwrap();
        let clip = rig.clip_id("swing").unwrap();
        let settings = RenderSettings {
            width: 96,
            height: 80,
            ..RenderSettings::default()
        };
        let renderer = ClipRenderer::new(&rig, clip, &SolveOptions::default(), &settings).unwrap();
        let mut worker = PngFrameWorker::new(&renderer, PngCompression::Fast).unwrap();
        let times = timed_frame(&mut worker, &renderer, 5).unwrap();
        assert!(times.total() > Duration::ZERO);
        let direct = encode_png(&renderer.frame_pixmap(5).unwrap(), PngCompression::Fast).unwrap();
        assert_eq!(worker.png.bytes(), &direct[..]);
    }

    #[test]
    fn the_bend_timing_counts_every_bendable_bone_and_frame() {
        let rig = limb_rig(2, 16).unwrap();
        let clip = rig.clip_id("swing").unwrap();
        let t = time_bend_solve(&rig, clip, &SolveOptions::default(), Duration::ZERO);
        assert_eq!((t.bones, t.frames), (4, 16));
        assert!(
            t.math_ns_per_bone_frame > 0.0 && t.ns_per_bone_frame > 0.0 && t.clip_ns_per_bone_frame > 0.0
        );
        let r = time_realtime(&rig, clip, Duration::ZERO);
        assert_eq!(r.bones_per_tick, 4);
    }

    #[test]
    fn the_lottie_timing_exports_every_frame() {
        let rig = limb_rig(2, 6).unwrap();
        let clip = rig.clip_id("swing").unwrap();
        let settings = RenderSettings {
            width: 64,
            height: 64,
            ..RenderSettings::default()
        };
        let renderer = ClipRenderer::new(&rig, clip, &SolveOptions::default(), &settings).unwrap();
        let t = time_lottie(&renderer, Duration::ZERO).unwrap();
        assert_eq!(t.frames, 6);
        assert!(t.ms > 0.0 && t.bytes > 1000, "{t:?}");
    }
}
