//! `export`: a clip's bent frames as SVG documents or JSON geometry, framed as `render` frames
//! them.

use anyhow::Context;
use rayon::prelude::*;
use std::path::PathBuf;

use toonbend::export::{GeometryFile, frame_geometry, frame_svg};

use super::common::{choose_clip, load_rig};
use super::fault::bad_input;
use super::look::{LookArgs, frames_asked, progress_bar};
use super::output::{FrameRange, atomic_write, check_out_dir, check_output, create_out_dir};
use toonbend::encode::frame_file_name as frame_file;

/// The name of the one file `--single-file` writes.
const SINGLE_FILE: &str = "frames.json";

/// `toonbend export RIG --format svg|json --out DIR`.
#[derive(Debug, clap::Args)]
pub struct ExportArgs {
    /// The rig file (or `builtin:walker`).
    rig: PathBuf,
    /// The clip (default: the rig's first).
    #[arg(long)]
    clip: Option<String>,
    /// `svg`: DIR/frame_0000.svg, ... drawing what the PNG frames show; `json`:
    /// DIR/frame_0000.json, ... with each stroke's bent outline as polygons (docs/export.md).
    #[arg(long, value_name = "FORMAT")]
    format: ExportFormat,
    /// The directory for the files (created if absent).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    #[command(flatten)]
    look: LookArgs,
    /// Only these frames, `A..B` inclusive; the files are the same as in a full export.
    #[arg(long, value_name = "A..B", value_parser = super::output::parse_frame_range)]
    frames: Option<FrameRange>,
    /// JSON only: every frame in one file, DIR/frames.json.
    #[arg(long)]
    single_file: bool,
    /// Write into a directory that is not empty, replacing files of the same name.
    #[arg(long)]
    force: bool,
    /// No progress bar.
    #[arg(long, short)]
    quiet: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum ExportFormat {
    Svg,
    Json,
}

pub fn export(a: &ExportArgs) -> anyhow::Result<()> {
    let rig = load_rig(&a.rig)?;
    // Every check comes before the first byte is written.
    let clip = choose_clip(&rig, a.clip.as_deref(), &a.rig)?;
    let (frames, range) = frames_asked(&rig, clip, 1, a.frames, "--frames")?;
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
    create_out_dir(&a.out)?;

    let bar = progress_bar(a.quiet, (range.last - range.first + 1) as u64);
    let ext = match a.format {
        ExportFormat::Svg => "svg",
        ExportFormat::Json => "json",
    };
    if a.single_file {
        let mut file = GeometryFile::new(&renderer);
        file.frames = (range.first..=range.last)
            .into_par_iter()
            .map(|t| {
                let g = frame_geometry(&renderer, t).context("exporting");
                bar.inc(1);
                g
            })
            .collect::<anyhow::Result<_>>()?;
        let bytes = serde_json::to_vec(&file).context("encoding JSON")?;
        atomic_write(&a.out.join(SINGLE_FILE), &bytes)?;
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
                };
                atomic_write(&a.out.join(frame_file(t, frames, ext)), &bytes)?;
                bar.inc(1);
                Ok(())
            })?;
    }
    bar.finish_and_clear();
    Ok(())
}
