//! Writing output files safely: never a half-written file (everything goes to a temporary
//! file beside the target, renamed at the end), never an overwrite without `--force` (checked
//! first and held by a rename that does not replace), never a write through a link or over
//! anything but a regular file, every check before the first byte.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use anyhow::Context;
use tempfile::NamedTempFile;

use super::fault::bad_input;
use super::temp_files;

/// Checks that `path` can be written: its directory exists, and it is absent, or (with
/// `force`) a regular file. A directory, a symbolic link (dangling or not), a device, a pipe
/// or a socket is refused with or without `force`: a link is neither followed nor replaced.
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
        Ok(m) if m.file_type().is_symlink() => Err(bad_input(format!(
            "{}: is a symbolic link; toonbend neither writes through a link nor replaces one, \
             with or without --force (remove it, or name the file it points to)",
            path.display()
        ))),
        Ok(m) if !m.is_file() => Err(bad_input(format!(
            "{}: exists and is not a regular file (a device, a pipe or a socket); --force \
             replaces only regular files",
            path.display()
        ))),
        Ok(_) if !force => Err(bad_input(format!(
            "{}: the file exists (use --force to overwrite it)",
            path.display()
        ))),
        Ok(_) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(anyhow::Error::new(e).context(format!("{}: cannot write", path.display()))),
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

/// A file being written under a temporary name in its directory ([`temp_files`]);
/// [`PendingFile::commit`] moves it into place, and dropping it uncommitted removes it.
pub struct PendingFile {
    dest: PathBuf,
    force: bool,
    /// The temporary file's name, listed for removal on an interrupt until forgotten.
    tmp: PathBuf,
    out: Option<BufWriter<NamedTempFile>>,
}

impl PendingFile {
    /// Starts writing `dest` (checked with [`check_output`]).
    pub fn create(dest: &Path, force: bool) -> anyhow::Result<PendingFile> {
        check_output(dest, force)?;
        let dir = dest.parent().unwrap_or(Path::new(""));
        let file =
            temp_files::create_in(dir).with_context(|| format!("{}: cannot create", dest.display()))?;
        Ok(PendingFile {
            dest: dest.to_path_buf(),
            force,
            tmp: file.path().to_path_buf(),
            out: Some(BufWriter::new(file)),
        })
    }

    /// Where to write.
    pub fn writer(&mut self) -> &mut BufWriter<NamedTempFile> {
        self.out
            .as_mut()
            .expect("a pending file has its writer until commit")
    }

    /// Flushes, syncs and renames the file into place: without `force` by a rename that fails
    /// if the target appeared meanwhile (another run's output is never replaced); with it,
    /// over a regular file only.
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
        file.as_file()
            .sync_all()
            .with_context(|| format!("{shown}: cannot write"))?;
        // Checked again: something may have appeared while we worked.
        check_output(&self.dest, self.force)?;
        let placed = if self.force {
            file.persist(&self.dest).map(drop)
        } else {
            match file.persist_noclobber(&self.dest) {
                // A file system with neither a no-replace rename nor hard links (FAT): the
                // check just made and a plain rename are the best it allows.
                Err(e) if no_hard_links(&e.error) => {
                    check_output(&self.dest, false)?;
                    e.file.persist(&self.dest).map(drop)
                }
                placed => placed.map(drop),
            }
        };
        match placed {
            Ok(()) => Ok(()),
            Err(e) if e.error.kind() == std::io::ErrorKind::AlreadyExists => Err(bad_input(format!(
                "{shown}: the file appeared while this run wrote it (another run?); left as it is \
                 (use --force to overwrite it)"
            ))),
            // Dropping the error removes the temporary file.
            Err(e) => Err(anyhow::Error::new(e.error).context(format!("{shown}: cannot write"))),
        }
    }
}

/// Whether `e` says the file system cannot make hard links.
fn no_hard_links(e: &std::io::Error) -> bool {
    // EPERM and EOPNOTSUPP are what Linux file systems without links answer `link` with.
    e.kind() == std::io::ErrorKind::Unsupported || matches!(e.raw_os_error(), Some(1 | 95))
}

impl Drop for PendingFile {
    fn drop(&mut self) {
        // The temporary file is renamed (committed) or removed by its own drop.
        self.out = None;
        temp_files::forget(&self.tmp);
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
            // A temporary file of ours (another run's, or a stale one) is not output.
            let is_output = |e: &std::io::Result<std::fs::DirEntry>| {
                e.as_ref().map_or(true, |e| {
                    let name = e.file_name();
                    let name = name.to_string_lossy();
                    !(name.starts_with(temp_files::TEMP_PREFIX) && name.ends_with(temp_files::TEMP_SUFFIX))
                })
            };
            if !force && entries.any(|e| is_output(&e)) {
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

/// A lock on an output directory, held (and released) with the process's open directory.
pub struct DirLock {
    _dir: Option<File>,
}

/// Locks `dir` (which exists) for this run: exclusively, or `shared` for a shard of a shot
/// (`--frames A..B`, whose shards write different frames into one directory). Another run
/// holding it the other way makes this one fail at once, naming the directory. Where the file
/// system cannot lock (some network file systems), says so on stderr and goes on unlocked.
pub fn lock_out_dir(dir: &Path, shared: bool) -> anyhow::Result<DirLock> {
    let handle = File::open(dir).with_context(|| format!("{}: cannot open the directory", dir.display()))?;
    let locked = if shared {
        handle.try_lock_shared()
    } else {
        handle.try_lock()
    };
    match locked {
        Ok(()) => Ok(DirLock { _dir: Some(handle) }),
        Err(std::fs::TryLockError::WouldBlock) => Err(bad_input(format!(
            "{}: another toonbend run is writing into this directory; wait for it to finish \
             or choose another directory",
            dir.display()
        ))),
        Err(std::fs::TryLockError::Error(e)) => {
            super::messages::warn(format_args!(
                "{}: cannot lock the directory ({e}): a second run writing into it at the same \
                 time would not be stopped",
                dir.display()
            ));
            Ok(DirLock { _dir: None })
        }
    }
}

/// Locks the frame directory `dir` (made by now) and checks, before the first frame is
/// drawn, that no run wrote into it since it was first checked and that every frame's name is
/// free (or, with `--force`, a regular file). A shard (`--frames`) shares the lock with the
/// other shards of its shot; a whole render holds it alone.
pub fn claim_frame_dir(
    dir: &Path,
    shard: bool,
    force: bool,
    names: impl Iterator<Item = PathBuf>,
) -> anyhow::Result<DirLock> {
    let lock = lock_out_dir(dir, shard)?;
    if !shard {
        check_out_dir(dir, force)?;
    }
    for path in names {
        check_output(&path, force)?;
    }
    Ok(lock)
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
