//! `compare`, `sweep` and `demo`: the paper's Figures 3, 8, 9 and 10 from a rig.

use std::path::{Path, PathBuf};

use anyhow::Context;
use toonbend::encode::{EncodeError, PngCompression, encode_png};
use toonbend::figure::{self, CurvePlot, FigureError, SheetLayout, SheetStyle};
use toonbend::{ClipBends, ClipId, Rig, SolveOptions};

use super::common::{BUILTIN_WALKER, BendFlags, bad_input, choose_clip, load_rig};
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

/// `toonbend demo --out DIR`.
#[derive(Debug, clap::Args)]
pub struct DemoArgs {
    /// The directory to write the figures into (created if missing).
    #[arg(long, value_name = "DIR")]
    out: PathBuf,
    /// Replace figures that exist.
    #[arg(long)]
    force: bool,
}

/// The default size of one cell of the animated comparison.
const GIF_CELL: Size = Size {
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
fn figure_error(e: FigureError, what: &str) -> anyhow::Error {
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
    let options = a.bend.options()?;
    let jobs = Jobs {
        rig: &rig,
        clip,
        options,
        force: a.force,
    };
    jobs.sheet(&a.output, a.count, a.size)?;
    if let Some(gif) = &a.gif {
        jobs.gif(gif, a.size.unwrap_or(GIF_CELL))?;
    }
    Ok(())
}

pub fn sweep(a: &SweepArgs) -> anyhow::Result<()> {
    check_extension(&a.output, "png")?;
    check_output(&a.output, a.force)?;
    if a.b_max.is_empty() {
        return Err(bad_input("--b-max needs at least one value"));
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
    jobs.sweep(&a.output, a.frame, &a.b_max, a.size)
}

/// The figures of one clip, written where asked.
struct Jobs<'a> {
    rig: &'a Rig,
    clip: ClipId,
    options: SolveOptions,
    force: bool,
}

impl Jobs<'_> {
    fn sheet(&self, path: &Path, count: usize, cell: Option<Size>) -> anyhow::Result<()> {
        let n = count.min(self.rig.clip(self.clip).frames() as usize);
        let mut style = style_for(n, cell, false)?;
        style.title = Some(format!(
            "{}: \u{201c}{}\u{201d} straight and bent",
            self.rig.name().unwrap_or("rig"),
            self.rig.clip(self.clip).name()
        ));
        let sheet = figure::comparison_sheet(self.rig, self.clip, &self.options, count, &style)
            .map_err(|e| figure_error(e, "the comparison sheet"))?;
        self.write_png(path, &sheet)
    }

    fn gif(&self, path: &Path, cell: Size) -> anyhow::Result<()> {
        let bytes = figure::comparison_gif(
            self.rig,
            self.clip,
            &self.options,
            cell.width,
            cell.height,
            Vec::new(),
        )
        .map_err(|e| figure_error(e, "the animated comparison"))?;
        write_file(path, &bytes, self.force)?;
        println!("wrote {}", path.display());
        Ok(())
    }

    fn sweep(&self, path: &Path, frame: usize, b_max: &[f32], cell: Option<Size>) -> anyhow::Result<()> {
        let mut style = style_for(b_max.len(), cell, true)?;
        style.title = Some(format!(
            "{}: \u{201c}{}\u{201d} frame {frame} at several largest bends",
            self.rig.name().unwrap_or("rig"),
            self.rig.clip(self.clip).name()
        ));
        let sheet = figure::bmax_sweep(self.rig, self.clip, frame, &self.options, b_max, &style)
            .map_err(|e| figure_error(e, "the sweep"))?;
        self.write_png(path, &sheet)
    }

    fn write_png(&self, path: &Path, pixmap: &tiny_skia::Pixmap) -> anyhow::Result<()> {
        let png = encode_png(pixmap, PngCompression::default())
            .with_context(|| format!("{}: cannot encode", path.display()))?;
        write_file(path, &png, self.force)?;
        println!("wrote {}", path.display());
        Ok(())
    }
}

/// The frame of `clip` whose bends are largest in sum: where a sweep shows most.
fn liveliest_frame(rig: &Rig, clip: ClipId) -> usize {
    let bends = ClipBends::solve(rig, clip, &SolveOptions::default());
    (0..bends.frames())
        .max_by(|&a, &b| {
            let sum = |t: usize| bends.bones().iter().map(|&k| bends.bend(t, k).abs()).sum::<f32>();
            sum(a).total_cmp(&sum(b))
        })
        .unwrap_or(0)
}

/// The files `demo` writes.
const DEMO_FILES: [&str; 5] = [
    "walk_compare.png",
    "walk_compare.gif",
    "run_compare.png",
    "bend_curves.png",
    "bmax_sweep.png",
];

pub fn demo(a: &DemoArgs) -> anyhow::Result<()> {
    if a.out.exists() && !a.out.is_dir() {
        return Err(bad_input(format!(
            "{}: exists and is not a directory",
            a.out.display()
        )));
    }
    // Every check before the first byte: the directory, then each file.
    if a.out.is_dir() {
        for name in DEMO_FILES {
            check_output(&a.out.join(name), a.force)?;
        }
    }
    let rig =
        Rig::from_json(BUILTIN_WALKER).map_err(|e| anyhow::Error::new(e).context("the built-in walker"))?;
    let clip = |name: &str| {
        rig.clip_id(name)
            .ok_or_else(|| anyhow::anyhow!("the built-in walker has no clip \"{name}\""))
    };
    let (walk, run) = (clip("walk")?, clip("run")?);
    std::fs::create_dir_all(&a.out)
        .map_err(|e| anyhow::Error::new(e).context(format!("{}: cannot create", a.out.display())))?;
    let path = |name: &str| a.out.join(name);
    let jobs = |clip| Jobs {
        rig: &rig,
        clip,
        options: SolveOptions::default(),
        force: a.force,
    };
    jobs(walk).sheet(&path(DEMO_FILES[0]), 10, None)?;
    jobs(walk).gif(&path(DEMO_FILES[1]), GIF_CELL)?;
    jobs(run).sheet(&path(DEMO_FILES[2]), 8, None)?;
    let curves = figure::plot_curves(&CurvePlot::default()).map_err(|e| figure_error(e, "the curves"))?;
    let curves = encode_png(&curves, PngCompression::default()).context("encoding the curves")?;
    write_file(&path(DEMO_FILES[3]), &curves, a.force)?;
    println!("wrote {}", path(DEMO_FILES[3]).display());
    let frame = liveliest_frame(&rig, walk);
    jobs(walk).sweep(&path(DEMO_FILES[4]), frame, &[0.0, 30.0, 60.0, 120.0], None)?;
    Ok(())
}
