//! `ToonbendBends`: a clip's solved bends, `frames x bendable bones`, copied into a caller
//! buffer, and bone-local points carried through a frame's arcs. Also how every call reads a
//! `ToonbendOptions`.

use toonbend_embed::{OptionWords, SolvedClip, rig};

use crate::ffi;
use crate::guard::{self, Failure};
use crate::{
    TOONBEND_OPTIONS_BEND_TORSO, TOONBEND_OPTIONS_CAUSAL, TOONBEND_OPTIONS_SBEND, TOONBEND_OPTIONS_STRAIGHT,
    ToonbendOptions, ToonbendRig, ToonbendStatus, ToonbendVec2,
};

/// A clip's solved bends (opaque). Immutable: it may be read from any number of threads at
/// once. It keeps its rig alive.
#[derive(Debug)]
pub struct ToonbendBends {
    solved: SolvedClip,
}

/// The options behind `options` as words; NULL is every setting of the rig.
///
/// # Safety
/// `options` is NULL or points to a `ToonbendOptions` whose strings are NULL or
/// NUL-terminated and outlive `'a`.
pub(crate) unsafe fn read_options<'a>(options: *const ToonbendOptions) -> Result<OptionWords<'a>, Failure> {
    if options.is_null() {
        return Ok(OptionWords::default());
    }
    // SAFETY: the caller's promise, passed on.
    let o = unsafe { ffi::reference(options, "options") }?;
    let known = TOONBEND_OPTIONS_CAUSAL
        | TOONBEND_OPTIONS_STRAIGHT
        | TOONBEND_OPTIONS_SBEND
        | TOONBEND_OPTIONS_BEND_TORSO;
    if o.flags & !known != 0 {
        return Err(Failure::argument(format!(
            "options.flags: unknown flags 0x{:x}",
            o.flags & !known
        )));
    }
    let number = |v: f32| (!v.is_nan()).then_some(v);
    // SAFETY: the caller promises NULL or NUL-terminated strings.
    let (smoothing, curve, motion_space) = unsafe {
        (
            ffi::optional_text(o.smoothing, "options.smoothing")?,
            ffi::optional_text(o.curve, "options.curve")?,
            ffi::optional_text(o.motion_space, "options.motion_space")?,
        )
    };
    Ok(OptionWords {
        b_max: number(o.b_max),
        v_max: number(o.v_max),
        hyper_blend: number(o.hyper_blend),
        smoothing,
        curve,
        motion_space,
        causal: o.flags & TOONBEND_OPTIONS_CAUSAL != 0,
        straight: o.flags & TOONBEND_OPTIONS_STRAIGHT != 0,
        sbend: o.flags & TOONBEND_OPTIONS_SBEND != 0,
        bend_torso: o.flags & TOONBEND_OPTIONS_BEND_TORSO != 0,
    })
}

/// Solves clip `clip` of `rig` with `options` (NULL: the rig's settings) into `*out`; free it
/// with `toonbend_bends_free`.
///
/// # Safety
/// `rig` is NULL or a live rig; `options` NULL or a valid `ToonbendOptions`; `out` NULL or
/// points to a writable pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_solve(
    rig: *const ToonbendRig,
    clip: usize,
    options: *const ToonbendOptions,
    out: *mut *mut ToonbendBends,
) -> ToonbendStatus {
    guard::status(|| {
        // SAFETY: the caller's promises, passed on.
        let (r, words) = unsafe { (ffi::reference(rig, "rig")?, read_options(options)?) };
        ffi::given(out, "out")?;
        let options = words.solve_options()?;
        let clip = rig::clip_at(&r.rig, clip)?;
        let solved = SolvedClip::new(r.rig.clone(), clip, &options)?;
        // SAFETY: as above.
        unsafe { ffi::hand_out(out, ToonbendBends { solved }) }
    })
}

/// Frees a clip's bends. NULL is nothing.
///
/// # Safety
/// `bends` is NULL or bends from `toonbend_solve`, not freed before and not in use.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_bends_free(bends: *mut ToonbendBends) {
    // SAFETY: the caller's promise, passed on.
    guard::value((), || unsafe { ffi::free(bends) });
}

/// Reads the bends behind a handle for a call that cannot report an error.
///
/// # Safety
/// As [`ffi::reference`].
unsafe fn with_bends<T>(bends: *const ToonbendBends, fallback: T, read: impl FnOnce(&SolvedClip) -> T) -> T {
    guard::value(None, || {
        // SAFETY: the caller's promise, passed on.
        unsafe { ffi::reference(bends, "bends") }
            .ok()
            .map(|b| read(&b.solved))
    })
    .unwrap_or(fallback)
}

/// The frames solved (the clip's length); 0 for NULL.
///
/// # Safety
/// `bends` is NULL or live bends.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_bends_frames(bends: *const ToonbendBends) -> usize {
    // SAFETY: the caller's promise, passed on.
    unsafe { with_bends(bends, 0, SolvedClip::frames) }
}

/// The bendable bones, the columns of `toonbend_bends_copy`; 0 for NULL.
///
/// # Safety
/// `bends` is NULL or live bends.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_bends_bone_count(bends: *const ToonbendBends) -> usize {
    // SAFETY: the caller's promise, passed on.
    unsafe { with_bends(bends, 0, |s| s.bones().len()) }
}

/// The rig's index of the bone in column `column`; `SIZE_MAX` for NULL or past the last.
///
/// # Safety
/// `bends` is NULL or live bends.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_bends_bone(bends: *const ToonbendBends, column: usize) -> usize {
    // SAFETY: the caller's promise, passed on.
    unsafe {
        with_bends(bends, usize::MAX, |s| {
            s.bones().get(column).map_or(usize::MAX, |b| b.index())
        })
    }
}

/// Copies every bend (radians, + toward the bone's front) into `out`: `frames x bone_count`
/// floats, frame after frame. `TOONBEND_ERROR_BUFFER` unless `len` is that.
///
/// # Safety
/// `bends` is NULL or live bends; `out` NULL or points to `len` writable floats.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_bends_copy(
    bends: *const ToonbendBends,
    out: *mut f32,
    len: usize,
) -> ToonbendStatus {
    guard::status(|| {
        // SAFETY: the caller's promises, passed on.
        let (b, out) = unsafe { (ffi::reference(bends, "bends")?, ffi::slice_mut(out, len, "out")?) };
        Ok(b.solved.copy_into(out)?)
    })
}

/// Maps `count` bone-local points of bone `bone` (the rig's index; x along the bone from its
/// start joint, y across, setup units) to world on frame `frame`, bent as the renderer bends
/// them, into `world` (`count` points; it may not overlap `local`).
///
/// # Safety
/// `bends` is NULL or live bends; `local` and `world` NULL (with `count` 0) or pointing to
/// `count` points, readable and writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_bends_deform(
    bends: *const ToonbendBends,
    frame: usize,
    bone: usize,
    local: *const ToonbendVec2,
    world: *mut ToonbendVec2,
    count: usize,
) -> ToonbendStatus {
    guard::status(|| {
        // SAFETY: the caller's promises, passed on.
        let b = unsafe { ffi::reference(bends, "bends") }?;
        let bone = rig::bone_at(b.solved.rig(), bone)?;
        let scratch = &mut ffi::PointScratch::default();
        // SAFETY: as above.
        unsafe {
            ffi::map_points(local, world, count, scratch, |l, w| {
                b.solved.deform(frame, bone, l, w)
            })
        }
    })
}
