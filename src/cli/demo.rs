//! `toonbend demo`: the walk-cycle comparison and the paper's other figures, from the
//! built-in walker, into one directory.

use std::path::PathBuf;

use anyhow::Context;
use toonbend::encode::{PngCompression, encode_png};
use toonbend::figure::{self, CurvePlot};
use toonbend::{ClipBends, ClipId, Rig, SolveOptions};

use super::common::BUILTIN_WALKER;
use super::fault::bad_input;
use super::figures::{GIF_CELL, Jobs, SheetLook, figure_error, papers_method};
use super::messages::Said;
use super::output::{check_output, write_file};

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

/// The frame of `clip` whose bends are largest in sum: where a sweep shows most.
fn liveliest_frame(rig: &Rig, clip: ClipId) -> usize {
    let bends = ClipBends::solve(rig, clip, &papers_method());
    (0..bends.frames())
        .max_by(|&a, &b| {
            let sum = |t: usize| bends.bones().iter().map(|&k| bends.bend(t, k).abs()).sum::<f32>();
            sum(a).total_cmp(&sum(b))
        })
        .unwrap_or(0)
}

/// The files `demo` writes.
const DEMO_FILES: [&str; 6] = [
    "walk_compare.png",
    "walk_compare.gif",
    "run_compare.png",
    "bend_curves.png",
    "bmax_sweep.png",
    "walk_bent.lottie.json",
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
    // Figure 3 as the README shows it: the straight walk, the paper's method and the default,
    // large enough to read at a glance, with the straight limbs ghosted behind the bent ones.
    let look = |count, per_row| SheetLook {
        count,
        per_row,
        paper_row: true,
        ghost: true,
    };
    let mut said = Said::default();
    let mut wrote = |i: usize| said.line(format_args!("wrote {}", path(DEMO_FILES[i]).display()));
    jobs(walk).sheet(&path(DEMO_FILES[0]), &look(10, 5), None)?;
    wrote(0);
    jobs(walk).gif(&path(DEMO_FILES[1]), GIF_CELL)?;
    wrote(1);
    jobs(run).sheet(&path(DEMO_FILES[2]), &look(8, 8), None)?;
    wrote(2);
    let curves = figure::plot_curves(&CurvePlot::default()).map_err(|e| figure_error(e, "the curves"))?;
    let curves = encode_png(&curves, PngCompression::default()).context("encoding the curves")?;
    write_file(&path(DEMO_FILES[3]), &curves, a.force)?;
    wrote(3);
    // Figure 9 recreates the paper's: its method.
    let frame = liveliest_frame(&rig, walk);
    let paper = Jobs {
        options: papers_method(),
        ..jobs(walk)
    };
    paper.sweep(&path(DEMO_FILES[4]), frame, &[0.0, 30.0, 60.0, 120.0], None)?;
    wrote(4);
    jobs(walk).lottie(&path(DEMO_FILES[5]))?;
    wrote(5);
    said.finish()
}
