//! toonbend's C ABI: `libtoonbend_c.so` / `libtoonbend_c.a` and the header
//! `include/toonbend.h`, generated from this crate by cbindgen.
//!
//! What a C caller (a game engine's plugin, an editor) gets, through opaque handles:
//! - `ToonbendRig`: a rig read from a path or a byte buffer; its bones and clips by index and
//!   name, and a clip's pose sampled into a caller buffer ([`rig`]);
//! - `ToonbendBends`: a clip's solved bends, `frames x bendable bones`, and bone-local points
//!   carried through a frame's arcs ([`solve`]);
//! - `ToonbendBender`: the real-time bender, fed a pose or raw joints and `dt`, its bends
//!   written into a caller buffer, allocating nothing per tick ([`realtime`]);
//! - a frame rendered into a caller-owned RGBA buffer ([`render`]).
//!
//! The rules, which `docs/embedding.md` gives for C callers:
//! - **Status codes**: every call that can fail returns a [`ToonbendStatus`],
//!   [`TOONBEND_OK`] or an error code; `toonbend_last_error()` then gives its message (the
//!   same text the command line prints) on the calling thread. No panic crosses the boundary:
//!   every entry catches one and returns [`TOONBEND_ERROR_PANIC`].
//! - **Ownership**: a handle made by `toonbend_*_new`, `toonbend_rig_load_*` or
//!   `toonbend_solve` is the caller's, freed once by its `toonbend_*_free` (which takes NULL).
//!   A handle keeps what it needs alive: a rig may be freed before the bends and benders
//!   made from it. Buffers are always the caller's, with their length passed and checked.
//!   Strings returned (names, messages) belong to the library and live as long as the
//!   handle they came from (the last error: until the next failing call on the thread).
//! - **Threads**: a rig and a clip's bends are immutable and may be read from any number of
//!   threads at once; a bender is used by one thread at a time.
//!
//! The library itself is safe Rust ([`toonbend_embed`]); this crate is its boundary, the one
//! place raw pointers are read.

// The ABI receives raw pointers from C, and exports unmangled symbols, both of which are
// `unsafe` in Rust: the crate allows it (the workspace denies it), and keeps each unsafe
// block small, in `ffi` where it can be, with its `# Safety` contract written beside it.
#![allow(unsafe_code)]

mod ffi;
mod guard;
pub mod realtime;
pub mod render;
pub mod rig;
pub mod solve;

use std::ffi::c_char;

pub use realtime::ToonbendBender;
pub use rig::ToonbendRig;
pub use solve::ToonbendBends;

/// What a call returns: [`TOONBEND_OK`] (0), or one of the `TOONBEND_ERROR_*` codes.
pub type ToonbendStatus = i32;

/// The call succeeded.
pub const TOONBEND_OK: ToonbendStatus = 0;
/// A pointer that must not be NULL was NULL.
pub const TOONBEND_ERROR_NULL: ToonbendStatus = 1;
/// A file could not be read (missing, a directory, unreadable, above the size limit).
pub const TOONBEND_ERROR_IO: ToonbendStatus = 2;
/// The rig is not a valid toonbend/1 file; the message names the file and the place.
pub const TOONBEND_ERROR_RIG: ToonbendStatus = 3;
/// An argument is out of range: an unknown word, bone or clip, an index, a number, a
/// misaligned pointer, text that is not UTF-8.
pub const TOONBEND_ERROR_ARGUMENT: ToonbendStatus = 4;
/// A buffer's length is not the one the call needs (the message gives both).
pub const TOONBEND_ERROR_BUFFER: ToonbendStatus = 5;
/// A frame could not be rendered.
pub const TOONBEND_ERROR_RENDER: ToonbendStatus = 6;
/// The library was built without the feature (rendering without `render`).
pub const TOONBEND_ERROR_UNSUPPORTED: ToonbendStatus = 7;
/// An internal error: a panic caught at the boundary. The handles passed stay valid, but
/// their state after it is unspecified.
pub const TOONBEND_ERROR_PANIC: ToonbendStatus = 8;

/// The version of the ABI this header describes. It rises with every change that breaks a
/// compiled caller (a signature, a struct's layout, a code's meaning); additions do not raise
/// it. Compare it with `toonbend_abi_version()` at run time.
pub const TOONBEND_ABI_VERSION: u32 = 1;

/// `TOONBEND_OPTIONS_*` flag: measure motion from the previous frame, as a game must (a
/// clip's solve only).
pub const TOONBEND_OPTIONS_CAUSAL: u32 = 1;
/// Flag: every bend 0, the same animation unbent (a clip's solve only).
pub const TOONBEND_OPTIONS_STRAIGHT: u32 = 2;
/// Flag: limb chains drawn as one S- or C-curve (a clip's solve only; changes the drawing).
pub const TOONBEND_OPTIONS_SBEND: u32 = 4;
/// Flag: the torso bent along the line of action (a clip's solve only; changes the drawing).
pub const TOONBEND_OPTIONS_BEND_TORSO: u32 = 8;

/// A point or vector in rig units.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ToonbendVec2 {
    /// x.
    pub x: f32,
    /// y.
    pub y: f32,
}

/// One bone in world space on one tick, as `toonbend_rig_sample` writes it and
/// `toonbend_bender_update_pose` reads it.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ToonbendBonePose {
    /// The bone's start joint.
    pub start: ToonbendVec2,
    /// The bone's end joint.
    pub end: ToonbendVec2,
    /// The world rotation of the bone's axis, radians.
    pub angle: f32,
    /// The factor on the bone's setup length.
    pub stretch: f32,
}

/// The bend options. `toonbend_options_default()` gives every setting as the rig has it;
/// change the fields wanted. Angles are radians; a NaN number or a NULL word keeps the rig's
/// setting. The words are those of the rig file and the command line.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct ToonbendOptions {
    /// The largest bend of every bone, radians, 0 to pi (0 draws the animation straight).
    pub b_max: f32,
    /// The full-bend speed of every bone, rig units per second, above 0.
    pub v_max: f32,
    /// A hinge blended into its hyperextended pair over this many radians before its limit
    /// (above 0, at most pi / 2), instead of the paper's switch.
    pub hyper_blend: f32,
    /// Smoothing: "none", "paper", "gaussian", "gaussian:SIGMA" (frames), "spring",
    /// "spring:HALF_LIFE_S" (seconds). A bender's default is "spring"; it refuses "gaussian".
    pub smoothing: *const c_char,
    /// The interpolation curve: "paper", "sin2", "smoothstep".
    pub curve: *const c_char,
    /// Where motion is measured: "world", "root".
    pub motion_space: *const c_char,
    /// `TOONBEND_OPTIONS_*` flags, or 0.
    pub flags: u32,
}

impl From<ToonbendVec2> for glam::Vec2 {
    fn from(v: ToonbendVec2) -> glam::Vec2 {
        glam::Vec2::new(v.x, v.y)
    }
}

impl From<glam::Vec2> for ToonbendVec2 {
    fn from(v: glam::Vec2) -> ToonbendVec2 {
        ToonbendVec2 { x: v.x, y: v.y }
    }
}

/// The version of the ABI the library implements: [`TOONBEND_ABI_VERSION`] of its header.
#[unsafe(no_mangle)]
pub extern "C" fn toonbend_abi_version() -> u32 {
    TOONBEND_ABI_VERSION
}

/// The library's version, as "0.1.0". The string is static.
#[unsafe(no_mangle)]
pub extern "C" fn toonbend_version() -> *const c_char {
    concat!(env!("CARGO_PKG_VERSION"), "\0").as_ptr().cast()
}

/// The message of the last call that failed on this thread, NUL-terminated UTF-8; "" before
/// any. It stays valid until the next failing call on the thread.
#[unsafe(no_mangle)]
pub extern "C" fn toonbend_last_error() -> *const c_char {
    guard::last_error()
}

/// The options that keep every setting of the rig: numbers NaN, words NULL, flags 0.
#[unsafe(no_mangle)]
pub extern "C" fn toonbend_options_default() -> ToonbendOptions {
    ToonbendOptions {
        b_max: f32::NAN,
        v_max: f32::NAN,
        hyper_blend: f32::NAN,
        smoothing: std::ptr::null(),
        curve: std::ptr::null(),
        motion_space: std::ptr::null(),
        flags: 0,
    }
}
