//! The `toonbend` command line: flags parsed by clap, checked into a job, then library calls.
//!
//! Exit codes: 0 success, 2 bad input or usage, 1 any other failure (I/O).

mod cli;

use clap::Parser;
use std::io::Write as _;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args = match cli::Cli::try_parse() {
        Ok(args) => args,
        Err(e) => {
            // clap prints help and version to stdout with exit 0, usage errors to stderr.
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            return ExitCode::from(code);
        }
    };
    match cli::run(args) {
        Ok(()) => ExitCode::SUCCESS,
        // A reader that stopped reading (`toonbend inspect ... | head`) is not a failure.
        Err(e) if cli::is_broken_pipe(&e) => ExitCode::SUCCESS,
        Err(e) => {
            // One line an error, each marked, so that a list of problems reads like a
            // compiler's. A closed stderr has nobody to tell.
            let mut stderr = std::io::stderr().lock();
            for line in format!("{e:#}").lines() {
                let _ = writeln!(stderr, "error: {line}");
            }
            ExitCode::from(cli::exit_code(&e))
        }
    }
}
