//! Subcommands of the `toonbend` binary, one module each, and what they share.

mod common;
mod curves;
mod import_bvh;
mod inspect;
mod output;

use clap::{Parser, Subcommand};

pub use common::exit_code;

const AFTER_HELP: &str = "\
Exit codes: 0 success, 2 bad input or usage (the message names the file and the place),
1 any other failure (reading or writing files).

RIG is a toonbend/1 JSON file, or `builtin:walker` for the example character.";

/// Cartoon limb bending for 2D skeletal animation (Noble & Tang 2006).
#[derive(Debug, Parser)]
#[command(name = "toonbend", version, about, after_help = AFTER_HELP)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Check a rig and print a one-line summary.
    Validate(inspect::ValidateArgs),
    /// Print the bend of every bendable bone on every frame of a clip.
    Inspect(inspect::InspectArgs),
    /// Plot the bend interpolation curve against the direction of motion (the paper's Figure 8).
    Curves(curves::CurvesArgs),
    /// Import a BVH motion capture as a rig: projected onto a plane, limbs found by name.
    ImportBvh(import_bvh::ImportBvhArgs),
}

/// Runs the parsed command line.
pub fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Validate(a) => inspect::validate(&a),
        Command::Inspect(a) => inspect::inspect(&a),
        Command::Curves(a) => curves::curves(&a),
        Command::ImportBvh(a) => import_bvh::import_bvh(&a),
    }
}
