//! What the commands that draw share, checked once before any work: the look (bends, canvas,
//! camera, overlays) as solve options and render settings, the frames asked for against the
//! clip, and the progress bar.

use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::path::Path;

use toonbend::render::{ClipRenderer, Framing, MAX_LOOPED_FRAME, RenderSettings};
use toonbend::{ClipId, Rig, SolveOptions};

use super::beyond::OverlayArgs;
use super::common::BendFlags;
use super::fault::bad_input;
use super::output::{FrameRange, Size};

/// The look flags of the commands that draw: the bends and the canvas.
#[derive(Debug, clap::Args)]
pub struct LookArgs {
    /// Draw every bone straight (every bend 0).
    #[arg(long)]
    straight: bool,
    /// Canvas size in pixels.
    #[arg(long, value_name = "WxH", default_value = "512x512", value_parser = super::output::parse_size)]
    pub size: Size,
    /// Camera: `auto` (follow a travelling root, else fit), `fit`, or `follow`.
    #[arg(long, value_name = "MODE", default_value = "auto", value_parser = super::words::words::<Framing>())]
    framing: Framing,
    #[command(flatten)]
    bend: BendFlags,
    #[command(flatten)]
    overlay: OverlayArgs,
}

/// The look, checked: what a [`ClipRenderer`] is built from.
#[derive(Clone, Debug)]
pub struct Look {
    /// How the clip is solved.
    pub options: SolveOptions,
    /// How it is drawn.
    pub settings: RenderSettings,
}

impl LookArgs {
    /// The overlay flags.
    pub fn overlays(&self) -> &OverlayArgs {
        &self.overlay
    }

    /// Every look flag checked, once.
    pub fn check(&self) -> anyhow::Result<Look> {
        let mut options = self.bend.options()?;
        options.straight = self.straight;
        let mut settings = RenderSettings {
            width: self.size.width,
            height: self.size.height,
            framing: self.framing,
            ..RenderSettings::default()
        };
        settings.check().map_err(|e| bad_input(format!("--size: {e}")))?;
        self.overlay.apply(&mut settings);
        Ok(Look { options, settings })
    }
}

impl Look {
    /// `clip` of `rig` (read from `rig_path`) solved and framed for this look.
    pub fn renderer<'r>(
        &self,
        rig: &'r Rig,
        rig_path: &Path,
        clip: ClipId,
    ) -> anyhow::Result<ClipRenderer<'r>> {
        ClipRenderer::new(rig, clip, &self.options, &self.settings)
            .map_err(|e| bad_input(format!("{}: {e}", rig_path.display())))
    }
}

/// The frames of `clip` played `cycles` times and the part of them `asked` for (all by
/// default), checked with one wording for every command; `flag` is the flag that asked
/// (`--frames`, or `--frame` for one frame).
pub fn frames_asked(
    rig: &Rig,
    clip: ClipId,
    cycles: u32,
    asked: Option<FrameRange>,
    flag: &str,
) -> anyhow::Result<(usize, FrameRange)> {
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
    let range = asked.unwrap_or(FrameRange {
        first: 0,
        last: frames - 1,
    });
    if range.last >= frames {
        let asked = if range.first == range.last {
            range.first.to_string()
        } else {
            format!("{}..{}", range.first, range.last)
        };
        let played = if cycles > 1 {
            format!(" played {cycles} times")
        } else {
            String::new()
        };
        return Err(bad_input(format!(
            "{flag} {asked}: the clip \"{}\"{played} has frames 0 to {}",
            c.name(),
            frames - 1
        )));
    }
    Ok((frames, range))
}

/// A bar of `count` frames on a terminal's stderr; hidden when `quiet` or when stderr is not
/// a terminal (piped output stays clean).
pub fn progress_bar(quiet: bool, count: u64) -> ProgressBar {
    if quiet || !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(count);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} frames, {elapsed} (eta {eta})")
            .expect("a valid template"),
    );
    bar
}
