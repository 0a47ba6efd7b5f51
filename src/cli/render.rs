//! `render` and `still`: PNG frames of a clip, bent along their arcs, on every core; and the
//! same frames as one animated PNG or GIF.

use anyhow::Context;
use indicatif::ProgressBar;
use std::path::{Path, PathBuf};

use toonbend::Rig;
use toonbend::encode::{
    ApngWriter, GIF_MAX_FPS, GifOptions, GifWriter, PngCompression, PngDirectory, encode_png, frame_file_name,
};
use toonbend::render::{ClipRenderer, FrameWorker};

use super::common::{choose_clip, load_rig};
use super::fault::bad_input;
use super::frames::{DEFAULT_MEMORY_MB, encode_frames, pool, workers, write_png_files};
use super::look::{LookArgs, frames_asked, progress_bar};
use super::output::{
    FrameRange, PendingFile, check_extension, check_out_dir, check_output, claim_frame_dir, create_out_dir,
    write_file,
};

/// `toonbend render RIG --out DIR` (and/or `--apng FILE`, `--gif FILE`).
#[derive(Debug, clap::Args)]
#[command(group(clap::ArgGroup::new("output").required(true).multiple(true).args(["out", "apng", "gif"])))]
pub struct RenderArgs {
    /// The rig file (or `builtin:walker`).
    rig: PathBuf,
    /// The clip (default: the rig's first).
    #[arg(long)]
    clip: Option<String>,
    /// The directory for frame_0000.png, frame_0001.png, ... (created if absent).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// An animated PNG of the frames (lossless, looping).
    #[arg(long, value_name = "FILE.png")]
    apng: Option<PathBuf>,
    /// A looping GIF of the frames, with one palette for the whole animation.
    #[arg(long, value_name = "FILE.gif")]
    gif: Option<PathBuf>,
    #[command(flatten)]
    look: LookArgs,
    /// Only these frames, `A..B` inclusive; the files are the same as in a full render, on any
    /// number of threads (a render farm can split a shot into ranges).
    #[arg(long, value_name = "A..B", value_parser = super::output::parse_frame_range)]
    frames: Option<FrameRange>,
    /// Play a looping clip N times: frames 0 to N x its length - 1, the later cycles
    /// travelling on.
    #[arg(long, value_name = "N", default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=1_000_000))]
    cycles: u32,
    /// Worker threads (default: every core; never more than the frames, twice the cores, or
    /// what fits --max-memory-mb).
    #[arg(long, value_name = "N", value_parser = parse_threads)]
    threads: Option<usize>,
    /// The most memory the workers' pixel buffers may take, in MiB: a larger --size or more
    /// --threads is refused (default 4096).
    #[arg(long, value_name = "MB", default_value_t = DEFAULT_MEMORY_MB, value_parser = clap::value_parser!(u64).range(1..=1 << 24))]
    max_memory_mb: u64,
    #[command(flatten)]
    png: PngArgs,
    /// Write into a directory that is not empty, replacing frames of the same name; replace
    /// an existing animation file.
    #[arg(long)]
    force: bool,
    /// No progress bar.
    #[arg(long, short)]
    quiet: bool,
}

/// How hard the PNG encoder works.
#[derive(Debug, Clone, Copy, clap::Args)]
pub struct PngArgs {
    /// PNG compression of the frames: `fast` (fdeflate, Up filter: quick and small for flat
    /// cartoon frames), `default` (zlib, adaptive filters) or `best` (smallest, slow).
    #[arg(long, value_name = "LEVEL", default_value_t = PngCompression::Fast)]
    png_compression: PngCompression,
}

impl PngArgs {
    /// The encoder setting asked for.
    pub fn compression(&self) -> PngCompression {
        self.png_compression
    }
}

/// `--threads N`: from 1 to 1024.
pub fn parse_threads(s: &str) -> Result<usize, String> {
    match s.trim().parse::<usize>() {
        Ok(n) if (1..=1024).contains(&n) => Ok(n),
        _ => Err(format!(
            "expected a number of threads from 1 to 1024, found \"{s}\""
        )),
    }
}

/// `toonbend still RIG --frame N -o FILE.png`.
#[derive(Debug, clap::Args)]
pub struct StillArgs {
    /// The rig file (or `builtin:walker`).
    rig: PathBuf,
    /// The clip (default: the rig's first).
    #[arg(long)]
    clip: Option<String>,
    /// The frame to draw.
    #[arg(long, value_name = "N")]
    frame: usize,
    /// The PNG file to write.
    #[arg(long, short, value_name = "FILE.png")]
    out: PathBuf,
    #[command(flatten)]
    look: LookArgs,
    #[command(flatten)]
    png: PngArgs,
    /// Overwrite the file if it exists.
    #[arg(long)]
    force: bool,
}

/// The animation files asked for, checked before anything is drawn.
fn check_animations(a: &RenderArgs, rig: &Rig) -> anyhow::Result<()> {
    if let Some(path) = &a.apng {
        let png = check_extension(path, "png");
        if png.is_err() {
            check_extension(path, "apng").map_err(|_| {
                bad_input(format!(
                    "{}: expected a file name ending in .png or .apng",
                    path.display()
                ))
            })?;
        }
        check_output(path, a.force)?;
        check_not_a_frame(path, a.out.as_deref())?;
    }
    if let Some(path) = &a.gif {
        check_extension(path, "gif")?;
        check_output(path, a.force)?;
        if rig.fps() > GIF_MAX_FPS {
            return Err(bad_input(format!(
                "--gif: the rig plays at {} frames per second; a GIF plays at most {GIF_MAX_FPS}",
                rig.fps()
            )));
        }
        let size = a.look.size;
        if size.width > 65_535 || size.height > 65_535 {
            return Err(bad_input(format!(
                "--gif: a GIF side is at most 65535 pixels, --size is {}x{}",
                size.width, size.height
            )));
        }
    }
    Ok(())
}

/// Refuses an animation file that would take a frame's name in the frame directory `out`: it
/// would replace a frame, or a frame would replace it.
fn check_not_a_frame(animation: &Path, out: Option<&Path>) -> anyhow::Result<()> {
    let Some(out) = out else { return Ok(()) };
    let name = animation.file_name().and_then(|n| n.to_str()).unwrap_or_default();
    let digits = name
        .strip_prefix("frame_")
        .and_then(|n| n.get(..n.len().saturating_sub(4)))
        .unwrap_or_default();
    let frame_like = name.to_ascii_lowercase().ends_with(".png")
        && !digits.is_empty()
        && digits.bytes().all(|b| b.is_ascii_digit());
    let parent = animation
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let same_dir = match (parent.canonicalize(), out.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => parent == out,
    };
    if frame_like && same_dir {
        return Err(bad_input(format!(
            "{}: is a frame's name in the frame directory {}; name the animation otherwise",
            animation.display(),
            out.display()
        )));
    }
    Ok(())
}

pub fn render(a: &RenderArgs) -> anyhow::Result<()> {
    let rig = load_rig(&a.rig)?;
    // Every check comes before the first byte is written.
    let clip = choose_clip(&rig, a.clip.as_deref(), &a.rig)?;
    let (frames, range) = frames_asked(&rig, clip, a.cycles, a.frames, "--frames")?;
    let look = a.look.check()?;
    if let Some(out) = &a.out {
        check_out_dir(out, a.force)?;
    }
    check_animations(a, &rig)?;
    let pixels = u64::from(a.look.size.width) * u64::from(a.look.size.height);
    // Animations hold two windows of four frames a worker, encoded (at most the RGBA).
    let held = if a.apng.is_some() || a.gif.is_some() {
        8 * 4 * pixels
    } else {
        0
    };
    let threads = workers(
        a.threads,
        range.last - range.first + 1,
        pixels,
        held,
        a.max_memory_mb,
    )?;
    let renderer = look.renderer(&rig, &a.rig, clip)?;
    let pool = pool(threads)?;
    let _lock = match &a.out {
        Some(out) => {
            create_out_dir(out)?;
            let names = (range.first..=range.last).map(|t| out.join(frame_file_name(t, frames, "png")));
            Some(claim_frame_dir(out, a.frames.is_some(), a.force, names)?)
        }
        None => None,
    };

    let bar = progress_bar(a.quiet, (range.last - range.first + 1) as u64);
    let job = Job {
        renderer: &renderer,
        out: a.out.as_deref(),
        frames,
        compression: a.png.compression(),
        force: a.force,
        bar: &bar,
    };
    let frames = range.first..range.last + 1;
    match (&a.out, a.apng.is_none() && a.gif.is_none()) {
        (Some(dir), true) => pool.install(|| job.write_frames(dir, frames))?,
        _ => pool.install(|| job.write_animations(frames, threads, a))?,
    }
    bar.finish_and_clear();
    Ok(())
}

/// One render's frames and where they go.
struct Job<'a> {
    renderer: &'a ClipRenderer<'a>,
    out: Option<&'a Path>,
    /// Frames in the full render, for the file names.
    frames: usize,
    compression: PngCompression,
    /// Whether a frame may replace a file of its name (else the name must stay free).
    force: bool,
    bar: &'a ProgressBar,
}

impl Job<'_> {
    /// Draws frame `t` with a thread's worker.
    fn draw<'w>(&self, w: &'w mut FrameWorker, t: usize) -> anyhow::Result<&'w tiny_skia::Pixmap> {
        w.render(self.renderer, t).context("rendering")
    }

    fn worker(&self) -> anyhow::Result<FrameWorker> {
        FrameWorker::new(self.renderer).context("rendering")
    }

    /// The PNG files of `dir`, each written whole under a temporary name and renamed.
    fn png_directory(
        &self,
        dir: &Path,
    ) -> PngDirectory<impl Fn(&Path, &[u8]) -> std::io::Result<()> + Send + Sync> {
        PngDirectory::new(dir, self.frames, self.compression, |path: &Path, bytes: &[u8]| {
            write_file(path, bytes, self.force).map_err(std::io::Error::other)
        })
    }

    /// PNG files only: every frame on its own, each thread reusing its worker.
    fn write_frames(&self, dir: &Path, frames: std::ops::Range<usize>) -> anyhow::Result<()> {
        write_png_files(
            frames,
            self.png_directory(dir),
            || self.worker(),
            |w, t| self.draw(w, t),
            |_| self.bar.inc(1),
        )
    }

    /// Animations (and PNG files, if asked): frames drawn and encoded in parallel, a few
    /// chunks at a time, and handed in order to each animation writer.
    fn write_animations(
        &self,
        frames: std::ops::Range<usize>,
        threads: usize,
        a: &RenderArgs,
    ) -> anyhow::Result<()> {
        let (w, h) = (a.look.size.width, a.look.size.height);
        let fps = self.renderer.rig().fps();
        let count = u32::try_from(frames.len()).context("too many frames for an APNG")?;
        let mut apng_file = a
            .apng
            .as_deref()
            .map(|p| PendingFile::create(p, a.force))
            .transpose()?;
        let mut gif_file = a
            .gif
            .as_deref()
            .map(|p| PendingFile::create(p, a.force))
            .transpose()?;
        let shown = |p: &Option<PathBuf>| p.as_deref().map(|p| p.display().to_string());
        let (apng_name, gif_name) = (shown(&a.apng), shown(&a.gif));
        let apng = match &mut apng_file {
            Some(f) => Some(
                ApngWriter::new(f.writer(), w, h, fps, count)
                    .with_context(|| apng_name.clone().unwrap_or_default())?,
            ),
            None => None,
        };
        let gif = match &mut gif_file {
            Some(f) => Some(
                GifWriter::new(f.writer(), w, h, fps, GifOptions::default())
                    .with_context(|| gif_name.clone().unwrap_or_default())?,
            ),
            None => None,
        };
        let dir = self.out.map(|d| self.png_directory(d));
        let outputs: Vec<String> = [apng_name, gif_name].into_iter().flatten().collect();
        encode_frames(
            frames,
            4 * threads,
            (dir, (apng, gif)),
            &outputs.join(", "),
            || self.worker(),
            |w, t| self.draw(w, t),
            |_| self.bar.inc(1),
        )?;
        // The writers borrowed the files until here.
        for file in [apng_file, gif_file].into_iter().flatten() {
            file.commit()?;
        }
        Ok(())
    }
}

pub fn still(a: &StillArgs) -> anyhow::Result<()> {
    let rig = load_rig(&a.rig)?;
    let clip = choose_clip(&rig, a.clip.as_deref(), &a.rig)?;
    let one = FrameRange {
        first: a.frame,
        last: a.frame,
    };
    frames_asked(&rig, clip, 1, Some(one), "--frame")?;
    let look = a.look.check()?;
    check_output(&a.out, a.force)?;
    let renderer = look.renderer(&rig, &a.rig, clip)?;
    let pixmap = renderer.frame_pixmap(a.frame).context("rendering")?;
    let png = encode_png(&pixmap, a.png.compression()).context("encoding")?;
    write_file(&a.out, &png, a.force)
}
