//! `render` and `still`: PNG frames of a clip, bent along their arcs, on every core; and the
//! same frames as one animated PNG or GIF.

use anyhow::Context;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use toonbend::figure::anim_out::GIF_MAX_FPS;
use toonbend::figure::{ApngWriter, GifOptions, GifWriter};
use toonbend::render::{
    ClipRenderer, FrameWorker, Framing, MAX_LOOPED_FRAME, PngCompression, RenderSettings, encode_png,
};
use toonbend::{ClipId, Rig, SolveOptions};

use super::common::{BendFlags, bad_input, choose_clip, load_rig};
use super::frames::{AnimFrame, GifShare, ordered, pool, thread_count};
use super::output::{
    FrameRange, PendingFile, Size, atomic_write, check_extension, check_out_dir, check_output, create_out_dir,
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
    /// Worker threads (default: every core).
    #[arg(long, value_name = "N", value_parser = parse_threads)]
    threads: Option<usize>,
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
    #[arg(long, value_name = "LEVEL", default_value = "fast")]
    png_compression: PngCompressionArg,
}

#[derive(Debug, Clone, Copy, clap::ValueEnum)]
enum PngCompressionArg {
    Fast,
    Default,
    Best,
}

impl PngArgs {
    /// The encoder setting asked for.
    pub fn compression(&self) -> PngCompression {
        match self.png_compression {
            PngCompressionArg::Fast => PngCompression::Fast,
            PngCompressionArg::Default => PngCompression::Balanced,
            PngCompressionArg::Best => PngCompression::High,
        }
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

/// What the commands that draw share: the bends and the canvas.
#[derive(Debug, clap::Args)]
pub(super) struct LookArgs {
    /// Draw every bone straight (every bend 0).
    #[arg(long)]
    straight: bool,
    /// Canvas size in pixels.
    #[arg(long, value_name = "WxH", default_value = "512x512", value_parser = super::output::parse_size)]
    size: Size,
    /// Camera: `auto` (follow a travelling root, else fit), `fit`, or `follow`.
    #[arg(long, value_name = "MODE", default_value = "auto", value_parser = super::common::words::<Framing>())]
    framing: Framing,
    #[command(flatten)]
    bend: BendFlags,
    #[command(flatten)]
    overlay: super::beyond::OverlayArgs,
}

impl LookArgs {
    /// The overlay flags.
    pub(super) fn overlays(&self) -> &super::beyond::OverlayArgs {
        &self.overlay
    }

    pub(super) fn options(&self) -> anyhow::Result<SolveOptions> {
        let mut options = self.bend.options()?;
        options.straight = self.straight;
        Ok(options)
    }

    pub(super) fn settings(&self) -> anyhow::Result<RenderSettings> {
        let mut settings = RenderSettings {
            width: self.size.width,
            height: self.size.height,
            framing: self.framing,
            ..RenderSettings::default()
        };
        settings.check().map_err(|e| bad_input(format!("--size: {e}")))?;
        self.overlay.apply(&mut settings);
        Ok(settings)
    }
}

/// The file name of a frame: four digits at least, more for clips that need them, so the
/// names of any range are the names of the full render.
fn frame_name(frame: usize, frames: usize) -> String {
    frame_file(frame, frames, "png")
}

/// [`frame_name`] with another extension.
pub(super) fn frame_file(frame: usize, frames: usize, ext: &str) -> String {
    let digits = frames.saturating_sub(1).to_string().len().max(4);
    format!("frame_{frame:0digits$}.{ext}")
}

/// The frames `--frames` asks for (all by default), checked against the clip.
pub(super) fn frame_range(rig: &Rig, clip: ClipId, asked: Option<FrameRange>) -> anyhow::Result<FrameRange> {
    let frames = rig.clip(clip).frames() as usize;
    let range = asked.unwrap_or(FrameRange {
        first: 0,
        last: frames - 1,
    });
    if range.last >= frames {
        return Err(bad_input(format!(
            "--frames {}..{}: the clip \"{}\" has frames 0 to {}",
            range.first,
            range.last,
            rig.clip(clip).name(),
            frames - 1
        )));
    }
    Ok(range)
}

pub(super) fn renderer<'r>(
    rig: &'r Rig,
    rig_path: &Path,
    clip: Option<&str>,
    look: &LookArgs,
) -> anyhow::Result<ClipRenderer<'r>> {
    let clip = choose_clip(rig, clip, rig_path)?;
    let options = look.options()?;
    let settings = look.settings()?;
    ClipRenderer::new(rig, clip, &options, &settings)
        .map_err(|e| bad_input(format!("{}: {e}", rig_path.display())))
}

/// The frames a render draws: the clip's, or `cycles` times as many for a looping clip.
pub(super) fn frames_to_draw(rig: &Rig, clip: ClipId, cycles: u32) -> anyhow::Result<usize> {
    let c = rig.clip(clip);
    if cycles > 1 && !c.looping() {
        return Err(bad_input(format!(
            "--cycles {cycles}: the clip \"{}\" does not loop, so it has one cycle",
            c.name()
        )));
    }
    let frames = c.frames() as usize * cycles as usize;
    if frames > MAX_LOOPED_FRAME {
        return Err(bad_input(format!(
            "--cycles {cycles}: {frames} frames, above the most a render draws ({MAX_LOOPED_FRAME})"
        )));
    }
    Ok(frames)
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

pub fn render(a: &RenderArgs) -> anyhow::Result<()> {
    let rig = load_rig(&a.rig)?;
    // Every check comes before the first byte is written.
    let clip = choose_clip(&rig, a.clip.as_deref(), &a.rig)?;
    let frames = frames_to_draw(&rig, clip, a.cycles)?;
    let range = a.frames.unwrap_or(FrameRange {
        first: 0,
        last: frames - 1,
    });
    if range.last >= frames {
        let cycles = if a.cycles > 1 {
            format!(" played {} times", a.cycles)
        } else {
            String::new()
        };
        return Err(bad_input(format!(
            "--frames {}..{}: the clip \"{}\"{cycles} has frames 0 to {}",
            range.first,
            range.last,
            rig.clip(clip).name(),
            frames - 1
        )));
    }
    a.look.options()?;
    a.look.settings()?;
    if let Some(out) = &a.out {
        check_out_dir(out, a.force)?;
    }
    check_animations(a, &rig)?;
    let renderer = renderer(&rig, &a.rig, a.clip.as_deref(), &a.look)?;
    let threads = thread_count(a.threads);
    let pool = pool(threads)?;
    if let Some(out) = &a.out {
        create_out_dir(out)?;
    }

    let count = (range.last - range.first + 1) as u64;
    let bar = if a.quiet || !std::io::stderr().is_terminal() {
        ProgressBar::hidden()
    } else {
        let bar = ProgressBar::new(count);
        bar.set_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} frames, {elapsed} (eta {eta})")
                .expect("a valid template"),
        );
        bar
    };
    let job = Job {
        renderer: &renderer,
        out: a.out.as_deref(),
        frames,
        compression: a.png.compression(),
        bar: &bar,
    };
    let frames = range.first..range.last + 1;
    if a.apng.is_none() && a.gif.is_none() {
        pool.install(|| job.write_frames(frames))?;
    } else {
        pool.install(|| job.write_animations(frames, threads, a))?;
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
    bar: &'a ProgressBar,
}

impl Job<'_> {
    /// Draws frame `t` with a thread's worker, and writes its PNG file if a directory is set.
    fn draw(&self, w: &mut FrameWorker, t: usize) -> anyhow::Result<()> {
        w.render(self.renderer, t).context("rendering")?;
        if let Some(dir) = self.out {
            let png = w.encode(self.compression).context("encoding")?;
            atomic_write(&dir.join(frame_name(t, self.frames)), png)?;
        }
        Ok(())
    }

    fn worker(&self) -> anyhow::Result<FrameWorker> {
        FrameWorker::new(self.renderer).context("rendering")
    }

    /// PNG files only: every frame on its own, each thread reusing its worker.
    fn write_frames(&self, frames: std::ops::Range<usize>) -> anyhow::Result<()> {
        frames.into_par_iter().try_for_each_init(
            || None,
            |w: &mut Option<FrameWorker>, t| -> anyhow::Result<()> {
                let w = match w {
                    Some(w) => w,
                    None => w.insert(self.worker()?),
                };
                self.draw(w, t)?;
                self.bar.inc(1);
                Ok(())
            },
        )
    }

    /// Animations (and PNG files, if asked): frames drawn in parallel, a few chunks at a time,
    /// and pushed in order to each animation writer.
    fn write_animations(
        &self,
        frames: std::ops::Range<usize>,
        threads: usize,
        a: &RenderArgs,
    ) -> anyhow::Result<()> {
        let (w, h) = (a.look.size.width, a.look.size.height);
        let fps = self.renderer_fps();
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
        let shown = |p: &Option<PathBuf>| p.as_deref().map(|p| p.display().to_string()).unwrap_or_default();
        let (apng_name, gif_name) = (shown(&a.apng), shown(&a.gif));
        let mut apng = match &mut apng_file {
            Some(f) => {
                Some(ApngWriter::new(f.writer(), w, h, fps, count).with_context(|| apng_name.clone())?)
            }
            None => None,
        };
        let mut gif = match &mut gif_file {
            Some(f) => Some(
                GifWriter::new(f.writer(), w, h, fps, GifOptions::default())
                    .with_context(|| gif_name.clone())?,
            ),
            None => None,
        };
        let share = GifShare::default();
        let (keep_pixels, to_gif) = (apng.is_some(), gif.is_some());
        ordered(
            frames,
            4 * threads,
            || Ok((self.worker()?, None)),
            |(w, local), t| {
                self.draw(w, t)?;
                if to_gif {
                    share.prepare(local, &w.pixmap, keep_pixels)
                } else {
                    Ok(AnimFrame {
                        pixmap: Some(w.pixmap.clone()),
                        gif: None,
                    })
                }
            },
            |_, mut frame| {
                if let Some(gif) = &mut gif {
                    share.push(gif, &mut frame).with_context(|| gif_name.clone())?;
                }
                if let (Some(apng), Some(pixmap)) = (&mut apng, &frame.pixmap) {
                    apng.push(pixmap).with_context(|| apng_name.clone())?;
                }
                self.bar.inc(1);
                Ok(())
            },
        )?;
        if let Some(w) = apng.take() {
            w.finish().with_context(|| apng_name.clone())?;
        }
        if let Some(w) = gif.take() {
            w.finish().with_context(|| gif_name.clone())?;
        }
        // The writers borrow the files until here.
        drop((apng, gif));
        for file in [apng_file, gif_file].into_iter().flatten() {
            file.commit()?;
        }
        Ok(())
    }

    fn renderer_fps(&self) -> f32 {
        self.renderer.rig().fps()
    }
}

pub fn still(a: &StillArgs) -> anyhow::Result<()> {
    let rig = load_rig(&a.rig)?;
    let clip = choose_clip(&rig, a.clip.as_deref(), &a.rig)?;
    let frames = rig.clip(clip).frames() as usize;
    if a.frame >= frames {
        return Err(bad_input(format!(
            "--frame {}: the clip \"{}\" has frames 0 to {}",
            a.frame,
            rig.clip(clip).name(),
            frames - 1
        )));
    }
    a.look.options()?;
    a.look.settings()?;
    check_output(&a.out, a.force)?;
    let renderer = renderer(&rig, &a.rig, a.clip.as_deref(), &a.look)?;
    let pixmap = renderer.frame_pixmap(a.frame).context("rendering")?;
    let png = encode_png(&pixmap, a.png.compression()).context("encoding")?;
    atomic_write(&a.out, &png)
}

#[cfg(test)]
mod tests {
    use super::frame_name;

    #[test]
    fn frame_names_have_four_digits_or_as_many_as_the_clip_needs() {
        assert_eq!(frame_name(3, 24), "frame_0003.png");
        assert_eq!(frame_name(3, 10_001), "frame_00003.png");
        assert_eq!(frame_name(9999, 10_000), "frame_9999.png");
    }
}
