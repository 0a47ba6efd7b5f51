//! Rubber-hose limbs: a two-bone chain drawn as one curve of fixed length from its root joint
//! to its end joint, whatever the middle joint does, as the After Effects and Cavalry hose
//! rigs draw limbs. An option beyond the paper; the paper's motion bends still shape it.
//!
//! The curve is made of pieces of constant curvature, in the hose's own frame (it leaves its
//! root along +x):
//! - `roundness` r splits each half of the hose (a half per bone, by the bones' setup lengths)
//!   into a straight end piece, `(1 - r)` of the half, and its share of one middle arc, `r` of
//!   the whole, which turns by the hose's bend `beta`. `r = 0` is the two bones' straight
//!   segments meeting at a corner, `r = 1` one arc;
//! - the paper's motion bend of each bone is added as a uniform turn over that bone's half,
//!   so a limb that swings fast trails as the paper's arcs do, and one that only folds bends
//!   as a plain hose.
//!
//! `beta` is solved so that the curve's chord is the distance between the joints: the hose
//! keeps its length while the joints are closer than it. A similarity (a turn and a scale)
//! then puts the curve's ends on the joints: the scale is 1 while the hose reaches, above 1
//! when it stretches past its length, and below 1 only while it flops through straight or
//! `realism` softens the straightening.

use glam::Vec2;

use crate::bend::{ArcFrame, perp};
use crate::rig2d::{HoseSettings, Overshoot};

/// Pieces of one curve: two straight ends and the middle arc split at the bones' meeting.
const PIECES: usize = 4;

/// Bisection steps of the bend's solve: the chord within 2^-40 of its range.
const SOLVE_STEPS: usize = 40;

/// Samples of the search for where the chord stops shrinking as the bend grows.
const BRACKET_SAMPLES: usize = 48;

/// The largest bend of the hose's middle (radians): past a full turn the hose would cross
/// itself.
const MAX_BETA: f32 = 2.0 * std::f32::consts::PI;

/// With `realism` 0, the straightening is eased over the last this fraction of the reach.
const SOFT_REACH: f32 = 0.35;

#[derive(Clone, Copy, Debug, PartialEq, Default)]
struct Piece {
    /// Arc length where the piece starts.
    s0: f32,
    /// Start point (hose frame).
    start: Vec2,
    /// Direction angle at the start.
    angle: f32,
    /// Curvature (turn per unit length, counter-clockwise positive).
    kappa: f32,
}

impl Piece {
    fn at(&self, ds: f32) -> (Vec2, f32) {
        let end = self.angle + self.kappa * ds;
        let p = if (self.kappa * ds).abs() < 1e-6 {
            // Second-order: exact enough for a turn this small.
            let mid = self.angle + 0.5 * self.kappa * ds;
            self.start + Vec2::from_angle(mid) * ds
        } else {
            let (s0, c0) = self.angle.sin_cos();
            let (s1, c1) = end.sin_cos();
            self.start + Vec2::new(s1 - s0, c0 - c1) / self.kappa
        };
        (p, end)
    }
}

/// The pieces of a hose in its own frame for a middle bend `beta` (signed, counter-clockwise
/// positive), and the chord from its start to its end.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Profile {
    pieces: [Piece; PIECES],
    /// Turn at the meeting of the halves (a corner): all of `beta` when the roundness is 0.
    corner: f32,
    length: f32,
    end: Vec2,
    end_angle: f32,
}

/// What a hose is built from, besides its joints and its side.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HoseInput {
    /// The hose's length along each bone's half (sums to the hose's length).
    pub halves: [f32; 2],
    /// The hose's settings (roundness, realism, what it does past its length).
    pub settings: HoseSettings,
    /// The paper's motion turn of each half (radians, counter-clockwise positive in world).
    pub motion: [f32; 2],
}

impl HoseInput {
    fn profile(&self, beta: f32) -> Profile {
        let r = self.settings.roundness.clamp(0.0, 1.0);
        let [h1, h2] = self.halves.map(|h| h.max(0.0));
        let length = h1 + h2;
        let (a1, a2) = ((1.0 - r) * h1, (1.0 - r) * h2);
        let arc = length - a1 - a2;
        // A middle shorter than this is a corner: its curvature would overflow.
        let sharp = arc <= 1e-6 * length.max(1e-6);
        let base = if sharp { 0.0 } else { beta / arc };
        let m1 = if h1 > 0.0 { self.motion[0] / h1 } else { 0.0 };
        let m2 = if h2 > 0.0 { self.motion[1] / h2 } else { 0.0 };
        let bounds = [
            (0.0, a1, m1),
            (a1, h1, m1 + base),
            (h1, length - a2, m2 + base),
            (length - a2, length, m2),
        ];
        let corner = if sharp { beta } else { 0.0 };
        let mut pieces = [Piece::default(); PIECES];
        let (mut at, mut angle) = (Vec2::ZERO, 0.0f32);
        for (i, &(s0, s1, kappa)) in bounds.iter().enumerate() {
            if i == 2 {
                angle += corner;
            }
            pieces[i] = Piece {
                s0,
                start: at,
                angle,
                kappa,
            };
            (at, angle) = pieces[i].at((s1 - s0).max(0.0));
        }
        Profile {
            pieces,
            corner,
            length,
            end: at,
            end_angle: angle,
        }
    }

    fn chord(&self, beta: f32) -> f32 {
        self.profile(beta).end.length()
    }

    /// The bend whose chord is largest: the straightest this hose gets with its motion turns
    /// (0 without them), found by a golden-section search.
    fn straightest(&self) -> f32 {
        if self.motion == [0.0; 2] {
            return 0.0;
        }
        let g = 0.5 * (5f32.sqrt() - 1.0);
        let (mut lo, mut hi) = (-std::f32::consts::PI, std::f32::consts::PI);
        for _ in 0..SOLVE_STEPS {
            let (x1, x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
            if self.chord(x1) < self.chord(x2) {
                lo = x1;
            } else {
                hi = x2;
            }
        }
        0.5 * (lo + hi)
    }

    /// The bend on side `sign` (+1 counter-clockwise) from `from` whose chord is `target`, or
    /// where the chord stops shrinking when it cannot get that short.
    fn solve(&self, from: f32, sign: f32, target: f32) -> f32 {
        let step = MAX_BETA / BRACKET_SAMPLES as f32;
        let (mut lo, mut lo_chord) = (from, self.chord(from));
        if lo_chord <= target {
            return from;
        }
        for i in 1..=BRACKET_SAMPLES {
            let hi = from + sign * step * i as f32;
            let c = self.chord(hi);
            if c <= target {
                let (mut a, mut b) = (lo, hi);
                for _ in 0..SOLVE_STEPS {
                    let m = 0.5 * (a + b);
                    if self.chord(m) > target {
                        a = m;
                    } else {
                        b = m;
                    }
                }
                return 0.5 * (a + b);
            }
            if c >= lo_chord {
                // The chord grows again: this is as short as the hose can fold.
                return lo;
            }
            (lo, lo_chord) = (hi, c);
        }
        lo
    }
}

/// Eases the reach `x` (distance over the hose's straightest chord, in 0..1) toward 1 so that
/// the bend reaches 0 with a finite slope instead of a square root's: the identity below the
/// eased zone, then a cubic meeting 1 with zero slope. `realism` 1 is the identity (the snap
/// of two-bone IK), 0 eases over the last 35% of the reach.
#[must_use]
pub fn ease_reach(x: f32, realism: f32) -> f32 {
    let width = SOFT_REACH * (1.0 - realism.clamp(0.0, 1.0));
    let x0 = 1.0 - width;
    if width <= 0.0 || x <= x0 {
        return x.min(1.0);
    }
    let t = ((x - x0) / width).min(1.0);
    // h(0) = 0, h'(0) = 1, h(1) = 1, h'(1) = 0.
    x0 + width * (t + t * t - t * t * t)
}

/// One hose on one frame: its curve in world space, parameterised by arc length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HoseCurve {
    profile: Profile,
    origin: Vec2,
    /// Hose frame to world: a turn and a scale, as a complex multiplier.
    turn: Vec2,
    scale: f32,
}

impl HoseCurve {
    /// The hose from `root` to `end` (the chain's root and end joints) with `input`, bulging
    /// to the left of the line from `root` to `end` by `side` (+1 left, -1 right, between
    /// them the hose passes through its straightest shape at 0).
    #[must_use]
    pub fn new(root: Vec2, end: Vec2, side: f32, input: &HoseInput) -> HoseCurve {
        let side = if side.is_finite() {
            side.clamp(-1.0, 1.0)
        } else {
            1.0
        };
        let d = root.distance(end);
        let straight = input.straightest();
        let widest = input.chord(straight);
        let beta = if side == 0.0 || widest <= 0.0 {
            straight
        } else {
            let x = ease_reach(d / widest, input.settings.realism);
            // Bulging left means heading left first, then turning clockwise.
            let full = input.solve(straight, -side.signum(), x * widest);
            straight + side.abs() * (full - straight)
        };
        let profile = input.profile(beta);
        let chord = profile.end.length();
        let mut scale = if chord > 1e-9 { d / chord } else { 1.0 };
        if input.settings.overshoot == Overshoot::Clamp {
            scale = scale.min(1.0);
        }
        let world = if d > 1e-9 { (end - root) / d } else { Vec2::X };
        let local = if chord > 1e-9 {
            profile.end / chord
        } else {
            Vec2::X
        };
        // world * conj(local): the turn that lays the hose's chord along root -> end.
        let turn = Vec2::new(
            world.x * local.x + world.y * local.y,
            world.y * local.x - world.x * local.y,
        );
        HoseCurve {
            profile,
            origin: root,
            turn,
            scale: if scale.is_finite() { scale } else { 1.0 },
        }
    }

    /// The hose's length as set (its halves' sum), before any stretch.
    #[must_use]
    pub fn length(&self) -> f32 {
        self.profile.length
    }

    /// How much longer than its set length the hose is drawn: above 1 when stretched, below
    /// 1 while it flops or eases straight.
    #[must_use]
    pub fn scale(&self) -> f32 {
        self.scale
    }

    /// How the width follows the stretch: thinner by the stretch, so a stretched hose keeps
    /// its body's area; unchanged when the hose is not longer than its length.
    #[must_use]
    pub fn width_scale(&self) -> f32 {
        if self.scale > 1.0 { 1.0 / self.scale } else { 1.0 }
    }

    /// The largest curvature of the curve in world space (1 / the tightest radius); a corner
    /// counts as none (the tube rounds it).
    #[must_use]
    pub fn max_curvature(&self) -> f32 {
        let k = self
            .profile
            .pieces
            .iter()
            .map(|p| p.kappa.abs())
            .fold(0.0, f32::max);
        k / self.scale.max(1e-6)
    }

    /// Whether the hose has a corner where its halves meet (roundness 0, bent).
    #[must_use]
    pub fn has_corner(&self) -> bool {
        self.profile.corner != 0.0
    }

    fn place(&self, local: Vec2) -> Vec2 {
        let l = local * self.scale;
        self.origin
            + Vec2::new(
                self.turn.x * l.x - self.turn.y * l.y,
                self.turn.y * l.x + self.turn.x * l.y,
            )
    }

    fn turn_dir(&self, angle: f32) -> Vec2 {
        let a = Vec2::from_angle(angle);
        Vec2::new(
            self.turn.x * a.x - self.turn.y * a.y,
            self.turn.y * a.x + self.turn.x * a.y,
        )
    }

    /// The point and unit tangent at arc length `s` (set-length units) along the hose; past
    /// its ends the hose goes on straight along its end tangents. At the corner of a sharp
    /// hose, `s` at the meeting belongs to the second half.
    #[must_use]
    pub fn at(&self, s: f32) -> (Vec2, Vec2) {
        let p = &self.profile;
        let (local, angle) = if s <= 0.0 {
            let a = p.pieces[0].angle;
            (Vec2::from_angle(a) * s, a)
        } else if s >= p.length {
            (
                p.end + Vec2::from_angle(p.end_angle) * (s - p.length),
                p.end_angle,
            )
        } else {
            let i = p.pieces.iter().rposition(|q| q.s0 <= s).unwrap_or(0);
            p.pieces[i].at(s - p.pieces[i].s0)
        };
        (self.place(local), self.turn_dir(angle))
    }

    /// The world point of a hose-frame offset: `s` along the hose, `v` across it to the left
    /// of its tangent, the width scaled by [`HoseCurve::width_scale`].
    #[must_use]
    pub fn frame(&self, s: f32, v: f32, front: f32) -> ArcFrame {
        let (point, tangent) = self.at(s);
        let left = perp(tangent);
        ArcFrame {
            point: point + left * (v * self.width_scale()),
            tangent,
            normal: front * left,
        }
    }
}

/// One bone's share of a hose: where its setup length lies along the hose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HoseSpan {
    /// The chain's hose.
    pub curve: HoseCurve,
    /// Hose arc length where this bone's art starts.
    pub start: f32,
    /// Hose length per setup unit along the bone.
    pub rate: f32,
    /// The bone's front (`+1` or `-1`), which orients the frame's normal as on an arc.
    pub front: f32,
}

impl HoseSpan {
    /// Maps a bone-local point (x along the bone, y across, setup units) onto the hose.
    #[must_use]
    pub fn frame(&self, local: Vec2) -> ArcFrame {
        self.curve
            .frame(self.start + local.x * self.rate, local.y, self.front)
    }

    /// The derivative of [`HoseSpan::frame`]'s point along the bone (not of unit length).
    #[must_use]
    pub fn direction(&self, local: Vec2) -> Vec2 {
        let (_, tangent) = self.curve.at(self.start + local.x * self.rate);
        tangent * (self.rate * self.curve.scale)
    }
}

#[cfg(test)]
mod tests;
