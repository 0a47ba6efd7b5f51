//! Caps against runaway input, and the counts checked against them before any work.

use super::error::{LimitExceeded, RigError};
use crate::format::{LimitsFile, RigFile};

/// Caps against runaway input, each checked before the work it protects.
///
/// A file may raise the ones it can count itself with a `"limits"` object (unless
/// [`Limits::file_may_raise`] is off, as it should be for input from strangers); the size of
/// the file and its JSON nesting are checked before it is read, so only the caller sets them
/// (the CLI has `--max-file-mb`). `docs/errors.md` lists them with their defaults.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Largest input in bytes. Default 64 MiB. Parsing takes at most about 20 times this.
    pub max_file_bytes: u64,
    /// Deepest JSON nesting. Default 64 (a `toonbend/1` file needs 8; serde_json stops at 128).
    pub max_json_depth: usize,
    /// Most bones. Default 1000 (at most 65535).
    pub max_bones: usize,
    /// Most strokes. Default 10 000.
    pub max_strokes: usize,
    /// Most clips. Default 1000 (at most 65535).
    pub max_clips: usize,
    /// Most keys over all timelines and overrides of all clips. Default 1 000 000.
    pub max_keys: usize,
    /// Most frames in one clip. Default 100 000.
    pub max_frames: u32,
    /// Most frames x bones in one clip: the poses sampled and the bends stored by one solve.
    /// Default 4 000 000 (100 000 frames of a 40-bone rig; about 200 MB of solved bends).
    pub max_bone_frames: u64,
    /// Most segments in one stroke's path data. Default 10 000.
    pub max_path_segments: usize,
    /// Deepest bone hierarchy (a root has depth 1). Default 64.
    pub max_depth: usize,
    /// How far a stroke on bones that bend may reach from them, in lengths of those bones:
    /// every coordinate of its path (and its half width and ink) at most this many times the
    /// bones' total setup length. Default 32. The geometry's work budget: the bend stretches
    /// art by its distance over the bone's length, and the flattening subdivides to follow, so
    /// a shape far larger than its bone (1e6 units on a 36-unit bone) would cost seconds and
    /// gigabytes a frame. Only the caller sets it (a file cannot).
    pub max_art_reach: u32,
    /// Whether a file's `"limits"` may raise these (`true` by default). When `false` a file
    /// may only lower them.
    pub file_may_raise: bool,
}

impl Limits {
    /// The hard ceilings: no file's `"limits"` may ask for more than these, whatever the
    /// caller allows (a file asking for more is refused, naming `limits.NAME`). Each keeps the
    /// work it bounds within a few gigabytes at worst: 20 000 000 frames x bones is about 1 GB
    /// of solved bends. The caller's own [`Limits`] are not capped by them.
    pub const CEILING: Limits = Limits {
        max_file_bytes: u64::MAX,
        max_json_depth: usize::MAX,
        max_bones: u16::MAX as usize,
        max_strokes: 100_000,
        max_clips: u16::MAX as usize,
        max_keys: 10_000_000,
        max_frames: 1_000_000,
        max_bone_frames: 20_000_000,
        max_path_segments: 100_000,
        max_depth: 256,
        max_art_reach: u32::MAX,
        file_may_raise: true,
    };
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            max_file_bytes: 64 << 20,
            max_json_depth: 64,
            max_bones: 1000,
            max_strokes: 10_000,
            max_clips: 1000,
            max_keys: 1_000_000,
            max_frames: 100_000,
            max_bone_frames: 4_000_000,
            max_path_segments: 10_000,
            max_depth: 64,
            max_art_reach: 32,
            file_may_raise: true,
        }
    }
}

/// The limits in force for a file: the caller's, changed by the file's own `"limits"`.
///
/// # Errors
/// A [`RigError::Limit`] at `limits.NAME` for a value above [`Limits::CEILING`].
pub(super) fn effective(file: Option<&LimitsFile>, base: &Limits) -> Result<Limits, RigError> {
    let mut l = *base;
    if let Some(f) = file {
        let c = Limits::CEILING;
        let r = base.file_may_raise;
        l.max_bones = pick(f.max_bones, l.max_bones, c.max_bones, "max_bones", r)?;
        l.max_strokes = pick(f.max_strokes, l.max_strokes, c.max_strokes, "max_strokes", r)?;
        l.max_clips = pick(f.max_clips, l.max_clips, c.max_clips, "max_clips", r)?;
        l.max_keys = pick(f.max_keys, l.max_keys, c.max_keys, "max_keys", r)?;
        l.max_frames = pick(f.max_frames, l.max_frames, c.max_frames, "max_frames", r)?;
        l.max_bone_frames = pick(
            f.max_bone_frames,
            l.max_bone_frames,
            c.max_bone_frames,
            "max_bone_frames",
            r,
        )?;
        l.max_path_segments = pick(
            f.max_path_segments,
            l.max_path_segments,
            c.max_path_segments,
            "max_path_segments",
            r,
        )?;
        l.max_depth = pick(f.max_depth, l.max_depth, c.max_depth, "max_depth", r)?;
    }
    // Bone and clip indices are 16-bit.
    l.max_bones = l.max_bones.min(u16::MAX as usize);
    l.max_clips = l.max_clips.min(u16::MAX as usize);
    Ok(l)
}

/// One limit in force: the file's value if it may raise it (never above the ceiling), else
/// the lower of the file's and the caller's.
fn pick<T: Ord + Copy + TryInto<u64>>(
    file: Option<T>,
    base: T,
    ceiling: T,
    limit: &'static str,
    may_raise: bool,
) -> Result<T, RigError> {
    match file {
        Some(v) if v > ceiling => Err(RigError::Limit(LimitExceeded {
            limit,
            max: ceiling.try_into().unwrap_or(u64::MAX),
            found: v.try_into().unwrap_or(u64::MAX),
            path: format!("limits.{limit}"),
            file_may_raise: false,
            ceiling: true,
        })),
        Some(v) if may_raise => Ok(v),
        Some(v) => Ok(v.min(base)),
        None => Ok(base),
    }
}

pub(super) fn exceeded(
    limits: &Limits,
    limit: &'static str,
    max: u64,
    found: u64,
    path: impl Into<String>,
) -> Result<(), RigError> {
    if found > max {
        Err(RigError::Limit(LimitExceeded {
            limit,
            max,
            found,
            path: path.into(),
            file_may_raise: limits.file_may_raise,
            ceiling: false,
        }))
    } else {
        Ok(())
    }
}

/// Checks every count the file declares before anything is built from it.
pub(super) fn check_counts(file: &RigFile, limits: &Limits) -> Result<(), RigError> {
    let l = limits;
    exceeded(
        l,
        "max_bones",
        l.max_bones as u64,
        file.bones.len() as u64,
        "bones",
    )?;
    exceeded(
        l,
        "max_strokes",
        l.max_strokes as u64,
        file.strokes.len() as u64,
        "strokes",
    )?;
    exceeded(
        l,
        "max_clips",
        l.max_clips as u64,
        file.clips.0.len() as u64,
        "clips",
    )?;
    let mut keys = 0usize;
    for (_, c) in &file.clips.0 {
        for (_, t) in &c.timelines.0 {
            keys += t.rotate.len() + t.translate.len() + t.stretch.len();
        }
        for (_, o) in &c.overrides.0 {
            keys += o.add.len() + o.scale.len() + o.replace.len();
        }
    }
    exceeded(l, "max_keys", l.max_keys as u64, keys as u64, "clips")?;
    let bones = file.bones.len() as u64;
    for (name, clip) in &file.clips.0 {
        let at = format!("clips.{name}.frames");
        exceeded(
            l,
            "max_frames",
            u64::from(l.max_frames),
            u64::from(clip.frames),
            &at,
        )?;
        // One solve samples every bone on frames + 2 frames and stores the bendable ones.
        let work = u64::from(clip.frames).saturating_mul(bones);
        exceeded(l, "max_bone_frames", l.max_bone_frames, work, at)?;
    }
    Ok(())
}
