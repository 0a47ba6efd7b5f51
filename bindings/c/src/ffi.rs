//! The raw pointers C hands in, read as Rust references, slices and strings once checked for
//! NULL and alignment; and handles handed out and taken back. Every `unsafe` block of the ABI
//! that is not a one-line handle access is here.

use std::ffi::{CStr, c_char};

use glam::Vec2;

use crate::ToonbendVec2;
use crate::guard::Failure;

/// The `T` behind `ptr`.
///
/// # Safety
/// `ptr` is NULL or points to a live `T` that nothing writes for `'a`.
pub(crate) unsafe fn reference<'a, T>(ptr: *const T, what: &str) -> Result<&'a T, Failure> {
    aligned(ptr, what)?;
    // SAFETY: not NULL and aligned; the caller promises a live T.
    unsafe { ptr.as_ref() }.ok_or_else(|| Failure::null(what))
}

/// The `T` behind `ptr`, to change.
///
/// # Safety
/// `ptr` is NULL or points to a live `T` that nothing else reads or writes for `'a`.
pub(crate) unsafe fn exclusive<'a, T>(ptr: *mut T, what: &str) -> Result<&'a mut T, Failure> {
    aligned(ptr, what)?;
    // SAFETY: not NULL and aligned; the caller promises a live T used by this call alone.
    unsafe { ptr.as_mut() }.ok_or_else(|| Failure::null(what))
}

/// `len` items from `ptr`; NULL is refused unless `len` is 0.
///
/// # Safety
/// Unless NULL, `ptr` points to `len` live, initialised `T`s that nothing writes for `'a`.
pub(crate) unsafe fn slice<'a, T>(ptr: *const T, len: usize, what: &str) -> Result<&'a [T], Failure> {
    if len == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(Failure::null(what));
    }
    aligned(ptr, what)?;
    // SAFETY: not NULL, aligned, and the caller promises `len` live items.
    Ok(unsafe { std::slice::from_raw_parts(ptr, len) })
}

/// `len` items from `ptr`, to write; NULL is refused unless `len` is 0.
///
/// # Safety
/// Unless NULL, `ptr` points to `len` `T`s (initialised: C's plain data) that nothing else
/// reads or writes for `'a`.
pub(crate) unsafe fn slice_mut<'a, T>(ptr: *mut T, len: usize, what: &str) -> Result<&'a mut [T], Failure> {
    if len == 0 {
        return Ok(&mut []);
    }
    if ptr.is_null() {
        return Err(Failure::null(what));
    }
    aligned(ptr, what)?;
    // SAFETY: not NULL, aligned, and the caller promises `len` items for this call alone.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, len) })
}

/// The UTF-8 text of a NUL-terminated string, or `None` for NULL.
///
/// # Safety
/// Unless NULL, `ptr` points to a NUL-terminated string that lives for `'a`.
pub(crate) unsafe fn optional_text<'a>(ptr: *const c_char, what: &str) -> Result<Option<&'a str>, Failure> {
    if ptr.is_null() {
        return Ok(None);
    }
    // SAFETY: not NULL; the caller promises a NUL-terminated string.
    let text = unsafe { CStr::from_ptr(ptr) };
    text.to_str()
        .map(Some)
        .map_err(|e| Failure::argument(format!("{what} is not UTF-8 text: {e}")))
}

/// The UTF-8 text of a NUL-terminated string that must be given.
///
/// # Safety
/// As [`optional_text`].
pub(crate) unsafe fn text<'a>(ptr: *const c_char, what: &str) -> Result<&'a str, Failure> {
    // SAFETY: the caller's promise, passed on.
    unsafe { optional_text(ptr, what) }?.ok_or_else(|| Failure::null(what))
}

/// Hands `value` to C through `out` as a new handle.
///
/// # Safety
/// Unless NULL, `out` points to a writable pointer.
pub(crate) unsafe fn hand_out<T>(out: *mut *mut T, value: T) -> Result<(), Failure> {
    // SAFETY: the caller's promise, passed on.
    let out = unsafe { exclusive(out, "out") }?;
    *out = Box::into_raw(Box::new(value));
    Ok(())
}

/// Takes back and drops a handle made by [`hand_out`]; NULL is nothing.
///
/// # Safety
/// `handle` is NULL or a handle of this type from [`hand_out`], not freed before and not in
/// use elsewhere.
pub(crate) unsafe fn free<T>(handle: *mut T) {
    if !handle.is_null() {
        // SAFETY: the caller promises a live handle from Box::into_raw, freed once.
        drop(unsafe { Box::from_raw(handle) });
    }
}

/// Before `out` is written: NULL is refused early, so that no work is done for nothing.
pub(crate) fn given<T>(ptr: *const T, what: &str) -> Result<(), Failure> {
    if ptr.is_null() {
        Err(Failure::null(what))
    } else {
        Ok(())
    }
}

fn aligned<T>(ptr: *const T, what: &str) -> Result<(), Failure> {
    if ptr.is_aligned() {
        Ok(())
    } else {
        Err(Failure::argument(format!(
            "{what} is not aligned to {} bytes",
            std::mem::align_of::<T>()
        )))
    }
}

/// The buffers a deform converts C's points through, kept by a handle to be reused.
#[derive(Debug, Default)]
pub(crate) struct PointScratch {
    local: Vec<Vec2>,
    world: Vec<Vec2>,
}

/// Maps `count` points read at `local` into `world` with `deform`, through `scratch`.
///
/// # Safety
/// `local` and `world` are NULL (with `count` 0) or point to `count` points, readable and
/// writable, that do not overlap.
pub(crate) unsafe fn map_points(
    local: *const ToonbendVec2,
    world: *mut ToonbendVec2,
    count: usize,
    scratch: &mut PointScratch,
    deform: impl FnOnce(&[Vec2], &mut [Vec2]) -> toonbend_embed::Result<()>,
) -> Result<(), Failure> {
    // SAFETY: the caller's promises, passed on.
    let (local, world) = unsafe { (slice(local, count, "local")?, slice_mut(world, count, "world")?) };
    scratch.local.clear();
    scratch.local.extend(local.iter().map(|&p| Vec2::from(p)));
    scratch.world.clear();
    scratch.world.resize(count, Vec2::ZERO);
    deform(&scratch.local, &mut scratch.world)?;
    for (w, &m) in world.iter_mut().zip(&scratch.world) {
        *w = m.into();
    }
    Ok(())
}
