//! A rig read from a path or from bytes, its errors naming the file as the command line
//! names it, and its bones and clips found by name.

use std::io::Read;
use std::path::Path;

use toonbend::{BoneId, ClipId, Limits, Rig};

use crate::error::{Error, ErrorKind, Result};

/// Reads and validates the rig at `path` with `limits`.
///
/// # Errors
/// [`ErrorKind::Io`] when the file cannot be read or is larger than `limits.max_file_bytes`
/// (checked before it is read); [`ErrorKind::Rig`] with the loader's message, each line
/// starting with the path, as `toonbend` prints it.
pub fn load_path(path: &Path, limits: &Limits) -> Result<Rig> {
    let shown = path.display().to_string();
    let io = |why: String| Error::new(ErrorKind::Io, format!("{shown}: {why}"));
    let meta = std::fs::metadata(path).map_err(|e| match e.kind() {
        std::io::ErrorKind::NotFound => io("no such file".into()),
        _ => io(format!("cannot read: {e}")),
    })?;
    if !meta.is_file() {
        return Err(io("not a regular file, expected a toonbend/1 JSON file".into()));
    }
    let too_big = |found: u64| {
        io(format!(
            "the file is {found} bytes or more, above the limit max_file_bytes = {}",
            limits.max_file_bytes
        ))
    };
    if meta.len() > limits.max_file_bytes {
        return Err(too_big(meta.len()));
    }
    let file = std::fs::File::open(path).map_err(|e| io(format!("cannot read: {e}")))?;
    // Read one byte past the limit: the file may have grown since it was measured.
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.take(limits.max_file_bytes.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(|e| io(format!("cannot read: {e}")))?;
    if bytes.len() as u64 > limits.max_file_bytes {
        return Err(too_big(bytes.len() as u64));
    }
    load_bytes(&bytes, &shown, limits)
}

/// Reads and validates a rig from `bytes` (UTF-8 JSON), naming it `shown` in errors.
///
/// # Errors
/// [`ErrorKind::Rig`], each line of the loader's message starting with `shown`.
pub fn load_bytes(bytes: &[u8], shown: &str, limits: &Limits) -> Result<Rig> {
    Rig::from_slice(bytes, limits).map_err(|e| Error::new(ErrorKind::Rig, e.in_file(shown)))
}

/// The clip named `name`, or the rig's first when `name` is `None`.
///
/// # Errors
/// [`ErrorKind::Argument`] for a name the rig does not have, or a rig without clips.
pub fn clip_named(rig: &Rig, name: Option<&str>) -> Result<ClipId> {
    let Some(name) = name else {
        return rig
            .default_clip()
            .ok_or_else(|| Error::argument("the rig has no clips"));
    };
    rig.clip_id(name).ok_or_else(|| {
        let known = rig.clips().iter().map(|c| c.name());
        unknown("clip", name, known)
    })
}

/// The clip at `index` in [`Rig::clips`].
///
/// # Errors
/// [`ErrorKind::Argument`] past the last clip.
pub fn clip_at(rig: &Rig, index: usize) -> Result<ClipId> {
    let name =
        rig.clips().get(index).map(|c| c.name()).ok_or_else(|| {
            Error::argument(format!("clip {index}: the rig has {} clips", rig.clips().len()))
        })?;
    rig.clip_id(name)
        .ok_or_else(|| Error::argument(format!("clip {index} has no id")))
}

/// The bone named `name`.
///
/// # Errors
/// [`ErrorKind::Argument`] for a name the rig does not have.
pub fn bone_named(rig: &Rig, name: &str) -> Result<BoneId> {
    rig.bone_id(name)
        .ok_or_else(|| unknown("bone", name, rig.bones().iter().map(|b| b.name())))
}

/// The bone at `index` in [`Rig::bones`].
///
/// # Errors
/// [`ErrorKind::Argument`] past the last bone.
pub fn bone_at(rig: &Rig, index: usize) -> Result<BoneId> {
    rig.bone_ids()
        .nth(index)
        .ok_or_else(|| Error::argument(format!("bone {index}: the rig has {} bones", rig.bones().len())))
}

/// "unknown clip "wlak" (did you mean "walk"?); the rig has walk, run".
fn unknown<'a>(what: &str, name: &str, known: impl Iterator<Item = &'a str> + Clone) -> Error {
    let hint = toonbend::load::nearest(name, known.clone())
        .map_or(String::new(), |k| format!(" (did you mean \"{k}\"?)"));
    let list: Vec<&str> = known.collect();
    Error::argument(format!(
        "unknown {what} \"{name}\"{hint}; the rig has {}",
        if list.is_empty() {
            format!("no {what}s")
        } else {
            format!("{what}s {}", list.join(", "))
        }
    ))
}
