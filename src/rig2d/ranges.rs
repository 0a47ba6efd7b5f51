//! The ranges every number of a [`Rig`](super::Rig) lies in: the loader refuses a file
//! outside them, and what reads a rig (the solve, the geometry) may rely on them.
//!
//! They are wide enough for any drawing (a million rig units, a million degrees) and narrow
//! enough that nothing computed from them overflows a 32-bit float: a chain of 64 bones, each
//! offset, translated and stretched to its largest, stays below 1e12, where `f32` still has
//! 26 orders of magnitude to spare.

/// Largest magnitude of a coordinate, length, width, translation or angle in degrees.
pub const MAX_COORD: f32 = 1e6;

/// Largest factor of a `stretch` key.
pub const MAX_STRETCH: f32 = 1000.0;

/// Largest frames per second.
pub const MAX_FPS: f32 = 1000.0;

/// Largest magnitude of a Bezier curve's `cy1` and `cy2` (its overshoot).
pub const MAX_CURVE_Y: f32 = 100.0;

/// Largest magnitude of an override's `scale` key.
pub const MAX_BEND_SCALE: f32 = 100.0;

/// Largest magnitude of an override's `add` or `replace` key, in degrees: the largest bend
/// drawn ([`crate::bend::MAX_BEND`]).
pub const MAX_BEND_DEG: f32 = 340.0;
