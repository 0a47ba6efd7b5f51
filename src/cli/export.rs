//! `export`: a clip's bent frames as SVG documents or JSON geometry, framed as `render` frames
//! them, or as one Lottie animation (JSON, or a dotLottie archive).

use anyhow::Context;
use rayon::prelude::*;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use toonbend::export::{
    GeometryFile, LottieOptions, compare_lottie_json, dotlottie, frame_geometry, frame_svg, lottie_json,
};
use toonbend::render::ClipRenderer;
use toonbend::{ClipId, Rig};

use super::common::{choose_clip, load_rig};
use super::fault::bad_input;
use super::frames::ordered;
use super::look::{LookArgs, frames_asked, progress_bar};
use super::output::{
    FrameRange, PendingFile, check_out_dir, check_output, claim_frame_dir, create_out_dir, write_file,
};
use toonbend::encode::frame_file_name as frame_file;

/// The name of the one file `--single-file` writes.
const SINGLE_FILE: &str = "frames.json";

/// `toonbend export RIG --format svg|json --out DIR`, or `--format lottie -o FILE.json|.lottie`.
#[derive(Debug, clap::Args)]
pub struct ExportArgs {
    /// The rig file (or `builtin:walker`).
    rig: PathBuf,
    /// The clip (default: the rig's first).
    #[arg(long)]
    clip: Option<String>,
    /// `svg`: DIR/frame_0000.svg, ... drawing what the PNG frames show; `json`:
    /// DIR/frame_0000.json, ... with each stroke's bent outline as polygons; `lottie`: one
    /// animation, FILE.json (Lottie) or FILE.lottie (dotLottie) (docs/export.md); `spine`:
    /// DIR/NAME.json, DIR/NAME.atlas and DIR/NAME.png, a Spine 4.2 skeleton whose animations
    /// (every clip, or --clip) play the bent art.
    #[arg(long, value_name = "FORMAT")]
    format: ExportFormat,
    /// The directory for the files (created if absent); for `lottie`, the file.
    #[arg(long, short, value_name = "DIR|FILE")]
    out: PathBuf,
    #[command(flatten)]
    look: LookArgs,
    /// Only these frames, `A..B` inclusive; the files are the same as in a full export.
    #[arg(long, value_name = "A..B", value_parser = super::output::parse_frame_range)]
    frames: Option<FrameRange>,
    /// Play a looping clip N times: frames 0 to N x its length - 1, the later cycles
    /// travelling on.
    #[arg(long, value_name = "N", default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=1_000_000))]
    cycles: u32,
    /// JSON only: every frame in one file, DIR/frames.json.
    #[arg(long)]
    single_file: bool,
    #[command(flatten)]
    lottie: LottieArgs,
    /// Write into a directory that is not empty, replacing files of the same name.
    #[arg(long)]
    force: bool,
    /// No progress bar.
    #[arg(long, short)]
    quiet: bool,
}

/// What only `--format lottie` takes.
#[derive(Debug, clap::Args)]
struct LottieArgs {
    /// Lottie: the largest distance in pixels between a fitted cubic and the bent curve.
    #[arg(long, value_name = "PX", default_value_t = 0.25)]
    tolerance: f32,
    /// Lottie: hold each frame until the next (exact frames) instead of linear keys.
    #[arg(long)]
    hold_keys: bool,
    /// Lottie: the character alone, without the background, ground and shadows layers.
    #[arg(long)]
    no_stage: bool,
    /// Lottie: the straight and the bent clip side by side in one composition (Figure 3).
    #[arg(long)]
    compare: bool,
}

impl LottieArgs {
    /// The flags given, by name, for a format that does not take them.
    fn given(&self) -> Option<&'static str> {
        [
            (self.tolerance != 0.25, "--tolerance"),
            (self.hold_keys, "--hold-keys"),
            (self.no_stage, "--no-stage"),
            (self.compare, "--compare"),
        ]
        .into_iter()
        .find_map(|(on, name)| on.then_some(name))
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum ExportFormat {
    Svg,
    Json,
    Lottie,
    Spine,
}

pub fn export(a: &ExportArgs) -> anyhow::Result<()> {
    if a.format == ExportFormat::Spine {
        if let Some(flag) = a.lottie.given() {
            return Err(bad_input(format!("{flag}: only with --format lottie")));
        }
        return super::export_spine::export_spine(
            &a.rig,
            a.clip.as_deref(),
            &a.look,
            a.frames.is_some() || a.cycles != 1,
            a.single_file,
            &a.out,
            a.force,
        );
    }
    let rig = load_rig(&a.rig)?;
    // Every check comes before the first byte is written.
    let clip = choose_clip(&rig, a.clip.as_deref(), &a.rig)?;
    let (frames, range) = frames_asked(&rig, clip, a.cycles, a.frames, "--frames")?;
    if a.format == ExportFormat::Lottie {
        return export_lottie(a, &rig, clip, range);
    }
    if let Some(flag) = a.lottie.given() {
        return Err(bad_input(format!("{flag}: only with --format lottie")));
    }
    if a.single_file && a.format != ExportFormat::Json {
        return Err(bad_input(
            "--single-file: only with --format json (SVG is one document per frame)",
        ));
    }
    if a.format == ExportFormat::Json && a.look.overlays().any() {
        return Err(bad_input(
            "--overlay, --motion-lines: JSON geometry holds the strokes alone, not what is drawn over \
             them; use --format svg to export the overlays",
        ));
    }
    let look = a.look.check()?;
    check_out_dir(&a.out, a.force)?;
    if a.single_file && a.out.is_dir() {
        check_output(&a.out.join(SINGLE_FILE), a.force)?;
    }
    let renderer = look.renderer(&rig, &a.rig, clip)?;
    let ext = match a.format {
        ExportFormat::Svg => "svg",
        ExportFormat::Json => "json",
        ExportFormat::Lottie | ExportFormat::Spine => {
            unreachable!("a Lottie or Spine export is written above")
        }
    };
    create_out_dir(&a.out)?;
    let _lock = if a.single_file {
        claim_frame_dir(&a.out, false, a.force, std::iter::once(a.out.join(SINGLE_FILE)))?
    } else {
        let names = (range.first..=range.last).map(|t| a.out.join(frame_file(t, frames, ext)));
        claim_frame_dir(&a.out, a.frames.is_some(), a.force, names)?
    };

    let bar = progress_bar(a.quiet, (range.last - range.first + 1) as u64);
    if a.single_file {
        single_file(&renderer, &a.out.join(SINGLE_FILE), range, a.force, &bar)?;
    } else {
        (range.first..=range.last)
            .into_par_iter()
            .try_for_each(|t| -> anyhow::Result<()> {
                let bytes = match a.format {
                    ExportFormat::Svg => frame_svg(&renderer, t).context("exporting")?.into_bytes(),
                    ExportFormat::Json => {
                        let mut file = GeometryFile::new(&renderer);
                        file.frames
                            .push(frame_geometry(&renderer, t).context("exporting")?);
                        serde_json::to_vec(&file).context("encoding JSON")?
                    }
                    ExportFormat::Lottie | ExportFormat::Spine => {
                        unreachable!("a Lottie or Spine export is written above")
                    }
                };
                write_file(&a.out.join(frame_file(t, frames, ext)), &bytes, a.force)?;
                bar.inc(1);
                Ok(())
            })?;
    }
    bar.finish_and_clear();
    Ok(())
}

/// `--single-file`: the [`GeometryFile`] of every frame of `range`, streamed: frames are made
/// in parallel a window at a time and written in order, so memory does not grow with the
/// clip. The bytes are those of `serde_json::to_vec` of the whole file.
fn single_file(
    renderer: &ClipRenderer<'_>,
    path: &Path,
    range: FrameRange,
    force: bool,
    bar: &indicatif::ProgressBar,
) -> anyhow::Result<()> {
    let shown = path.display().to_string();
    let cannot_write = || format!("{shown}: cannot write");
    // The file's fields with no frames; `frames` comes last, so the text ends `[]}`: the
    // frames go between its brackets.
    let head = serde_json::to_string(&GeometryFile::new(renderer)).context("encoding JSON")?;
    let head = head
        .strip_suffix("]}")
        .context("encoding JSON: the geometry file does not end with its frames")?;
    let mut file = PendingFile::create(path, force)?;
    file.writer()
        .write_all(head.as_bytes())
        .with_context(cannot_write)?;
    let window = 4 * rayon::current_num_threads();
    ordered(
        range.first..range.last + 1,
        window,
        || Ok(()),
        |(), t| frame_geometry(renderer, t).context("exporting"),
        |t, geometry| {
            let out = file.writer();
            if t > range.first {
                out.write_all(b",").with_context(cannot_write)?;
            }
            serde_json::to_writer(&mut *out, &geometry).with_context(cannot_write)?;
            bar.inc(1);
            Ok(())
        },
    )?;
    file.writer().write_all(b"]}").with_context(cannot_write)?;
    file.commit()
}

/// `--format lottie`: one file, written whole or not at all.
fn export_lottie(a: &ExportArgs, rig: &Rig, clip: ClipId, range: FrameRange) -> anyhow::Result<()> {
    let ext = a
        .out
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let zipped = match ext.as_deref() {
        Some("json") => false,
        Some("lottie") => true,
        _ => {
            return Err(bad_input(format!(
                "{}: expected a file name ending in .json (Lottie) or .lottie (dotLottie)",
                a.out.display()
            )));
        }
    };
    if a.single_file {
        return Err(bad_input(
            "--single-file: only with --format json (a Lottie animation is one file)",
        ));
    }
    let look = a.look.check()?;
    if a.lottie.compare && look.options.straight {
        return Err(bad_input(
            "--compare draws the clip straight beside it bent: leave out --straight",
        ));
    }
    let lottie = LottieOptions {
        tolerance_px: a.lottie.tolerance,
        hold_keys: a.lottie.hold_keys,
        stage: !a.lottie.no_stage,
    };
    if !(lottie.tolerance_px.is_finite() && (0.01..=10.0).contains(&lottie.tolerance_px)) {
        return Err(bad_input(format!(
            "--tolerance {}: expected a distance in pixels from 0.01 to 10",
            a.lottie.tolerance
        )));
    }
    check_output(&a.out, a.force)?;
    let bent = look.renderer(rig, &a.rig, clip)?;
    let frames = range.first..range.last + 1;
    let json = if a.lottie.compare {
        let straight_options = toonbend::SolveOptions {
            straight: true,
            ..look.options
        };
        let straight = ClipRenderer::new(rig, clip, &straight_options, &look.settings)
            .map_err(|e| bad_input(format!("{}: {e}", a.rig.display())))?;
        compare_lottie_json(&straight, &bent, frames, &lottie)
    } else {
        lottie_json(&bent, frames, &lottie)
    }
    .context("exporting")?;
    let bytes = if zipped {
        let id: String = rig
            .clip(clip)
            .name()
            .chars()
            .map(|c| {
                if c.is_ascii_alphanumeric() || c == '-' {
                    c
                } else {
                    '_'
                }
            })
            .collect();
        dotlottie(&id, json.as_bytes())
    } else {
        json.into_bytes()
    };
    write_file(&a.out, &bytes, a.force)
}
