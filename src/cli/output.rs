//! Writing output files safely: never over an existing file without `--force`, and never a
//! half-written file (everything goes to a temporary file beside the target, renamed at the end).

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use anyhow::Context;

use super::common::bad_input;

/// Fails with a bad-input error when `path` exists and `force` is off, or names a directory.
pub fn check_output(path: &Path, force: bool) -> anyhow::Result<()> {
    match std::fs::metadata(path) {
        Ok(meta) if meta.is_dir() => Err(bad_input(format!(
            "{}: is a directory, expected a file name",
            path.display()
        ))),
        Ok(_) if !force => Err(bad_input(format!(
            "{}: already exists (pass --force to replace it)",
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
        let tmp = dest.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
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
