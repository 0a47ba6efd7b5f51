//! Subcommands of the `toonbend` binary, one module each, and what they share.

mod common;
mod inspect;
pub mod output;
mod render;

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
    /// Render a clip's frames as PNG files: DIR/frame_0000.png, ...
    Render(render::RenderArgs),
    /// Render one frame of a clip as a PNG file.
    Still(render::StillArgs),
}

/// Runs the parsed command line.
pub fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Validate(a) => inspect::validate(&a),
        Command::Inspect(a) => inspect::inspect(&a),
        Command::Render(a) => render::render(&a),
        Command::Still(a) => render::still(&a),
    }
}
