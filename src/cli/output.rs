//! Writing output files safely: never a half-written file (everything goes to a temporary
//! file beside the target, renamed at the end), never an overwrite without `--force`, every
//! check before the first byte.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use anyhow::Context;

use super::fault::bad_input;

/// Makes temporary names unique when several files are written at once.
static TEMP_SERIAL: AtomicU64 = AtomicU64::new(0);

/// Checks that `path` can be written: its directory exists, it is not a directory, and it
/// does not exist unless `force`.
pub fn check_output(path: &Path, force: bool) -> anyhow::Result<()> {
    if let Some(dir) = path.parent()
        && !dir.as_os_str().is_empty()
        && !dir.is_dir()
    {
        return Err(bad_input(format!(
            "{}: the directory {} does not exist",
            path.display(),
            dir.display()
        )));
    }
    match std::fs::symlink_metadata(path) {
        Ok(m) if m.is_dir() => Err(bad_input(format!(
            "{}: is a directory, expected a file name",
            path.display()
        ))),
        Ok(_) if !force => Err(bad_input(format!(
            "{}: the file exists (use --force to overwrite it)",
            path.display()
        ))),
        _ => Ok(()),
    }
}

/// Fails with a bad-input error unless `path` ends in `.ext` (any case).
pub fn check_extension(path: &Path, ext: &str) -> anyhow::Result<()> {
    let ok = path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case(ext));
    if ok {
        Ok(())
    } else {
        Err(bad_input(format!(
            "{}: expected a file name ending in .{ext}",
            path.display()
        )))
    }
}

/// A file being written under a temporary name; [`PendingFile::commit`] moves it into place,
/// and dropping it uncommitted removes it.
pub struct PendingFile {
    tmp: PathBuf,
    dest: PathBuf,
    force: bool,
    out: Option<BufWriter<File>>,
}

impl PendingFile {
    /// Starts writing `dest` (checked with [`check_output`]).
    pub fn create(dest: &Path, force: bool) -> anyhow::Result<PendingFile> {
        check_output(dest, force)?;
        let name = dest
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let serial = TEMP_SERIAL.fetch_add(1, Ordering::Relaxed);
        let tmp = dest.with_file_name(format!(".{name}.{}-{serial}.tmp", std::process::id()));
        let file = File::create(&tmp).with_context(|| format!("{}: cannot create", dest.display()))?;
        Ok(PendingFile {
            tmp,
            dest: dest.to_path_buf(),
            force,
            out: Some(BufWriter::new(file)),
        })
    }

    /// Where to write.
    pub fn writer(&mut self) -> &mut BufWriter<File> {
        self.out
            .as_mut()
            .expect("a pending file has its writer until commit")
    }

    /// Flushes, syncs and renames the file into place.
    pub fn commit(mut self) -> anyhow::Result<()> {
        let shown = self.dest.display().to_string();
        let out = self
            .out
            .take()
            .expect("a pending file has its writer until commit");
        let file = out
            .into_inner()
            .map_err(|e| e.into_error())
            .with_context(|| format!("{shown}: cannot write"))?;
        file.sync_all()
            .with_context(|| format!("{shown}: cannot write"))?;
        drop(file);
        // Checked again: the file may have appeared while we worked.
        check_output(&self.dest, self.force)?;
        std::fs::rename(&self.tmp, &self.dest).with_context(|| format!("{shown}: cannot write"))?;
        Ok(())
    }
}

impl Drop for PendingFile {
    fn drop(&mut self) {
        if self.out.is_some() || self.tmp.exists() {
            self.out = None;
            let _ = std::fs::remove_file(&self.tmp);
        }
    }
}

/// Writes `bytes` to `path` through a [`PendingFile`].
pub fn write_file(path: &Path, bytes: &[u8], force: bool) -> anyhow::Result<()> {
    let mut pending = PendingFile::create(path, force)?;
    pending
        .writer()
        .write_all(bytes)
        .with_context(|| format!("{}: cannot write", path.display()))?;
    pending.commit()
}

/// Writes `bytes` to `path`, replacing what is there: for callers that checked every output
/// before the first byte (a render's frames).
pub fn atomic_write(path: &Path, bytes: &[u8]) -> anyhow::Result<()> {
    write_file(path, bytes, true)
}

/// Checks that `dir` can take new output: absent (it is created later by
/// [`create_out_dir`]), or an empty directory, or any directory with `force`.
pub fn check_out_dir(dir: &Path, force: bool) -> anyhow::Result<()> {
    match std::fs::metadata(dir) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(anyhow::Error::new(e).context(format!("{}: cannot read", dir.display()))),
        Ok(m) if !m.is_dir() => Err(bad_input(format!(
            "{}: exists and is not a directory",
            dir.display()
        ))),
        Ok(_) => {
            let mut entries =
                std::fs::read_dir(dir).with_context(|| format!("{}: cannot list", dir.display()))?;
            if !force && entries.next().is_some() {
                return Err(bad_input(format!(
                    "{}: the directory is not empty (use --force to write into it)",
                    dir.display()
                )));
            }
            Ok(())
        }
    }
}

/// Creates the output directory and its parents.
pub fn create_out_dir(dir: &Path) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("{}: cannot create the directory", dir.display()))
}

/// A canvas size given as `WxH`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Size {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
}

/// Parses `WxH` (both above 0), for clap.
pub fn parse_size(s: &str) -> Result<Size, String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("expected WIDTHxHEIGHT such as 512x512, found \"{s}\""))?;
    let side = |v: &str, what: &str| -> Result<u32, String> {
        let n: u32 = v
            .trim()
            .parse()
            .map_err(|_| format!("{what} \"{v}\" is not a whole number of pixels"))?;
        if n == 0 {
            return Err(format!("{what} must be at least 1 pixel"));
        }
        Ok(n)
    };
    Ok(Size {
        width: side(w, "width")?,
        height: side(h, "height")?,
    })
}

/// An inclusive frame range given as `A..B`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FrameRange {
    /// First frame.
    pub first: usize,
    /// Last frame, included.
    pub last: usize,
}

/// Parses `A..B` (inclusive at both ends, `A <= B`), or a single frame `A`, for clap.
pub fn parse_frame_range(s: &str) -> Result<FrameRange, String> {
    let num = |v: &str| -> Result<usize, String> {
        v.trim()
            .parse()
            .map_err(|_| format!("\"{v}\" is not a frame number (expected A..B, such as 0..23)"))
    };
    let (first, last) = match s.split_once("..") {
        Some((a, b)) => (num(a)?, num(b.strip_prefix('=').unwrap_or(b))?),
        None => {
            let a = num(s)?;
            (a, a)
        }
    };
    if first > last {
        return Err(format!(
            "the range {s} is empty: the first frame comes after the last"
        ));
    }
    Ok(FrameRange { first, last })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_and_ranges_parse_and_refuse() {
        assert_eq!(
            parse_size("640x480"),
            Ok(Size {
                width: 640,
                height: 480
            })
        );
        assert!(parse_size("0x10").is_err());
        assert!(parse_size("10").is_err());
        assert!(parse_size("axb").is_err());
        assert_eq!(parse_frame_range("3..5"), Ok(FrameRange { first: 3, last: 5 }));
        assert_eq!(parse_frame_range("7"), Ok(FrameRange { first: 7, last: 7 }));
        assert!(parse_frame_range("5..3").is_err());
        assert!(parse_frame_range("-1..3").is_err());
    }
}
