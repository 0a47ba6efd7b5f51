//! `bench`: the whole pipeline timed on this machine (sample, bend, deform, rasterize,
//! PNG-encode into memory), stage by stage, with the bend solve and the real-time bender
//! timed alone and the equivalent of `compare --gif`.

use std::io::Write;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use anyhow::Context;
use rayon::prelude::*;
use serde_json::json;

use toonbend::bench::{STAGES, StageTimes, median, time_bend_solve, time_realtime, timed_frame};
use toonbend::encode::{GIF_MAX_FPS, GifOptions, GifWriter, PngFrameWorker};
use toonbend::figure::SideBySide;
use toonbend::render::{ClipRenderer, FrameWorker, RenderSettings};
use toonbend::{ClipId, Rig, SolveOptions};

use super::common::{choose_clip, load_rig};
use super::fault::bad_input;
use super::frames::{encode_frames, pool, thread_count};
use super::output::{PendingFile, Size, check_extension, check_output, parse_size};
use super::render::{PngArgs, parse_threads};

/// `toonbend bench [RIG]`.
#[derive(Debug, clap::Args)]
pub struct BenchArgs {
    /// The rig file (default: the built-in walker).
    #[arg(default_value = "builtin:walker")]
    rig: PathBuf,
    /// The clip (default: the rig's first).
    #[arg(long)]
    clip: Option<String>,
    /// Canvas size in pixels.
    #[arg(long, value_name = "WxH", default_value = "1024x1024", value_parser = parse_size)]
    size: Size,
    /// Frames to draw: the clip repeated (a looping clip's later cycles, or a clip that does
    /// not loop from its start again).
    #[arg(long, value_name = "N", default_value_t = 480, value_parser = clap::value_parser!(u32).range(1..=100_000))]
    frames: u32,
    /// Worker threads (default: every core).
    #[arg(long, value_name = "N", value_parser = parse_threads)]
    threads: Option<usize>,
    #[command(flatten)]
    png: PngArgs,
    /// Draw every bone straight.
    #[arg(long)]
    straight: bool,
    /// Print one JSON object instead of text.
    #[arg(long)]
    json: bool,
    /// Skip the `compare --gif` equivalent (48 frames of two 256x512 cells into one GIF).
    #[arg(long)]
    no_compare_gif: bool,
    /// Also write what every frame draws, as shapes in pixels (JSON), for another 2D library
    /// to draw the same frames (bench/pycairo_walk.py).
    #[arg(long, value_name = "FILE.json")]
    dump_geometry: Option<PathBuf>,
    /// Replace the geometry file if it exists.
    #[arg(long)]
    force: bool,
}

/// The cells of the `compare --gif` equivalent: 48 frames, straight and bent, side by side.
const GIF_FRAMES: usize = 48;
const GIF_CELL: (u32, u32) = (256, 512);

pub fn bench(a: &BenchArgs) -> anyhow::Result<()> {
    let rig = load_rig(&a.rig)?;
    let clip = choose_clip(&rig, a.clip.as_deref(), &a.rig)?;
    let settings = RenderSettings {
        width: a.size.width,
        height: a.size.height,
        ..RenderSettings::default()
    };
    settings.check().map_err(|e| bad_input(format!("--size: {e}")))?;
    if let Some(path) = &a.dump_geometry {
        check_extension(path, "json")?;
        check_output(path, a.force)?;
    }
    let options = SolveOptions {
        straight: a.straight,
        ..SolveOptions::default()
    };
    let threads = thread_count(a.threads);
    let pool = pool(threads)?;
    let frames = a.frames as usize;
    let clip_len = rig.clip(clip).frames() as usize;
    let looping = rig.clip(clip).looping();
    // The frame drawn at step t: a looping clip goes on into later cycles.
    let frame_at = move |t: usize| if looping { t } else { t % clip_len };

    let setup_start = Instant::now();
    let renderer = ClipRenderer::new(&rig, clip, &options, &settings)
        .map_err(|e| bad_input(format!("{}: {e}", a.rig.display())))?;
    let setup = setup_start.elapsed();

    let compression = a.png.compression();
    let run = |steps: std::ops::Range<usize>| -> anyhow::Result<Vec<(StageTimes, usize)>> {
        steps
            .into_par_iter()
            .map_init(
                || None,
                |w: &mut Option<PngFrameWorker>, t| {
                    let w = match w {
                        Some(w) => w,
                        None => w.insert(PngFrameWorker::new(&renderer, compression)?),
                    };
                    let times = timed_frame(w, &renderer, frame_at(t))?;
                    Ok((times, w.png.bytes().len()))
                },
            )
            .collect()
    };
    let (per_frame, wall) = pool.install(|| -> anyhow::Result<_> {
        // Every thread's pixmap and buffers touched once before the clock starts.
        run(0..2 * threads)?;
        let (start, cpu_start) = (Instant::now(), cpu_seconds());
        let per_frame = run(0..frames)?;
        let cpu = cpu_start.zip(cpu_seconds()).map(|(a, b)| b - a);
        Ok((per_frame, (start.elapsed(), cpu)))
    })?;
    let (wall, cpu) = wall;
    let gif = if a.no_compare_gif {
        None
    } else {
        Some(pool.install(|| compare_gif(&rig, clip, threads))?)
    };
    let budget = Duration::from_millis(300);
    let bend = time_bend_solve(&rig, clip, &options, budget);
    let realtime = time_realtime(&rig, clip, budget);
    let lottie = lottie_walk(&rig, clip, &options, budget)?;
    if let Some(path) = &a.dump_geometry {
        dump_geometry(path, a.force, &renderer, (0..frames).map(frame_at))?;
    }

    let mut stages = serde_json::Map::new();
    for (i, name) in STAGES.iter().enumerate() {
        let mut ms: Vec<f64> = per_frame.iter().map(|(s, _)| ms(s.0[i])).collect();
        stages.insert((*name).into(), json!(median(&mut ms)));
    }
    let mut totals: Vec<f64> = per_frame.iter().map(|(s, _)| ms(s.total())).collect();
    stages.insert("total".into(), json!(median(&mut totals)));
    let fps = frames as f64 / wall.as_secs_f64();
    let png_kib = per_frame.iter().map(|(_, b)| *b as f64).sum::<f64>() / frames as f64 / 1024.0;
    let report = json!({
        "rig": a.rig.display().to_string(),
        "clip": rig.clip(clip).name(),
        "frames": frames,
        "width": settings.width,
        "height": settings.height,
        "threads": threads,
        "bent": !a.straight,
        "png_compression": compression.to_string(),
        "fps": fps,
        "wall_s": wall.as_secs_f64(),
        // CPU time of the whole process over the frames (every thread), from the kernel's
        // count in 1/100 s: what a frame costs a core, whatever else shares the machine.
        "cpu_ms_per_frame": cpu.map(|c| 1e3 * c / frames as f64),
        "setup_ms": ms(setup),
        "stages_ms": stages,
        "png_kib_mean": png_kib,
        "bendable_bones": bend.bones,
        "strokes": rig.strokes().len(),
        "bend_ns_per_bone_frame": bend.math_ns_per_bone_frame,
        "frame_rule_ns_per_bone_frame": bend.ns_per_bone_frame,
        "clip_solve_ns_per_bone_frame": bend.clip_ns_per_bone_frame,
        "realtime": {
            "bends_per_tick": realtime.bones_per_tick,
            "ns_per_tick": realtime.ns_per_tick,
            "ticks_per_second": realtime.ticks_per_second,
            "paper_ns_per_tick": realtime.paper_ns_per_tick,
        },
        "compare_gif": gif.map(|gif| json!({
            "frames": GIF_FRAMES,
            "cell": [GIF_CELL.0, GIF_CELL.1],
            "size": [gif.size.0, gif.size.1],
            "seconds": gif.time.as_secs_f64(),
            "bytes": gif.bytes,
        })),
        "lottie": json!({
            "frames": lottie.0.frames,
            "size": [LOTTIE_SIDE, LOTTIE_SIDE],
            "ms": lottie.0.ms,
            // CPU time of the process per export, as for the frames: what it costs a core.
            "cpu_ms": lottie.1,
            "bytes": lottie.0.bytes,
        }),
        "peak_rss_mb": peak_rss_mb(),
    });
    let mut out = std::io::stdout().lock();
    if a.json {
        writeln!(out, "{report}")?;
    } else {
        print_text(&mut out, &report)?;
    }
    Ok(())
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

/// User and system CPU seconds of this process so far, every thread (Linux); `None` elsewhere.
fn cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // The fields after the command name, which is in parentheses and may hold spaces.
    let fields: Vec<&str> = stat.rsplit_once(')')?.1.split_whitespace().collect();
    let ticks = |i: usize| fields.get(i)?.parse::<f64>().ok();
    // utime and stime are fields 14 and 15 of the line: 11 and 12 after the name. Linux counts
    // them in USER_HZ, 100 a second on every architecture it exports to user space.
    Some((ticks(11)? + ticks(12)?) / 100.0)
}

/// The highest resident set of this process in MB (Linux `VmHWM`); `None` elsewhere.
fn peak_rss_mb() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kib: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kib / 1024.0)
}

struct GifRun {
    size: (u32, u32),
    time: Duration,
    bytes: usize,
}

/// What `compare --gif` does for 48 frames of 256x512 cells: both renderers built, each frame
/// drawn straight and bent, composed side by side and pushed to one GIF in memory.
fn compare_gif(rig: &Rig, clip: ClipId, threads: usize) -> anyhow::Result<GifRun> {
    let start = Instant::now();
    let settings = RenderSettings::cell(GIF_CELL.0, GIF_CELL.1);
    let straight_options = SolveOptions {
        straight: true,
        ..SolveOptions::default()
    };
    let (straight, bent) = rayon::join(
        || ClipRenderer::new(rig, clip, &straight_options, &settings),
        || ClipRenderer::new(rig, clip, &SolveOptions::default(), &settings),
    );
    let (straight, bent) = (straight?, bent?);
    let side = SideBySide::new(GIF_CELL.0, GIF_CELL.1)?;
    let size = side.size();
    let mut bytes = Vec::new();
    let gif = GifWriter::new(
        &mut bytes,
        size.0,
        size.1,
        rig.fps().min(GIF_MAX_FPS),
        GifOptions::default(),
    )?;
    let (n, looping) = (straight.frames(), straight.loops());
    let canvas = || tiny_skia::Pixmap::new(size.0, size.1).context("the side-by-side canvas");
    encode_frames(
        0..GIF_FRAMES,
        4 * threads,
        gif,
        "the compare --gif equivalent",
        || Ok((FrameWorker::new(&straight)?, FrameWorker::new(&bent)?, canvas()?)),
        |(ws, wb, canvas), t| {
            let t = if looping { t } else { t % n };
            let left = ws.render(&straight, t)?;
            let right = wb.render(&bent, t)?;
            side.compose_into(canvas, left, right)?;
            Ok(&*canvas)
        },
        |_| {},
    )?;
    Ok(GifRun {
        size,
        time: start.elapsed(),
        bytes: bytes.len(),
    })
}

/// Writes `{"width", "height", "frames": [FrameDrawing, ...]}`, one frame at a time.
fn dump_geometry(
    path: &std::path::Path,
    force: bool,
    renderer: &ClipRenderer<'_>,
    frames: impl Iterator<Item = usize>,
) -> anyhow::Result<()> {
    let shown = path.display().to_string();
    let mut file = PendingFile::create(path, force)?;
    let s = renderer.settings();
    let out = file.writer();
    write!(
        out,
        "{{\"width\":{},\"height\":{},\"frames\":[",
        s.width, s.height
    )
    .with_context(|| format!("{shown}: cannot write"))?;
    let mut scratch = toonbend::render::FrameScratch::default();
    for (i, t) in frames.enumerate() {
        renderer.prepare(t, &mut scratch)?;
        if i > 0 {
            out.write_all(b",\n")
                .with_context(|| format!("{shown}: cannot write"))?;
        }
        serde_json::to_writer(&mut *out, &renderer.drawing(&scratch))
            .with_context(|| format!("{shown}: cannot write"))?;
    }
    out.write_all(b"]}\n")
        .with_context(|| format!("{shown}: cannot write"))?;
    file.commit()
}

fn print_text(out: &mut impl Write, r: &serde_json::Value) -> std::io::Result<()> {
    let f = |v: &serde_json::Value| v.as_f64().unwrap_or(f64::NAN);
    let bent = if r["bent"].as_bool() == Some(true) {
        "bent"
    } else {
        "straight"
    };
    writeln!(
        out,
        "toonbend bench: {}, clip {}, {}x{}, {} frames {bent}, {} threads, PNG {}",
        r["rig"].as_str().unwrap_or(""),
        r["clip"].as_str().unwrap_or(""),
        r["width"],
        r["height"],
        r["frames"],
        r["threads"],
        r["png_compression"].as_str().unwrap_or("")
    )?;
    writeln!(
        out,
        "  end to end        {:8.1} frames/s ({:.2} s for the frames, {:.0} ms setup)",
        f(&r["fps"]),
        f(&r["wall_s"]),
        f(&r["setup_ms"])
    )?;
    if let Some(cpu) = r["cpu_ms_per_frame"].as_f64() {
        writeln!(
            out,
            "  CPU per frame     {cpu:8.2} ms of one core, all stages ({:.0} frames/s a core)",
            1e3 / cpu
        )?;
    }
    let stages = &r["stages_ms"];
    let parts: Vec<String> = STAGES
        .iter()
        .chain(&["total"])
        .map(|s| format!("{s} {:.3}", f(&stages[*s])))
        .collect();
    writeln!(out, "  median ms/frame   {}", parts.join(", "))?;
    writeln!(
        out,
        "  PNG               {:8.1} KiB per frame",
        f(&r["png_kib_mean"])
    )?;
    writeln!(
        out,
        "  bend solve        {:8.1} ns per bone-frame, the math alone ({} bendable bones; with the \
         hinge rules {:.1} ns; a whole clip's solve with sampling and smoothing {:.1} ns)",
        f(&r["bend_ns_per_bone_frame"]),
        r["bendable_bones"],
        f(&r["frame_rule_ns_per_bone_frame"]),
        f(&r["clip_solve_ns_per_bone_frame"])
    )?;
    let rt = &r["realtime"];
    writeln!(
        out,
        "  real-time bender  {:8} bends per tick, {:.0} ns per tick ({:.2} M ticks/s on one thread; \
         the paper's rule {:.0} ns)",
        rt["bends_per_tick"],
        f(&rt["ns_per_tick"]),
        f(&rt["ticks_per_second"]) / 1e6,
        f(&rt["paper_ns_per_tick"])
    )?;
    let g = &r["compare_gif"];
    if !g.is_null() {
        writeln!(
            out,
            "  compare --gif     {:8.3} s for {} frames of two {}x{} cells, {}x{} GIF of {:.0} KiB",
            f(&g["seconds"]),
            g["frames"],
            g["cell"][0],
            g["cell"][1],
            g["size"][0],
            g["size"][1],
            f(&g["bytes"]) / 1024.0
        )?;
    }
    let l = &r["lottie"];
    writeln!(
        out,
        "  export lottie     {:8.2} ms for {} frames at {}x{} ({:.1} ms of CPU), {:.0} KiB of JSON",
        f(&l["ms"]),
        l["frames"],
        l["size"][0],
        l["size"][1],
        f(&l["cpu_ms"]),
        f(&l["bytes"]) / 1024.0
    )?;
    match r["peak_rss_mb"].as_f64() {
        Some(mb) => writeln!(out, "  peak memory       {mb:8.1} MB (VmHWM)"),
        None => writeln!(out, "  peak memory       not known on this system"),
    }
}

/// The side of the Lottie export timed: the walk's size in the README.
const LOTTIE_SIDE: u32 = 512;

/// One cycle of the clip exported as Lottie at 512x512 (`export --format lottie`), timed.
fn lottie_walk(
    rig: &Rig,
    clip: ClipId,
    options: &SolveOptions,
    budget: Duration,
) -> anyhow::Result<(toonbend::bench::LottieTiming, Option<f64>)> {
    let settings = RenderSettings {
        width: LOTTIE_SIDE,
        height: LOTTIE_SIDE,
        ..RenderSettings::default()
    };
    let renderer = ClipRenderer::new(rig, clip, options, &settings)?;
    let cpu_start = cpu_seconds();
    let timing = toonbend::bench::time_lottie(&renderer, budget)?;
    let cpu = cpu_start
        .zip(cpu_seconds())
        .map(|(a, b)| 1e3 * (b - a) / timing.runs as f64);
    Ok((timing, cpu))
}
