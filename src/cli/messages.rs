//! What the commands tell the user beside their files: lines on stdout ("wrote FILE") that
//! never stop the work, and warnings on stderr. Nothing here panics on a closed or full stream.

use std::fmt::Display;
use std::io::Write as _;

/// Lines for stdout, written as the work goes. A failed write does not stop the work (the
/// files are what was asked for); [`Said::finish`] reports it afterwards: a reader that has
/// gone (`| head -1`) is no failure, anything else (a full disk) is.
#[derive(Default)]
pub struct Said {
    failed: Option<std::io::Error>,
}

impl Said {
    /// Writes `text` and a newline, unless an earlier line failed.
    pub fn line(&mut self, text: impl Display) {
        if self.failed.is_some() {
            return;
        }
        let mut out = std::io::stdout().lock();
        if let Err(e) = writeln!(out, "{text}").and_then(|()| out.flush()) {
            self.failed = Some(e);
        }
    }

    /// The first failure, unless it was only that the reader went away.
    pub fn finish(self) -> anyhow::Result<()> {
        match self.failed {
            Some(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
                Err(anyhow::Error::new(e).context("stdout: cannot write"))
            }
            _ => Ok(()),
        }
    }
}

/// Writes `warning: TEXT` to stderr; a closed stderr has nobody to tell.
pub fn warn(text: impl Display) {
    let _ = writeln!(std::io::stderr().lock(), "warning: {text}");
}

/// Writes `TEXT` to stderr (a status line of a command whose stdout is its data); a closed
/// stderr has nobody to tell.
pub fn note(text: impl Display) {
    let _ = writeln!(std::io::stderr().lock(), "{text}");
}
