//! `ToonbendBender`: the real-time bender, fed each tick a pose or raw joints and the tick's
//! `dt`, writing its bends into a caller buffer. Nothing is allocated per tick: what C hands
//! in is copied through buffers the handle keeps.

use glam::Vec2;
use toonbend::BonePose;
use toonbend_embed::{Bender, rig};

use crate::ffi;
use crate::guard;
use crate::solve::read_options;
use crate::{ToonbendBonePose, ToonbendOptions, ToonbendRig, ToonbendStatus, ToonbendVec2};

/// A real-time bender (opaque), for one character. Used by one thread at a time. It keeps its
/// rig alive.
#[derive(Debug)]
pub struct ToonbendBender {
    bender: Bender,
    poses: Vec<BonePose>,
    joints: Vec<[Vec2; 2]>,
    points: ffi::PointScratch,
}

/// A bender for `rig` with `options` (NULL: a spring of 40 ms and the rig's settings) into
/// `*out`; free it with `toonbend_bender_free`. `TOONBEND_ERROR_ARGUMENT` for a smoothing
/// that looks ahead ("gaussian") or a flag of a clip's solve.
///
/// # Safety
/// `rig` is NULL or a live rig; `options` NULL or a valid `ToonbendOptions`; `out` NULL or
/// points to a writable pointer.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_bender_new(
    rig: *const ToonbendRig,
    options: *const ToonbendOptions,
    out: *mut *mut ToonbendBender,
) -> ToonbendStatus {
    guard::status(|| {
        // SAFETY: the caller's promises, passed on.
        let (r, words) = unsafe { (ffi::reference(rig, "rig")?, read_options(options)?) };
        ffi::given(out, "out")?;
        let bender = Bender::new(r.rig.clone(), words.realtime_options()?)?;
        let bones = r.rig.bones().len();
        let handle = ToonbendBender {
            bender,
            poses: Vec::with_capacity(bones),
            joints: Vec::with_capacity(bones),
            points: ffi::PointScratch::default(),
        };
        // SAFETY: as above.
        unsafe { ffi::hand_out(out, handle) }
    })
}

/// Frees a bender. NULL is nothing.
///
/// # Safety
/// `bender` is NULL or a bender from `toonbend_bender_new`, not freed before and not in use.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_bender_free(bender: *mut ToonbendBender) {
    // SAFETY: the caller's promise, passed on.
    guard::value((), || unsafe { ffi::free(bender) });
}

/// The bendable bones, one bend each in every update's output; 0 for NULL.
///
/// # Safety
/// `bender` is NULL or a live bender not in use on another thread.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_bender_bone_count(bender: *const ToonbendBender) -> usize {
    guard::value(0, || {
        // SAFETY: the caller's promise, passed on.
        unsafe { ffi::reference(bender, "bender") }.map_or(0, |b| b.bender.bones().len())
    })
}

/// The rig's index of the bone whose bend is at `column` of every update's output; `SIZE_MAX`
/// for NULL or past the last.
///
/// # Safety
/// `bender` is NULL or a live bender not in use on another thread.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_bender_bone(bender: *const ToonbendBender, column: usize) -> usize {
    guard::value(usize::MAX, || {
        // SAFETY: the caller's promise, passed on.
        unsafe { ffi::reference(bender, "bender") }
            .ok()
            .and_then(|b| b.bender.bones().get(column).map(|b| b.index()))
            .unwrap_or(usize::MAX)
    })
}

/// Ticks between a pose and its bends: 1 with "paper" smoothing, else 0; 0 for NULL.
///
/// # Safety
/// `bender` is NULL or a live bender not in use on another thread.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_bender_latency(bender: *const ToonbendBender) -> u32 {
    guard::value(0, || {
        // SAFETY: the caller's promise, passed on.
        unsafe { ffi::reference(bender, "bender") }.map_or(0, |b| b.bender.inner().latency())
    })
}

/// A tick: the world pose of every bone (`bones` entries, indexed like the rig's bones, as
/// `toonbend_rig_sample` writes them), `dt` seconds after the last tick (`dt <= 0` measures no
/// motion). The bends (radians) go into `bends`: `bends_len` floats, one per bendable bone,
/// or none when `bends` is NULL and `bends_len` 0. Nothing is ticked on an error.
///
/// # Safety
/// `bender` is NULL or a live bender not in use elsewhere; `pose` NULL or `bones` readable
/// poses; `bends` NULL or `bends_len` writable floats.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_bender_update_pose(
    bender: *mut ToonbendBender,
    pose: *const ToonbendBonePose,
    bones: usize,
    dt: f32,
    bends: *mut f32,
    bends_len: usize,
) -> ToonbendStatus {
    guard::status(|| {
        // SAFETY: the caller's promises, passed on.
        let (b, pose, bends) = unsafe {
            (
                ffi::exclusive(bender, "bender")?,
                ffi::slice(pose, bones, "pose")?,
                ffi::slice_mut(bends, bends_len, "bends")?,
            )
        };
        b.poses.clear();
        b.poses.extend(pose.iter().map(|p| BonePose {
            start: p.start.into(),
            end: p.end.into(),
            angle: p.angle,
            stretch: p.stretch,
        }));
        Ok(b.bender.update_pose(&b.poses, dt, bends)?)
    })
}

/// As `toonbend_bender_update_pose`, from raw joints: `joints_len` points, each bone's start
/// then end joint (2 per bone of the rig), for an engine that poses its own skeleton. Each
/// bone's angle and stretch are read off its joints.
///
/// # Safety
/// As `toonbend_bender_update_pose`, with `joints` NULL or `joints_len` readable points.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_bender_update_joints(
    bender: *mut ToonbendBender,
    joints: *const ToonbendVec2,
    joints_len: usize,
    dt: f32,
    bends: *mut f32,
    bends_len: usize,
) -> ToonbendStatus {
    guard::status(|| {
        // SAFETY: the caller's promises, passed on.
        let (b, joints, bends) = unsafe {
            (
                ffi::exclusive(bender, "bender")?,
                ffi::slice(joints, joints_len, "joints")?,
                ffi::slice_mut(bends, bends_len, "bends")?,
            )
        };
        if !joints.len().is_multiple_of(2) {
            return Err(toonbend_embed::Error::new(
                toonbend_embed::ErrorKind::Buffer,
                format!(
                    "joints: expected 2 points per bone (start, end), found {}",
                    joints.len()
                ),
            )
            .into());
        }
        b.joints.clear();
        b.joints
            .extend(joints.chunks_exact(2).map(|j| [j[0].into(), j[1].into()]));
        Ok(b.bender.update_joints(&b.joints, dt, bends)?)
    })
}

/// Forgets the past: the next tick is solved as a first one (every bone still). For a cut or
/// a teleport. NULL is nothing.
///
/// # Safety
/// `bender` is NULL or a live bender not in use elsewhere.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_bender_reset(bender: *mut ToonbendBender) {
    guard::value((), || {
        // SAFETY: the caller's promise, passed on.
        if let Ok(b) = unsafe { ffi::exclusive(bender, "bender") } {
            b.bender.reset();
        }
    });
}

/// Maps `count` bone-local points of bone `bone` (the rig's index; x along the bone, y
/// across, setup units) to world through its arc as of the last tick's bends, into `world`.
/// `TOONBEND_ERROR_ARGUMENT` before the first tick. Allocates nothing once it has mapped as
/// many points.
///
/// # Safety
/// `bender` is NULL or a live bender not in use elsewhere; `local` and `world` NULL (with
/// `count` 0) or pointing to `count` points, readable and writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn toonbend_bender_deform(
    bender: *mut ToonbendBender,
    bone: usize,
    local: *const ToonbendVec2,
    world: *mut ToonbendVec2,
    count: usize,
) -> ToonbendStatus {
    guard::status(|| {
        // SAFETY: the caller's promises, passed on.
        let b = unsafe { ffi::exclusive(bender, "bender") }?;
        let bone = rig::bone_at(b.bender.rig(), bone)?;
        let (bender, scratch) = (&mut b.bender, &mut b.points);
        // SAFETY: as above.
        unsafe { ffi::map_points(local, world, count, scratch, |l, w| bender.deform(bone, l, w)) }
    })
}
