//! The pipeline's pieces timed by Criterion: the bend solve, one limb's deformation, one
//! frame's raster and encode, and how each grows with the clip's length and the limb count
//! (rigs of 2, 8 and 32 limbs made by `toonbend::bench::limb_rig`).
//!
//! `cargo bench --bench pipeline` (a few minutes); `cargo bench --bench pipeline -- growth`
//! for the growth groups alone. Under `cargo test` each bench runs once.

use std::hint::black_box;
use std::time::Duration;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use glam::Vec2;
use toonbend::bench::limb_rig;
use toonbend::bend::{self, BendParams, BoneMotion};
use toonbend::encode::{PngCompression, PngFrameWorker};
use toonbend::render::{ClipRenderer, FrameScratch, FrameWorker, RenderSettings};
use toonbend::{ClipBends, Rig, SolveOptions};

const WALKER: &str = include_str!("../examples/walk_cycle/walker.json");

fn walker() -> Rig {
    Rig::from_json(WALKER).expect("the walker loads")
}

fn settings(side: u32) -> RenderSettings {
    RenderSettings {
        width: side,
        height: side,
        ..RenderSettings::default()
    }
}

/// The paper's math for one bone on one frame, and a whole clip's solve.
fn bend_solve(c: &mut Criterion) {
    let mut g = c.benchmark_group("bend");
    let motion = BoneMotion {
        j1: Vec2::new(0.0, 0.0),
        j2: Vec2::new(0.0, -36.0),
        j2_next: Vec2::new(4.0, -35.0),
        j3: Some(Vec2::new(8.0, -70.0)),
    };
    let params = BendParams {
        b_max: 45f32.to_radians(),
        v_max: 260.0,
        alpha: 30f32.to_radians(),
        child_bias: -1.0,
        front: 1.0,
        fps: 24.0,
        curve: bend::Curve::Paper,
    };
    g.throughput(Throughput::Elements(1));
    g.bench_function("solve_one_bone", |b| {
        b.iter(|| bend::solve(black_box(&motion), black_box(&params)))
    });
    let rig = walker();
    let clip = rig.clip_id("walk").unwrap();
    let cells = rig.bendable_bones().count() as u64 * u64::from(rig.clip(clip).frames());
    g.throughput(Throughput::Elements(cells));
    g.bench_function("walker_walk_clip", |b| {
        b.iter(|| ClipBends::solve(&rig, clip, &SolveOptions::default()))
    });
    g.finish();
}

/// One limb carried through its bent bones and built into its tube outlines.
fn deform_limb(c: &mut Criterion) {
    let rig = limb_rig(1, 24).unwrap();
    let clip = rig.clip_id("swing").unwrap();
    let r = ClipRenderer::new(&rig, clip, &SolveOptions::default(), &settings(512)).unwrap();
    let mut s = FrameScratch::default();
    r.sample_into(6, &mut s).unwrap();
    r.bend_into(&mut s);
    c.bench_function("deform/one_limb_512px", |b| {
        b.iter(|| r.deform_into(black_box(&mut s)))
    });
}

/// The walker's frame at 1024x1024: painting the prepared frame, and encoding it.
fn raster_and_encode(c: &mut Criterion) {
    let rig = walker();
    let clip = rig.clip_id("walk").unwrap();
    let r = ClipRenderer::new(&rig, clip, &SolveOptions::default(), &settings(1024)).unwrap();
    let mut w = PngFrameWorker::new(&r, PngCompression::Fast).unwrap();
    r.prepare(10, &mut w.frame.scratch).unwrap();
    let mut g = c.benchmark_group("frame_1024");
    g.bench_function("prepare", |b| {
        b.iter(|| r.prepare(10, &mut w.frame.scratch).unwrap())
    });
    g.bench_function("raster", |b| {
        b.iter(|| r.paint(&w.frame.scratch, &mut w.frame.pixmap.as_mut()).unwrap())
    });
    for (name, level) in [
        ("encode_fast", PngCompression::Fast),
        ("encode_default", PngCompression::Default),
    ] {
        w.png.compression = level;
        g.bench_function(name, |b| b.iter(|| w.encode().unwrap().len()));
    }
    w.png.compression = PngCompression::Fast;
    g.bench_function("whole", |b| {
        b.iter(|| {
            w.render(&r, 10).unwrap();
            w.encode().unwrap().len()
        })
    });
    g.finish();
}

/// Cost against clip length (the solve; N frames rendered and encoded) and against limbs
/// (the solve, the deformation and the raster of one frame).
fn growth(c: &mut Criterion) {
    let mut g = c.benchmark_group("growth_frames");
    for frames in [24u32, 96, 384] {
        let rig = limb_rig(4, frames).unwrap();
        let clip = rig.clip_id("swing").unwrap();
        g.throughput(Throughput::Elements(u64::from(frames)));
        g.bench_with_input(BenchmarkId::new("solve", frames), &frames, |b, _| {
            b.iter(|| ClipBends::solve(&rig, clip, &SolveOptions::default()))
        });
    }
    let rig = walker();
    let clip = rig.clip_id("walk").unwrap();
    let r = ClipRenderer::new(&rig, clip, &SolveOptions::default(), &settings(256)).unwrap();
    let mut w = PngFrameWorker::new(&r, PngCompression::Fast).unwrap();
    for frames in [8usize, 16, 32] {
        g.throughput(Throughput::Elements(frames as u64));
        g.bench_with_input(BenchmarkId::new("render_256px", frames), &frames, |b, &n| {
            b.iter(|| {
                (0..n)
                    .map(|t| {
                        w.render(&r, t).unwrap();
                        w.encode().unwrap().len()
                    })
                    .sum::<usize>()
            })
        });
    }
    g.finish();

    let mut g = c.benchmark_group("growth_limbs");
    for limbs in [2usize, 8, 32] {
        let rig = limb_rig(limbs, 24).unwrap();
        let clip = rig.clip_id("swing").unwrap();
        g.throughput(Throughput::Elements(limbs as u64));
        g.bench_with_input(BenchmarkId::new("solve", limbs), &limbs, |b, _| {
            b.iter(|| ClipBends::solve(&rig, clip, &SolveOptions::default()))
        });
        let r = ClipRenderer::new(&rig, clip, &SolveOptions::default(), &settings(512)).unwrap();
        let mut w = FrameWorker::new(&r).unwrap();
        r.sample_into(6, &mut w.scratch).unwrap();
        r.bend_into(&mut w.scratch);
        g.bench_with_input(BenchmarkId::new("deform", limbs), &limbs, |b, _| {
            b.iter(|| r.deform_into(&mut w.scratch))
        });
        r.deform_into(&mut w.scratch);
        g.bench_with_input(BenchmarkId::new("raster_512px", limbs), &limbs, |b, _| {
            b.iter(|| r.paint(&w.scratch, &mut w.pixmap.as_mut()).unwrap())
        });
    }
    g.finish();
}

/// One cycle of the walk (28 frames) exported as Lottie at 512x512, the renderer built once.
fn lottie_export(c: &mut Criterion) {
    let rig = walker();
    let clip = rig.clip_id("walk").unwrap();
    let r = ClipRenderer::new(&rig, clip, &SolveOptions::default(), &settings(512)).unwrap();
    let options = toonbend::export::LottieOptions::default();
    let mut g = c.benchmark_group("lottie");
    g.throughput(Throughput::Elements(r.frames() as u64));
    g.bench_function("walk_512px", |b| {
        b.iter(|| toonbend::export::lottie_json(black_box(&r), 0..r.frames(), &options).unwrap())
    });
    g.finish();
}

/// Short runs: the whole file finishes in a few minutes on two shared cores.
fn config() -> Criterion {
    Criterion::default()
        .sample_size(20)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(1))
}

criterion_group! {
    name = benches;
    config = config();
    targets = bend_solve, deform_limb, raster_and_encode, growth, lottie_export
}
criterion_main!(benches);
