//! `ToonbendRig`: a rig loaded from a path or a byte buffer, its bones and clips by index and
//! by name, and a clip's pose sampled into a caller buffer.

use std::cell::RefCell;
use std::ffi::{CString, c_char};
use std::path::Path;
use std::sync::Arc;

use toonbend::{Limits, Pose, Rig, sample_into};
use toonbend_embed::rig;

use crate::ffi;
use crate::guard::{self, Failure};
use crate::{ToonbendBonePose, ToonbendStatus};

/// A loaded rig (opaque). Immutable: it may be read from any number of threads at once.
#[derive(Debug)]
pub struct ToonbendRig {
    pub(crate) rig: Arc<Rig>,
    bone_names: Vec<CString>,
    clip_names: Vec<CString>,
}

impl ToonbendRig {
    fn new(rig: Rig) -> ToonbendRig {
        // Names from JSON strings may hold a NUL, which C cannot see past: it is cut there.
        let c = |s: &str| CString::new(s.split('\0').next().unwrap_or("")).unwrap_or_default();
        ToonbendRig {
            bone_names: rig.bones().iter().map(|b| c(b.name())).collect(),
            clip_names: rig.clips().iter().map(|k| c(k.name())).collect(),
            rig: Arc::new(rig),
        }
    }
}

/// Reads the rig at `path` (NUL-terminated UTF-8) into `*out`, with the default limits.
///
/// Returns `TOONBEND_ERROR_IO` when the file cannot be read, `TOONBEND_ERROR_RIG` when it is
/// not a valid rig (the message names the file and the place, as the command line prints it).
/// `*out` is written on success only; free it with `toonbend_rig_free`.
///
/// # Safety
/// `path` is NULL or a NUL-terminated string; `out` is NULL or points to a writable pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_rig_load_path(
    path: *const c_char,
    out: *mut *mut ToonbendRig,
) -> ToonbendStatus {
    guard::status(|| {
        // SAFETY: the caller's promises, passed on.
        let path = unsafe { ffi::text(path, "path") }?;
        ffi::given(out, "out")?;
        let loaded = rig::load_path(Path::new(path), &Limits::default())?;
        // SAFETY: as above.
        unsafe { ffi::hand_out(out, ToonbendRig::new(loaded)) }
    })
}

/// Reads a rig from `len` bytes of UTF-8 JSON at `bytes` into `*out`, with the default limits.
/// `name` (NULL for `"<bytes>"`) stands for the file in error messages.
///
/// # Safety
/// `bytes` is NULL (with `len` 0) or points to `len` readable bytes; `name` is NULL or a
/// NUL-terminated string; `out` is NULL or points to a writable pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_rig_load_bytes(
    bytes: *const u8,
    len: usize,
    name: *const c_char,
    out: *mut *mut ToonbendRig,
) -> ToonbendStatus {
    guard::status(|| {
        // SAFETY: the caller's promises, passed on.
        let bytes = unsafe { ffi::slice(bytes, len, "bytes") }?;
        // SAFETY: as above.
        let name = unsafe { ffi::optional_text(name, "name") }?.unwrap_or("<bytes>");
        ffi::given(out, "out")?;
        let loaded = rig::load_bytes(bytes, name, &Limits::default())?;
        // SAFETY: as above.
        unsafe { ffi::hand_out(out, ToonbendRig::new(loaded)) }
    })
}

/// Frees a rig. NULL is nothing. Bends and benders made from it stay valid.
///
/// # Safety
/// `rig` is NULL or a rig from `toonbend_rig_load_*`, not freed before and not in use.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_rig_free(rig: *mut ToonbendRig) {
    // SAFETY: the caller's promise, passed on.
    guard::value((), || unsafe { ffi::free(rig) });
}

/// Reads the rig behind a handle for a call that cannot report an error.
///
/// # Safety
/// As [`ffi::reference`].
unsafe fn with_rig<T>(rig: *const ToonbendRig, fallback: T, read: impl FnOnce(&ToonbendRig) -> T) -> T {
    guard::value(None, || {
        // SAFETY: the caller's promise, passed on.
        unsafe { ffi::reference(rig, "rig") }.ok().map(read)
    })
    .unwrap_or(fallback)
}

/// Name `index` of `names` for C, NULL past the last.
fn name_at(names: &[CString], index: usize) -> *const c_char {
    names.get(index).map_or(std::ptr::null(), |n| n.as_ptr())
}

/// The number of bones; 0 for NULL.
///
/// # Safety
/// `rig` is NULL or a live rig.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_rig_bone_count(rig: *const ToonbendRig) -> usize {
    // SAFETY: the caller's promise, passed on.
    unsafe { with_rig(rig, 0, |r| r.bone_names.len()) }
}

/// The name of bone `bone` (0 to count - 1, parents first); NULL for NULL or past the last.
/// The string lives as long as the rig.
///
/// # Safety
/// `rig` is NULL or a live rig.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_rig_bone_name(rig: *const ToonbendRig, bone: usize) -> *const c_char {
    // SAFETY: the caller's promise, passed on.
    unsafe { with_rig(rig, std::ptr::null(), |r| name_at(&r.bone_names, bone)) }
}

/// The number of clips; 0 for NULL.
///
/// # Safety
/// `rig` is NULL or a live rig.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_rig_clip_count(rig: *const ToonbendRig) -> usize {
    // SAFETY: the caller's promise, passed on.
    unsafe { with_rig(rig, 0, |r| r.clip_names.len()) }
}

/// The name of clip `clip`; NULL for NULL or past the last. The string lives as long as the rig.
///
/// # Safety
/// `rig` is NULL or a live rig.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_rig_clip_name(rig: *const ToonbendRig, clip: usize) -> *const c_char {
    // SAFETY: the caller's promise, passed on.
    unsafe { with_rig(rig, std::ptr::null(), |r| name_at(&r.clip_names, clip)) }
}

/// The frames of clip `clip`; 0 for NULL or past the last clip.
///
/// # Safety
/// `rig` is NULL or a live rig.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_rig_clip_frames(rig: *const ToonbendRig, clip: usize) -> u32 {
    // SAFETY: the caller's promise, passed on.
    unsafe { with_rig(rig, 0, |r| r.rig.clips().get(clip).map_or(0, |c| c.frames())) }
}

/// The rig's frames per second; 0 for NULL.
///
/// # Safety
/// `rig` is NULL or a live rig.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_rig_fps(rig: *const ToonbendRig) -> f32 {
    // SAFETY: the caller's promise, passed on.
    unsafe { with_rig(rig, 0.0, |r| r.rig.fps()) }
}

/// Looks `name` up in the rig with `lookup`, its index into `*index`.
///
/// # Safety
/// `rig` is NULL or a live rig; `name` NULL or a NUL-terminated string; `index` NULL or
/// writable.
unsafe fn find(
    rig: *const ToonbendRig,
    name: *const c_char,
    index: *mut usize,
    lookup: impl FnOnce(&Rig, &str) -> toonbend_embed::Result<usize>,
) -> ToonbendStatus {
    guard::status(|| {
        // SAFETY: the caller's promises, passed on.
        let (r, name, index) = unsafe {
            (
                ffi::reference(rig, "rig")?,
                ffi::text(name, "name")?,
                ffi::exclusive(index, "index")?,
            )
        };
        *index = lookup(&r.rig, name)?;
        Ok(())
    })
}

/// The index of the bone named `name` into `*index`; `TOONBEND_ERROR_ARGUMENT` for a name the
/// rig does not have (the message lists its bones).
///
/// # Safety
/// `rig` is NULL or a live rig; `name` NULL or a NUL-terminated string; `index` NULL or
/// writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_rig_find_bone(
    rig: *const ToonbendRig,
    name: *const c_char,
    index: *mut usize,
) -> ToonbendStatus {
    // SAFETY: the caller's promises, passed on.
    unsafe { find(rig, name, index, |r, name| Ok(rig::bone_named(r, name)?.index())) }
}

/// The index of the clip named `name` into `*index`; `TOONBEND_ERROR_ARGUMENT` for a name the
/// rig does not have (the message lists its clips).
///
/// # Safety
/// As `toonbend_rig_find_bone`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_rig_find_clip(
    rig: *const ToonbendRig,
    name: *const c_char,
    index: *mut usize,
) -> ToonbendStatus {
    // SAFETY: the caller's promises, passed on.
    unsafe {
        find(rig, name, index, |r, name| {
            Ok(rig::clip_named(r, Some(name))?.index())
        })
    }
}

thread_local! {
    /// The pose sampled, kept per thread so that sampling allocates nothing once warm.
    static SAMPLED: RefCell<Pose> = RefCell::new(Pose::default());
}

/// Samples clip `clip` at `frame` (fractional; a looping clip's later cycles keep
/// travelling) into `pose`, one entry per bone of the rig (`bones` of them), in world space:
/// what `toonbend_bender_update_pose` takes. Allocates nothing once a thread has sampled.
///
/// # Safety
/// `rig` is NULL or a live rig; `pose` is NULL or points to `bones` writable poses.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_rig_sample(
    rig: *const ToonbendRig,
    clip: usize,
    frame: f32,
    pose: *mut ToonbendBonePose,
    bones: usize,
) -> ToonbendStatus {
    guard::status(|| {
        // SAFETY: the caller's promises, passed on.
        let r = unsafe { ffi::reference(rig, "rig") }?;
        // SAFETY: as above.
        let out = unsafe { ffi::slice_mut(pose, bones, "pose") }?;
        toonbend_embed::Error::check_len(
            "pose",
            r.rig.bones().len(),
            out.len(),
            "bones (every bone of the rig)",
        )?;
        if !frame.is_finite() {
            return Err(Failure::argument(format!(
                "frame must be a finite number, found {frame}"
            )));
        }
        let clip = rig::clip_at(&r.rig, clip)?;
        SAMPLED.with_borrow_mut(|sampled| {
            sample_into(&r.rig, Some(clip), frame, sampled);
            for (o, b) in out.iter_mut().zip(&sampled.bones) {
                *o = ToonbendBonePose {
                    start: b.start.into(),
                    end: b.end.into(),
                    angle: b.angle,
                    stretch: b.stretch,
                };
            }
        });
        Ok(())
    })
}
