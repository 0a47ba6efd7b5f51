//! `render` and `still`: PNG frames of a clip, bent along their arcs.

use anyhow::Context;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use toonbend::render::{ClipRenderer, Framing, PngCompression, RenderSettings, encode_png};
use toonbend::{ClipId, Rig, SolveOptions};

use super::common::{BendFlags, bad_input, choose_clip, load_rig};
use super::output::{FrameRange, Size, atomic_write, check_out_dir, check_output, create_out_dir};

/// `toonbend render RIG --out DIR`.
#[derive(Debug, clap::Args)]
pub struct RenderArgs {
    /// The rig file (or `builtin:walker`).
    rig: PathBuf,
    /// The clip (default: the rig's first).
    #[arg(long)]
    clip: Option<String>,
    /// The directory for frame_0000.png, frame_0001.png, ... (created if absent).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    #[command(flatten)]
    look: LookArgs,
    /// Only these frames, `A..B` inclusive; the files are the same as in a full render.
    #[arg(long, value_name = "A..B", value_parser = super::output::parse_frame_range)]
    frames: Option<FrameRange>,
    /// Write into a directory that is not empty, replacing frames of the same name.
    #[arg(long)]
    force: bool,
    /// No progress bar.
    #[arg(long, short)]
    quiet: bool,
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
    #[arg(long, value_name = "MODE", default_value = "auto")]
    framing: FramingArg,
    #[command(flatten)]
    bend: BendFlags,
    #[command(flatten)]
    overlay: super::beyond::OverlayArgs,
}

#[derive(Debug, Clone, Copy, clap::ValueEnum)]
enum FramingArg {
    Auto,
    Fit,
    Follow,
}

impl LookArgs {
    pub(super) fn options(&self) -> anyhow::Result<SolveOptions> {
        let mut options = self.bend.options()?;
        options.straight = self.straight;
        Ok(options)
    }

    pub(super) fn settings(&self) -> anyhow::Result<RenderSettings> {
        let mut settings = RenderSettings {
            width: self.size.width,
            height: self.size.height,
            framing: match self.framing {
                FramingArg::Auto => Framing::Auto,
                FramingArg::Fit => Framing::Fit,
                FramingArg::Follow => Framing::Follow,
            },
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

pub fn render(a: &RenderArgs) -> anyhow::Result<()> {
    let rig = load_rig(&a.rig)?;
    // Every check comes before the first byte is written.
    let clip = choose_clip(&rig, a.clip.as_deref(), &a.rig)?;
    let frames = rig.clip(clip).frames() as usize;
    let range = frame_range(&rig, clip, a.frames)?;
    a.look.options()?;
    a.look.settings()?;
    check_out_dir(&a.out, a.force)?;
    let renderer = renderer(&rig, &a.rig, a.clip.as_deref(), &a.look)?;
    create_out_dir(&a.out)?;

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
    (range.first..=range.last)
        .into_par_iter()
        .try_for_each(|t| -> anyhow::Result<()> {
            let pixmap = renderer.frame_pixmap(t).context("rendering")?;
            let png = encode_png(&pixmap, PngCompression::Fast).context("encoding")?;
            atomic_write(&a.out.join(frame_name(t, frames)), &png)?;
            bar.inc(1);
            Ok(())
        })?;
    bar.finish_and_clear();
    Ok(())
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
    let png = encode_png(&pixmap, PngCompression::Fast).context("encoding")?;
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
