//! The limb-bend math of Noble & Tang (2006) on a planar rig: one bone on one frame, the
//! hyperextension test and the arc that carries a bone's art. (The paper's smoothing rule,
//! over a bone's frames, is in [`crate::smoothing`].)
//!
//! This module depends on [`glam`] alone, so a game engine can take it without the rest of
//! the crate. Every rule follows `docs/bend-math.md` step by step; the numbered comments
//! below name its steps. Angles are radians; see the crate docs for the sign conventions.

use glam::Vec2;
use std::f32::consts::{FRAC_PI_2, FRAC_PI_4, PI, TAU};

/// Below `STILL_EPSILON * L` of motion in one frame a bone counts as still (spec step 2).
pub const STILL_EPSILON: f32 = 1e-9;

/// Below this |x| the series of `sin(x)/x` is used instead of the division.
const SINC_SERIES_BELOW: f32 = 1e-2;

/// The largest bend an arc draws, 340 degrees: at a full turn the circle through both joints
/// would need an infinite radius. [`BoneArc::new`] clamps to it.
pub const MAX_BEND: f32 = 340.0 * PI / 180.0;

/// What a bend is, by the sign of its `raw` value (spec step 9).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BendKind {
    /// The bone's middle bulges toward its front (`raw > 0`).
    Convex,
    /// The bone's middle bulges toward its back (`raw < 0`).
    Concave,
    /// The motion is exactly along or across the bone (`raw == 0`).
    None,
    /// The end joint did not move: no motion, no bend.
    Still,
}

impl BendKind {
    /// The lower-case name used in tables and files: `convex`, `concave`, `none`, `still`.
    #[must_use]
    pub fn as_str(self) -> &'static str {
        match self {
            BendKind::Convex => "convex",
            BendKind::Concave => "concave",
            BendKind::None => "none",
            BendKind::Still => "still",
        }
    }
}

/// The magnitude curve of equation 4, `raw` as a function of `gamma` before the sign rule.
///
/// Every curve is zero along the bone (`gamma = 0, pi`) and across it (`pi/2, 3pi/2`), peaks
/// at 1 halfway between, and is symmetric about each peak; the sign rule (step 6) is the same
/// for all of them.
///
/// The named curves have words, `paper`, `sin2` and `smoothstep`, read by `FromStr` and
/// written by `Display` (implemented in `words.rs`, since this module depends on glam alone);
/// a table is data, and has none.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum Curve {
    /// The paper's `(1 - cos 4x) / 2`.
    #[default]
    Paper,
    /// `|sin 2x|`: the paper's zeros and peaks with broader lobes, so a diagonal-ish motion
    /// bends more and only motion close to along or across the bone stays straight.
    Sin2,
    /// A smoothstep in the distance to the nearest zero: flatter near the zeros and the peak.
    Smoothstep,
    /// A user's table over the first half lobe, mirrored into a symmetric curve.
    Table(CurveTable),
}

/// A magnitude curve given as samples over the first half lobe, `gamma` from 0 to `pi/4`.
///
/// The curve is mirrored about `pi/4` and repeated every `pi/2`, so it is symmetric and zero
/// along and across the bone whatever the samples are between.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurveTable {
    samples: [f32; CurveTable::SAMPLES],
}

/// Why a curve table was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum CurveTableError {
    /// Fewer than two samples, or more than 1024.
    Count(usize),
    /// A sample outside 0 to 1, or not finite.
    Range {
        /// Which sample.
        index: usize,
        /// Its value.
        value: f32,
    },
    /// The first sample must be 0: no bend for motion along the bone.
    NotZeroAtZero(f32),
}

// Written out rather than derived: this module depends on glam alone.
impl std::fmt::Display for CurveTableError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CurveTableError::Count(n) => write!(f, "a curve table needs 2 to 1024 samples, found {n}"),
            CurveTableError::Range { index, value } => {
                write!(f, "sample {index} is {value}; samples must be from 0 to 1")
            }
            CurveTableError::NotZeroAtZero(v) => write!(
                f,
                "the first sample must be 0 (no bend for motion along the bone), found {v}"
            ),
        }
    }
}

impl std::error::Error for CurveTableError {}

impl CurveTable {
    /// Samples kept after resampling.
    pub const SAMPLES: usize = 33;

    /// A table from evenly spaced samples over `gamma` in `[0, pi/4]` (the first is at 0).
    ///
    /// # Errors
    /// When there are fewer than 2 or more than 1024 samples, a sample is outside `[0, 1]`,
    /// or the first is not 0.
    pub fn new(samples: &[f32]) -> Result<CurveTable, CurveTableError> {
        if !(2..=1024).contains(&samples.len()) {
            return Err(CurveTableError::Count(samples.len()));
        }
        for (index, &value) in samples.iter().enumerate() {
            if !(0.0..=1.0).contains(&value) {
                return Err(CurveTableError::Range { index, value });
            }
        }
        if samples[0] != 0.0 {
            return Err(CurveTableError::NotZeroAtZero(samples[0]));
        }
        let mut out = [0.0; CurveTable::SAMPLES];
        let last = (samples.len() - 1) as f32;
        for (i, slot) in out.iter_mut().enumerate() {
            let x = i as f32 / (CurveTable::SAMPLES - 1) as f32 * last;
            let k = (x.floor() as usize).min(samples.len() - 2);
            *slot = samples[k] + (samples[k + 1] - samples[k]) * (x - k as f32);
        }
        Ok(CurveTable { samples: out })
    }

    /// The value at `x` in `[0, 1]` of the half lobe.
    fn at(&self, x: f32) -> f32 {
        let f = x.clamp(0.0, 1.0) * (CurveTable::SAMPLES - 1) as f32;
        let k = (f.floor() as usize).min(CurveTable::SAMPLES - 2);
        self.samples[k] + (self.samples[k + 1] - self.samples[k]) * (f - k as f32)
    }
}

impl Curve {
    /// The curve's value at `gamma`, in `[0, 1]`.
    #[must_use]
    pub fn magnitude(self, gamma: f32) -> f32 {
        match self {
            // (1 - cos 4 gamma) / 2, written as the square it equals: one sine, which the solve
            // shares with its sign rule, and no cancellation near the zeros.
            Curve::Paper => (2.0 * gamma).sin().powi(2),
            Curve::Sin2 => (2.0 * gamma).sin().abs(),
            Curve::Smoothstep => {
                let x = half_lobe(gamma);
                x * x * (3.0 - 2.0 * x)
            }
            Curve::Table(table) => table.at(half_lobe(gamma)),
        }
    }
}

/// The distance of `gamma` to the nearest multiple of `pi/2`, as a fraction of `pi/4` (0..1).
fn half_lobe(gamma: f32) -> f32 {
    let q = gamma.rem_euclid(std::f32::consts::FRAC_PI_2);
    (q.min(std::f32::consts::FRAC_PI_2 - q) / FRAC_PI_4).clamp(0.0, 1.0)
}

/// The per-bone settings of the solve. Angles in radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BendParams {
    /// The largest bend, as the arc's central angle (radians).
    pub b_max: f32,
    /// The end-joint speed (rig units per second) at and above which the full `b_max` applies.
    pub v_max: f32,
    /// The child-joint threshold: below this angle `phi` the child skews the curve (radians).
    pub alpha: f32,
    /// `+1.0` favours concave bends when the joint is straighter than `alpha`, `-1.0` convex.
    pub child_bias: f32,
    /// `+1.0` or `-1.0`: which side of the bone is its front (the normal is `front * perp(a)`).
    pub front: f32,
    /// Frames per second of the sampled motion, to turn a frame's motion into a speed.
    pub fps: f32,
    /// The magnitude curve (default: the paper's).
    pub curve: Curve,
}

/// One bendable bone on one frame: its joints now and its end joint on the other sampled frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoneMotion {
    /// The hinge joint at the bone's start.
    pub j1: Vec2,
    /// The joint at the bone's end.
    pub j2: Vec2,
    /// `j2` on the next sampled frame (in causal mode, `j2` stepped forward by its motion from the previous frame).
    pub j2_next: Vec2,
    /// The end of the bone's child, if it has one.
    pub j3: Option<Vec2>,
}

/// Everything the solve found for one bone on one frame (spec steps 1-9).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BendSolution {
    /// End-joint speed in rig units per second.
    pub speed: f32,
    /// Direction of motion measured from the bone toward its front, in `[0, 2pi)`.
    pub theta: f32,
    /// The angle the limb turns at `j2`, when the bone has a child.
    pub phi: Option<f32>,
    /// The child's skew of the curve.
    pub skew: f32,
    /// `theta` skewed by the child (equation 5).
    pub gamma: f32,
    /// The signed curve value in `[-1, 1]` (equation 4 with its sign).
    pub raw: f32,
    /// `min(speed / v_max, 1)` (equation 6).
    pub factor: f32,
    /// The signed central angle of the arc, positive toward the front (radians).
    pub bend: f32,
    /// Convex, concave, none or still.
    pub kind: BendKind,
}

impl BendSolution {
    /// The solution of a bone that did not move.
    pub const STILL: BendSolution = BendSolution {
        speed: 0.0,
        theta: 0.0,
        phi: None,
        skew: 0.0,
        gamma: 0.0,
        raw: 0.0,
        factor: 0.0,
        bend: 0.0,
        kind: BendKind::Still,
    };
}

/// `perp(x, y) = (-y, x)`, the quarter turn of the spec.
#[inline]
#[must_use]
pub fn perp(v: Vec2) -> Vec2 {
    Vec2::new(-v.y, v.x)
}

/// The child angle `phi` and the skew it gives (spec step 4).
#[must_use]
pub fn child_skew(a: Vec2, j2: Vec2, j3: Vec2, alpha: f32, child_bias: f32) -> (f32, f32) {
    let e = (j3 - j2).normalize_or_zero();
    let phi = a.dot(e).clamp(-1.0, 1.0).acos();
    (phi, (alpha - phi).max(0.0) * child_bias)
}

/// `gamma` and the signed `raw` value for a motion direction `theta` and a skew (steps 5-7).
#[must_use]
pub fn interpolate(theta: f32, skew: f32, curve: Curve) -> (f32, f32) {
    // theta mod pi. For the solve's theta, in [0, 2 pi), the remainder is one exact subtraction
    // (what `rem_euclid` gives, without its division).
    let t = if (0.0..TAU).contains(&theta) {
        if theta >= PI { theta - PI } else { theta }
    } else {
        theta.rem_euclid(PI)
    };
    let gamma = if FRAC_PI_4 < t && t < 3.0 * FRAC_PI_4 {
        theta + skew
    } else {
        theta - skew
    };
    let s = (2.0 * gamma).sin();
    let sign = if s > 0.0 {
        1.0
    } else if s < 0.0 {
        -1.0
    } else {
        0.0
    };
    let magnitude = match curve {
        // Curve::magnitude's own formula, on the sine already taken.
        Curve::Paper => s.powi(2),
        _ => curve.magnitude(gamma),
    };
    (gamma, sign * magnitude)
}

/// `atan2(y, x)` in (-pi, pi], within 3e-7 radians (an f32 step near pi is 2.4e-7) of the
/// true angle: the solve's one
/// arctangent, here because the library's costs a third of the solve. Cephes' `atanf`
/// polynomial on `[0, 1]` (relative error under 2e-7), reduced by octant; a non-finite input or
/// the origin goes to the library.
fn atan2(y: f32, x: f32) -> f32 {
    let (ax, ay) = (x.abs(), y.abs());
    if !(ax.is_finite() && ay.is_finite()) || (ax == 0.0 && ay == 0.0) {
        return y.atan2(x);
    }
    // The angle from the nearer axis, t = tan of it in [0, 1].
    let steep = ay > ax;
    let t = if steep { ax / ay } else { ay / ax };
    // Cephes: above tan(pi/8), atan(t) = pi/4 + atan((t - 1) / (t + 1)).
    let (base, u) = if t > 0.414_213_57 {
        (FRAC_PI_4, (t - 1.0) / (t + 1.0))
    } else {
        (0.0, t)
    };
    let z = u * u;
    let poly = ((8.053_744_5e-2 * z - 1.387_768_6e-1) * z + 1.997_771_1e-1) * z - 3.333_295e-1;
    let mut angle = base + (poly * z * u + u);
    if steep {
        angle = FRAC_PI_2 - angle;
    }
    if x < 0.0 {
        angle = PI - angle;
    }
    if y < 0.0 { -angle } else { angle }
}

/// Solves one bone on one frame: the spec's steps 1 to 9.
///
/// `motion.j1 != motion.j2` is required (a zero-length bone is rejected when a rig loads);
/// for a degenerate bone the result is [`BendSolution::STILL`], never a NaN.
#[must_use]
pub fn solve(motion: &BoneMotion, params: &BendParams) -> BendSolution {
    // 1. The bone's axis and front normal.
    let chord = motion.j2 - motion.j1;
    let length = chord.length();
    if length.is_nan() || length <= 0.0 {
        return BendSolution::STILL;
    }
    let a = chord / length;
    let n = params.front * perp(a);
    // 2. Motion of the end joint, and speed in rig units per second.
    let delta = motion.j2_next - motion.j2;
    let moved = delta.length();
    if moved <= STILL_EPSILON * length || moved.is_nan() {
        return BendSolution::STILL;
    }
    let speed = moved * params.fps;
    // 3. Direction of motion, measured from the bone toward its front.
    let b = delta / moved;
    // atan2 gives (-pi, pi]: into [0, 2 pi) as `rem_euclid(TAU)` would, without its division.
    let theta = atan2(b.dot(n), b.dot(a));
    let theta = if theta < 0.0 { theta + TAU } else { theta };
    // The sum can round up to exactly TAU for tiny negative angles.
    let theta = if theta >= TAU { 0.0 } else { theta };
    // 4. Child influence.
    let (phi, skew) = match motion.j3 {
        Some(j3) => {
            let (phi, skew) = child_skew(a, motion.j2, j3, params.alpha, params.child_bias);
            (Some(phi), skew)
        }
        None => (None, 0.0),
    };
    // 5-7. Skewed direction, sign and magnitude.
    let (gamma, raw) = interpolate(theta, skew, params.curve);
    // 8. Speed factor.
    let factor = if params.v_max > 0.0 {
        (speed / params.v_max).min(1.0)
    } else {
        1.0
    };
    // 9. The bend as the arc's central angle.
    let bend = params.b_max * factor * raw;
    let kind = if raw > 0.0 {
        BendKind::Convex
    } else if raw < 0.0 {
        BendKind::Concave
    } else {
        BendKind::None
    };
    BendSolution {
        speed,
        theta,
        phi,
        skew,
        gamma,
        raw,
        factor,
        bend,
        kind,
    }
}

/// The interior angle at hinge `j1` between `j0` and `j2`: `pi` when the limb is straight.
///
/// Zero when either bone has no length.
#[must_use]
pub fn interior_angle(j0: Vec2, j1: Vec2, j2: Vec2) -> f32 {
    let p = (j0 - j1).normalize_or_zero();
    let q = (j2 - j1).normalize_or_zero();
    if p == Vec2::ZERO || q == Vec2::ZERO {
        return 0.0;
    }
    p.dot(q).clamp(-1.0, 1.0).acos()
}

/// Whether a hinge with this interior angle is at or past its `limit`, within `tolerance`.
#[must_use]
pub fn is_hyperextended(interior: f32, limit: f32, tolerance: f32) -> bool {
    interior >= limit - tolerance
}

/// `sin(x) / x`, exact at and near zero.
#[inline]
#[must_use]
pub fn sinc(x: f32) -> f32 {
    if x.abs() < SINC_SERIES_BELOW {
        let x2 = x * x;
        1.0 - x2 / 6.0 * (1.0 - x2 / 20.0)
    } else {
        x.sin() / x
    }
}

/// A bone's art carried on the circular arc through its two joints (spec, "The arc").
///
/// Points are given in bone-local `(u, v)`: `u` along the chord from `j1`, `v` across it
/// toward the bone's front. The chord is preserved, so art stays attached at the joints.
/// Continuous as `bend -> 0`, where it is the straight bone.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoneArc {
    mid: Vec2,
    axis: Vec2,
    normal: Vec2,
    length: f32,
    bend: f32,
}

/// A point on an arc with the arc's direction there: what a deformer needs to offset a stroke.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArcFrame {
    /// The mapped point.
    pub point: Vec2,
    /// The unit tangent of the arc at the point, in the direction of growing `u`.
    pub tangent: Vec2,
    /// The unit direction of growing `v` at the point (toward the front).
    pub normal: Vec2,
}

impl BoneArc {
    /// The arc of central angle `bend` (radians, positive toward `front`) through `j1` and `j2`.
    ///
    /// `bend` is clamped to [`MAX_BEND`] either way (a NaN bend draws straight). A zero-length
    /// bone maps everything to `j1`.
    #[must_use]
    pub fn new(j1: Vec2, j2: Vec2, front: f32, bend: f32) -> BoneArc {
        let chord = j2 - j1;
        let length = chord.length();
        let axis = if length > 0.0 && length.is_finite() {
            chord / length
        } else {
            Vec2::X
        };
        BoneArc {
            mid: (j1 + j2) * 0.5,
            axis,
            normal: front * perp(axis),
            length,
            bend: if bend.is_nan() {
                0.0
            } else {
                bend.clamp(-MAX_BEND, MAX_BEND)
            },
        }
    }

    /// The chord length `L`.
    #[must_use]
    pub fn length(&self) -> f32 {
        self.length
    }

    /// The central angle.
    #[must_use]
    pub fn bend(&self) -> f32 {
        self.bend
    }

    /// The unit chord direction `a`.
    #[must_use]
    pub fn axis(&self) -> Vec2 {
        self.axis
    }

    /// The unit front normal `n`.
    #[must_use]
    pub fn normal(&self) -> Vec2 {
        self.normal
    }

    /// The arc's height at its middle, `(L/2) tan(k/4)`.
    #[must_use]
    pub fn sagitta(&self) -> f32 {
        self.length * 0.5 * (self.bend * 0.25).tan()
    }

    /// Maps bone-local `(u, v)` onto the arc.
    #[must_use]
    pub fn point(&self, u: f32, v: f32) -> Vec2 {
        self.frame(u, v).point
    }

    /// Maps bone-local `(u, v)` onto the arc, with the arc's tangent and normal there.
    #[must_use]
    pub fn frame(&self, u: f32, v: f32) -> ArcFrame {
        if self.length <= 0.0 {
            return ArcFrame {
                point: self.mid,
                tangent: self.axis,
                normal: self.normal,
            };
        }
        let k = self.bend;
        let l = self.length;
        let s = u / l;
        let psi = (s - 0.5) * k;
        let (sin_psi, cos_psi) = psi.sin_cos();
        let half = 0.5 * k;
        let sinc_half = sinc(half);
        // R sin(psi) and R (cos(psi) - cos(k/2)), with R = L / (2 sin(k/2)), written through
        // sinc so that nothing divides by a small sine (see docs/bend-math.md).
        let r_sin_psi = l * (s - 0.5) * sinc(psi) / sinc_half;
        let r_cos_gap = l * s * (1.0 - s) * half * sinc(s * half) * sinc((1.0 - s) * half) / sinc_half;
        let x_a = r_sin_psi + v * sin_psi;
        let x_n = r_cos_gap + v * cos_psi;
        let bent = ArcFrame {
            point: self.mid + x_a * self.axis + x_n * self.normal,
            tangent: cos_psi * self.axis - sin_psi * self.normal,
            normal: sin_psi * self.axis + cos_psi * self.normal,
        };
        if bent.point.is_finite() && bent.tangent.is_finite() && bent.normal.is_finite() {
            bent
        } else {
            // A point so far beyond a chord so short that `u / L` overflows: at that scale
            // the arc cannot be told from its chord, so the point is carried straight.
            ArcFrame {
                point: self.mid + (u - 0.5 * l) * self.axis + v * self.normal,
                tangent: self.axis,
                normal: self.normal,
            }
        }
    }
}

#[cfg(test)]
mod tests;
