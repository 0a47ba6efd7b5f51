//! `compare`, `sweep` and `demo`: the paper's Figures 3, 8, 9 and 10 from a rig.

use std::path::{Path, PathBuf};

use anyhow::Context;
use toonbend::encode::{EncodeError, PngCompression, encode_png};
use toonbend::figure::{self, FigureError, SheetLayout, SheetStyle};
use toonbend::{ClipId, Rig, Smoothing, SolveOptions};

use super::common::{BendFlags, choose_clip, load_rig};
use super::fault::bad_input;
use super::hose_flags::{HoseLength, hose_cells};
use super::messages::Said;
use super::output::{Size, check_extension, check_output, parse_size, write_file};

/// `toonbend compare RIG -o FILE.png [--gif FILE.gif]`.
#[derive(Debug, clap::Args)]
pub struct CompareArgs {
    /// The rig file (or `builtin:walker`).
    rig: PathBuf,
    /// The clip (default: the rig's first).
    #[arg(long)]
    clip: Option<String>,
    /// The sheet: straight row above bent row.
    #[arg(short, long, value_name = "FILE.png")]
    output: PathBuf,
    /// Also write the two side by side over the whole cycle, as a looping GIF.
    #[arg(long, value_name = "FILE.gif")]
    gif: Option<PathBuf>,
    /// Frames in the sheet, evenly spaced over one cycle.
    #[arg(long, default_value_t = 10)]
    count: usize,
    /// Frames in one row of the sheet: more wrap into a further band of rows below (default:
    /// every frame in one row).
    #[arg(long, value_name = "N")]
    per_row: Option<usize>,
    /// A row drawn with the paper's exact method (`--smoothing paper --end-art rigid`) between
    /// the straight row and the bent one.
    #[arg(long)]
    paper_row: bool,
    /// A faint ghost of the straight limbs behind the bent ones, in each bent row of the sheet.
    #[arg(long)]
    ghost: bool,
    /// The size of one cell (one frame) in the sheet and the GIF. Default: a sheet 1600 px wide
    /// and GIF cells of 256x320.
    #[arg(long, value_name = "WxH", value_parser = parse_size)]
    size: Option<Size>,
    /// Replace output files that exist.
    #[arg(long)]
    force: bool,
    #[command(flatten)]
    bend: BendFlags,
}

/// `toonbend sweep RIG --frame N --b-max 15,30,60 -o FILE.png`.
#[derive(Debug, clap::Args)]
pub struct SweepArgs {
    /// The rig file (or `builtin:walker`).
    rig: PathBuf,
    /// The clip (default: the rig's first).
    #[arg(long)]
    clip: Option<String>,
    /// The frame to draw.
    #[arg(long)]
    frame: usize,
    /// The largest bends to compare, degrees, comma separated.
    #[arg(
        long,
        value_name = "DEG,...",
        value_delimiter = ',',
        default_value = "15,30,60"
    )]
    b_max: Vec<f32>,
    /// Compare hose roundnesses instead (0 to 1, comma separated): the rig's hoses, or every
    /// limb chain made a hose when the rig has none.
    #[arg(
        long,
        value_name = "R,...",
        value_delimiter = ',',
        conflicts_with = "hose_length"
    )]
    roundness: Vec<f32>,
    /// Compare hose lengths instead (rig units, or `auto`, comma separated), as `--roundness`.
    #[arg(long, value_name = "L,...", value_delimiter = ',')]
    hose_length: Vec<HoseLength>,
    /// The image to write.
    #[arg(short, long, value_name = "FILE.png")]
    output: PathBuf,
    /// The size of one cell. Default: an image 1600 px wide.
    #[arg(long, value_name = "WxH", value_parser = parse_size)]
    size: Option<Size>,
    /// Replace the output file if it exists.
    #[arg(long)]
    force: bool,
}

/// The default size of one cell of the animated comparison.
pub(super) const GIF_CELL: Size = Size {
    width: 256,
    height: 320,
};

/// A sheet style whose cells come out `cell` (for `columns` frames), or the default 1600 wide.
fn style_for(columns: usize, cell: Option<Size>, sweep: bool) -> anyhow::Result<SheetStyle> {
    let Some(cell) = cell else {
        return Ok(SheetStyle::default());
    };
    let cell_w = |width: u32| -> Option<u32> {
        let mut style = SheetStyle::for_width(width);
        style.cell_aspect = cell.height as f32 / cell.width as f32;
        if sweep {
            figure::SweepLayout::new(columns, &style).ok().map(|l| l.cell_w)
        } else {
            SheetLayout::new(columns, &style).ok().map(|l| l.cell_w)
        }
    };
    // The cell width grows with the sheet's: search the sheet width that gives the cell's.
    let (mut lo, mut hi) = (64u32, 16_384u32);
    while lo < hi {
        let mid = (lo + hi) / 2;
        match cell_w(mid) {
            Some(w) if w >= cell.width => hi = mid,
            _ => lo = mid + 1,
        }
    }
    if cell_w(lo).is_none_or(|w| w < cell.width) {
        return Err(bad_input(format!(
            "--size {}x{}: {columns} cells that size do not fit in a 16384 px image",
            cell.width, cell.height
        )));
    }
    let mut style = SheetStyle::for_width(lo);
    style.cell_aspect = cell.height as f32 / cell.width as f32;
    Ok(style)
}

/// A figure error as the CLI reports it: a size that does not fit is the user's.
pub(super) fn figure_error(e: FigureError, what: &str) -> anyhow::Error {
    match e {
        FigureError::BadSize { .. } | FigureError::BadAngle(_) | FigureError::Empty(_) => {
            bad_input(format!("{what}: {e}"))
        }
        FigureError::Encode(e @ (EncodeError::BadSize { .. } | EncodeError::Empty(_))) => {
            bad_input(format!("{what}: {e}"))
        }
        other => anyhow::Error::new(other).context(format!("cannot draw {what}")),
    }
}

pub fn compare(a: &CompareArgs) -> anyhow::Result<()> {
    check_extension(&a.output, "png")?;
    check_output(&a.output, a.force)?;
    if let Some(gif) = &a.gif {
        check_extension(gif, "gif")?;
        check_output(gif, a.force)?;
    }
    if a.count == 0 {
        return Err(bad_input("--count must be at least 1"));
    }
    let rig = load_rig(&a.rig)?;
    let clip = choose_clip(&rig, a.clip.as_deref(), &a.rig)?;
    if a.per_row == Some(0) {
        return Err(bad_input("--per-row must be at least 1"));
    }
    let options = a.bend.options()?;
    let jobs = Jobs {
        rig: &rig,
        clip,
        options,
        force: a.force,
    };
    let look = SheetLook {
        count: a.count,
        per_row: a.per_row.unwrap_or(0),
        paper_row: a.paper_row,
        ghost: a.ghost,
    };
    let mut said = Said::default();
    jobs.sheet(&a.output, &look, a.size)?;
    said.line(format_args!("wrote {}", a.output.display()));
    if let Some(gif) = &a.gif {
        jobs.gif(gif, a.size.unwrap_or(GIF_CELL))?;
        said.line(format_args!("wrote {}", gif.display()));
    }
    said.finish()
}

/// Most `--b-max` values of a sweep: a column each, and past this many the cells of a sheet
/// of the default width are too narrow to show a bend.
const MAX_SWEEP_VALUES: usize = 32;

pub fn sweep(a: &SweepArgs) -> anyhow::Result<()> {
    check_extension(&a.output, "png")?;
    check_output(&a.output, a.force)?;
    if a.b_max.is_empty() {
        return Err(bad_input("--b-max needs at least one value"));
    }
    if a.b_max.len() > MAX_SWEEP_VALUES {
        return Err(bad_input(format!(
            "--b-max: at most {MAX_SWEEP_VALUES} values (each is a column of the sheet), found {}",
            a.b_max.len()
        )));
    }
    let rig = load_rig(&a.rig)?;
    let clip = choose_clip(&rig, a.clip.as_deref(), &a.rig)?;
    let frames = rig.clip(clip).frames() as usize;
    if a.frame >= frames {
        return Err(bad_input(format!(
            "--frame {} is outside clip \"{}\" (frames 0 to {})",
            a.frame,
            rig.clip(clip).name(),
            frames - 1
        )));
    }
    let jobs = Jobs {
        rig: &rig,
        clip,
        options: SolveOptions::default(),
        force: a.force,
    };
    if a.roundness.is_empty() && a.hose_length.is_empty() {
        jobs.sweep(&a.output, a.frame, &a.b_max, a.size)?;
    } else {
        jobs.hose_sweep(
            &a.output,
            a.frame,
            &hose_cells(&rig, &a.roundness, &a.hose_length)?,
            a.size,
        )?;
    }
    let mut said = Said::default();
    said.line(format_args!("wrote {}", a.output.display()));
    said.finish()
}

/// What a comparison sheet shows, beside its bends.
pub(super) struct SheetLook {
    /// Frames, evenly spaced over a cycle.
    pub(super) count: usize,
    /// Frames per row (0: all in one).
    pub(super) per_row: usize,
    /// A row of the paper's exact method between the straight row and the bent one.
    pub(super) paper_row: bool,
    /// Ghosts of the straight limbs in the bent rows.
    pub(super) ghost: bool,
}

/// The paper's exact method: its smoothing, the art at a limb's end carried rigidly.
pub(super) fn papers_method() -> SolveOptions {
    SolveOptions {
        smoothing: Some(Smoothing::Paper),
        follow_ends: false,
        ..SolveOptions::default()
    }
}

/// How a figure's bends are made, for its title: the paper's method, or the smoothing's word.
fn method(options: &SolveOptions, smoothing: Smoothing) -> String {
    if smoothing == Smoothing::Paper && !options.follow_ends {
        "the paper\u{2019}s method".to_string()
    } else {
        format!("{smoothing} smoothing")
    }
}

/// The figures of one clip, written where asked.
pub(super) struct Jobs<'a> {
    pub(super) rig: &'a Rig,
    pub(super) clip: ClipId,
    pub(super) options: SolveOptions,
    pub(super) force: bool,
}

impl Jobs<'_> {
    pub(super) fn sheet(&self, path: &Path, look: &SheetLook, cell: Option<Size>) -> anyhow::Result<()> {
        let n = look.count.min(self.rig.clip(self.clip).frames() as usize);
        let per_row = if look.per_row == 0 { n } else { look.per_row.min(n) };
        let mut style = style_for(per_row, cell, false)?;
        style.per_band = per_row;
        // The bent row says which smoothing it is drawn with when the paper's is beside it.
        let smoothing = self.options.smoothing.unwrap_or(self.rig.global_bend().smoothing);
        let mut rows = vec![figure::SheetRow::straight(&self.options)];
        let what = if look.paper_row {
            rows.push(figure::SheetRow::new("paper", &papers_method()).with_ghost(look.ghost));
            rows.push(figure::SheetRow::new(&smoothing.to_string(), &self.options).with_ghost(look.ghost));
            format!("straight, bent by the paper\u{2019}s method and by {smoothing} smoothing")
        } else {
            rows.push(figure::SheetRow::new("bent", &self.options).with_ghost(look.ghost));
            format!("straight and bent ({})", method(&self.options, smoothing))
        };
        style.title = Some(format!(
            "{}: \u{201c}{}\u{201d} {what}",
            self.rig.name().unwrap_or("rig"),
            self.rig.clip(self.clip).name()
        ));
        let sheet = figure::comparison_rows(self.rig, self.clip, &rows, look.count, &style)
            .map_err(|e| figure_error(e, "the comparison sheet"))?;
        self.write_png(path, &sheet)
    }

    pub(super) fn gif(&self, path: &Path, cell: Size) -> anyhow::Result<()> {
        let bytes = figure::comparison_gif(
            self.rig,
            self.clip,
            &self.options,
            cell.width,
            cell.height,
            Vec::new(),
        )
        .map_err(|e| figure_error(e, "the animated comparison"))?;
        write_file(path, &bytes, self.force)
    }

    pub(super) fn sweep(
        &self,
        path: &Path,
        frame: usize,
        b_max: &[f32],
        cell: Option<Size>,
    ) -> anyhow::Result<()> {
        let mut style = style_for(b_max.len(), cell, true)?;
        let smoothing = self.options.smoothing.unwrap_or(self.rig.global_bend().smoothing);
        style.title = Some(format!(
            "{}: \u{201c}{}\u{201d} frame {frame} at several largest bends ({})",
            self.rig.name().unwrap_or("rig"),
            self.rig.clip(self.clip).name(),
            method(&self.options, smoothing)
        ));
        let sheet = figure::bmax_sweep(self.rig, self.clip, frame, &self.options, b_max, &style)
            .map_err(|e| figure_error(e, "the sweep"))?;
        self.write_png(path, &sheet)
    }

    fn hose_sweep(
        &self,
        path: &Path,
        frame: usize,
        cells: &[(String, SolveOptions)],
        cell: Option<Size>,
    ) -> anyhow::Result<()> {
        let mut style = style_for(cells.len(), cell, true)?;
        style.title = Some(format!(
            "{}: \u{201c}{}\u{201d} frame {frame}, rubber hoses",
            self.rig.name().unwrap_or("rig"),
            self.rig.clip(self.clip).name(),
        ));
        let sheet = figure::option_sweep(self.rig, self.clip, frame, cells, &style)
            .map_err(|e| figure_error(e, "the sweep"))?;
        self.write_png(path, &sheet)
    }

    /// The bent clip as a Lottie animation at 512x512, one cycle.
    pub(super) fn lottie(&self, path: &Path) -> anyhow::Result<()> {
        let settings = toonbend::render::RenderSettings::default();
        let renderer = toonbend::render::ClipRenderer::new(self.rig, self.clip, &self.options, &settings)
            .map_err(|e| anyhow::Error::new(e).context("the Lottie walk"))?;
        let frames = 0..renderer.frames();
        let json =
            toonbend::export::lottie_json(&renderer, frames, &toonbend::export::LottieOptions::default())
                .map_err(|e| anyhow::Error::new(e).context("the Lottie walk"))?;
        write_file(path, json.as_bytes(), self.force)
    }

    fn write_png(&self, path: &Path, pixmap: &tiny_skia::Pixmap) -> anyhow::Result<()> {
        let png = encode_png(pixmap, PngCompression::default())
            .with_context(|| format!("{}: cannot encode", path.display()))?;
        write_file(path, &png, self.force)
    }
}
