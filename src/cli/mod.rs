//! Subcommands of the `toonbend` binary, one module each, and what they share.

mod bench;
mod beyond;
mod common;
mod curves;
mod demo;
mod export;
mod export_spine;
mod fault;
mod figures;
mod frames;
mod hose_flags;
mod import_bvh;
mod import_spine;
mod input;
mod inspect;
mod look;
mod messages;
mod output;
mod preview;
mod render;
mod temp_files;
mod words;

use clap::{Parser, Subcommand};

pub use fault::{exit_code, is_broken_pipe};

const AFTER_HELP: &str = "\
Exit codes:
  0  success
  2  bad input or usage: a rig that is not a valid toonbend/1 file, a limit exceeded, a bad
     flag value, a missing file, a directory (the message names the file, the place - line
     and column, or a JSON path such as bones[3].length - and what was expected)
  1  any other failure: a file that exists but cannot be read or written
Errors go to stderr, one line each. The limits and every message are listed in docs/errors.md;
a file raises its own limits with \"limits\": {\"max_frames\": N, ...} when run with
--allow-file-limits (up to the hard ceilings; without the flag a file may only lower them).

RIG is a toonbend/1 JSON file, or `builtin:walker` for the example character.";

/// Cartoon limb bending for 2D skeletal animation (Noble & Tang 2006).
#[derive(Debug, Parser)]
#[command(name = "toonbend", version, about, after_help = AFTER_HELP)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
    /// Largest rig file read, in MiB (default 64).
    #[arg(long, global = true, value_name = "MB", value_parser = clap::value_parser!(u64).range(1..=1 << 20))]
    max_file_mb: Option<u64>,
    /// Let a rig's own "limits" raise the limits above their defaults (up to the hard
    /// ceilings of docs/errors.md): without it a file may only lower them, as a rig from
    /// a stranger could otherwise ask for any amount of memory and time.
    #[arg(long, global = true)]
    allow_file_limits: bool,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Check a rig and print a one-line summary.
    Validate(inspect::ValidateArgs),
    /// Print the bend of every bendable bone on every frame of a clip.
    Inspect(inspect::InspectArgs),
    /// The paper's Figure 3: a cycle straight above the same cycle bent (and a GIF of both).
    Compare(figures::CompareArgs),
    /// The paper's Figure 9: one frame at several largest bends, side by side.
    Sweep(figures::SweepArgs),
    /// Write the walk comparison and the paper's other figures from the built-in walker.
    Demo(demo::DemoArgs),
    /// Plot the bend interpolation curve against the direction of motion (the paper's Figure 8).
    Curves(curves::CurvesArgs),
    /// Import a BVH motion capture as a rig: projected onto a plane, limbs found by name.
    ImportBvh(import_bvh::ImportBvhArgs),
    /// Import a Spine 4.x JSON skeleton and its animations as a rig, limbs found by name.
    ImportSpine(import_spine::ImportSpineArgs),
    /// Render a clip's frames as PNG files: DIR/frame_0000.png, ...
    Render(render::RenderArgs),
    /// Render one frame of a clip as a PNG file.
    Still(render::StillArgs),
    /// Export a clip's bent frames as SVG documents or JSON geometry (DIR/frame_0000.svg, ...),
    /// or as one Lottie animation (FILE.json, FILE.lottie).
    Export(export::ExportArgs),
    /// Tune the bends live in a browser: a local page playing the clip straight and bent side
    /// by side, a control for every look flag, each limb's bends plotted.
    Preview(preview::PreviewArgs),
    /// Time the whole pipeline (sample, bend, deform, rasterize, PNG-encode into memory).
    Bench(bench::BenchArgs),
}

/// Runs the parsed command line.
pub fn run(cli: Cli) -> anyhow::Result<()> {
    let mut limits = toonbend::Limits::default();
    if let Some(mb) = cli.max_file_mb {
        limits.max_file_bytes = mb << 20;
    }
    limits.file_may_raise = cli.allow_file_limits;
    input::set_limits(limits);
    temp_files::remove_on_interrupt();
    match cli.command {
        Command::Validate(a) => inspect::validate(&a),
        Command::Inspect(a) => inspect::inspect(&a),
        Command::Curves(a) => curves::curves(&a),
        Command::Compare(a) => figures::compare(&a),
        Command::Sweep(a) => figures::sweep(&a),
        Command::Demo(a) => demo::demo(&a),
        Command::ImportBvh(a) => import_bvh::import_bvh(&a),
        Command::ImportSpine(a) => import_spine::import_spine(&a),
        Command::Render(a) => render::render(&a),
        Command::Still(a) => render::still(&a),
        Command::Export(a) => export::export(&a),
        Command::Bench(a) => bench::bench(&a),
        Command::Preview(a) => preview::preview(&a),
    }
}
