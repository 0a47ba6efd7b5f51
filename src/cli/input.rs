//! The one way the command line reads a file: regular files only (a pipe or a device may
//! never end, or never start), at most `--max-file-mb`, with the file and what was expected
//! named in every error.

use anyhow::Context;
use std::io::Read;
use std::path::Path;
use std::sync::OnceLock;

use toonbend::Limits;

use super::fault::bad_input;

/// The limits every input is read with: the defaults changed by the global flags.
static LIMITS: OnceLock<Limits> = OnceLock::new();

/// Sets the limits inputs are read with (once, from the global flags, before any is read).
pub fn set_limits(limits: Limits) {
    let _ = LIMITS.set(limits);
}

/// The limits set by [`set_limits`], or the defaults.
pub fn limits() -> Limits {
    LIMITS.get().copied().unwrap_or_default()
}

/// The limits a rig this command has just written (an import) is checked with: a long capture
/// raises its own limits in the file, and this reader trusts its own files.
pub fn own_limits() -> Limits {
    Limits {
        file_may_raise: true,
        ..limits()
    }
}

/// The bytes of the regular file `path`, at most `max_file_bytes` of them, read without
/// trusting its size. `what` says what the file should be ("a BVH file").
pub fn read_file(path: &Path, what: &str) -> anyhow::Result<Vec<u8>> {
    let shown = path.display();
    let limits = limits();
    let meta = std::fs::metadata(path).map_err(|e| match e.kind() {
        std::io::ErrorKind::NotFound => bad_input(format!("{shown}: no such file, expected {what}")),
        _ => anyhow::Error::new(e).context(format!("{shown}: cannot read")),
    })?;
    if meta.is_dir() {
        return Err(bad_input(format!("{shown}: is a directory, expected {what}")));
    }
    if !meta.is_file() {
        return Err(bad_input(format!(
            "{shown}: not a regular file (a device, pipe or socket), expected {what}"
        )));
    }
    let too_big = |found: u64| {
        bad_input(format!(
            "{shown}: the file is {found} bytes or more, above the limit max_file_bytes = {} ({} MiB); \
             raise it with --max-file-mb",
            limits.max_file_bytes,
            limits.max_file_bytes >> 20
        ))
    };
    if meta.len() > limits.max_file_bytes {
        return Err(too_big(meta.len()));
    }
    let file = std::fs::File::open(path).with_context(|| format!("{shown}: cannot read"))?;
    // The file may grow between the size check and the read: read one byte past the limit.
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.take(limits.max_file_bytes.saturating_add(1))
        .read_to_end(&mut bytes)
        .with_context(|| format!("{shown}: cannot read"))?;
    if bytes.len() as u64 > limits.max_file_bytes {
        return Err(too_big(bytes.len() as u64));
    }
    Ok(bytes)
}

/// [`read_file`] as UTF-8 text; an error names the line of the first byte that is not.
pub fn read_text(path: &Path, what: &str) -> anyhow::Result<String> {
    let bytes = read_file(path, what)?;
    String::from_utf8(bytes).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        let line = e.as_bytes()[..at].iter().filter(|&&b| b == b'\n').count() + 1;
        bad_input(format!(
            "{}: line {line}: not UTF-8 text, expected {what}",
            path.display()
        ))
    })
}
