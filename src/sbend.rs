//! S- and C-bends: a two-bone limb drawn as one smooth curve, sharing its tangent at the middle
//! joint (the G1 joint of Blender's B-Bones), with each bone's span a cubic between its joints.
//! An option beyond the paper, whose section 7 asks for S-shaped and asymmetric bends.
//!
//! The two bones' bends choose the curve: each bone's arc gives the tangents at its ends; the
//! outer ends keep them, and the middle joint takes their bisector, so a limb whose bones bend
//! the same way reads as a C and one whose bones bend opposite ways as an S. The joints stay
//! where the skeleton puts them.

use glam::Vec2;

use crate::bend::{ArcFrame, BoneArc, perp};

/// Samples of the arc-length table of a span.
const LENGTH_SAMPLES: usize = 16;

/// One bone's centreline as a cubic Bezier with given end tangents.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurveSpan {
    points: [Vec2; 4],
    front: f32,
    chord: f32,
    /// Arc length from the start at parameter i / LENGTH_SAMPLES.
    lengths: [f32; LENGTH_SAMPLES + 1],
}

impl CurveSpan {
    /// The span from `j1` to `j2` leaving `j1` along unit `t1` and arriving at `j2` along unit
    /// `t2`; `front` orients the offset `v` as on [`BoneArc`].
    #[must_use]
    pub fn new(j1: Vec2, j2: Vec2, t1: Vec2, t2: Vec2, front: f32) -> CurveSpan {
        let chord = j1.distance(j2);
        // The handle of a cubic that follows a circular arc turning by `turn`:
        // (4/3) tan(turn/4) R with R = L / (2 sin(turn/2)); L/3 as the turn goes to 0.
        let turn = t1.angle_to(t2).abs();
        let handle = if turn < 1e-4 {
            chord / 3.0
        } else {
            chord * (2.0 / 3.0) * (turn / 4.0).tan() / (turn / 2.0).sin()
        };
        let points = [j1, j1 + t1 * handle, j2 - t2 * handle, j2];
        let mut span = CurveSpan {
            points,
            front,
            chord,
            lengths: [0.0; LENGTH_SAMPLES + 1],
        };
        let mut last = j1;
        for i in 1..=LENGTH_SAMPLES {
            let p = span.at(i as f32 / LENGTH_SAMPLES as f32);
            span.lengths[i] = span.lengths[i - 1] + p.distance(last);
            last = p;
        }
        span
    }

    fn at(&self, s: f32) -> Vec2 {
        let [p0, p1, p2, p3] = self.points;
        let m = 1.0 - s;
        p0 * (m * m * m) + p1 * (3.0 * m * m * s) + p2 * (3.0 * m * s * s) + p3 * (s * s * s)
    }

    fn derivative(&self, s: f32) -> Vec2 {
        let [p0, p1, p2, p3] = self.points;
        let m = 1.0 - s;
        (p1 - p0) * (3.0 * m * m) + (p2 - p1) * (6.0 * m * s) + (p3 - p2) * (3.0 * s * s)
    }

    fn second_derivative(&self, s: f32) -> Vec2 {
        let [p0, p1, p2, p3] = self.points;
        (p2 - p1 * 2.0 + p0) * (6.0 * (1.0 - s)) + (p3 - p2 * 2.0 + p1) * (6.0 * s)
    }

    /// The Bezier control points: `j1`, two handles, `j2`.
    #[must_use]
    pub fn points(&self) -> [Vec2; 4] {
        self.points
    }

    /// The curve's length (from the table of [`CurveSpan::frame`]).
    #[must_use]
    pub fn length(&self) -> f32 {
        self.lengths[LENGTH_SAMPLES]
    }

    /// An upper bound, close but not proven, on how much [`CurveSpan::frame`] stretches a
    /// bone-local length for offsets `|v| <= max_abs_v`: the curve's length over the chord,
    /// times `1 + |v| kappa` at the largest curvature `kappa` sampled along the curve.
    /// What a flattener divides its tolerance by.
    #[must_use]
    pub fn stretch(&self, max_abs_v: f32) -> f32 {
        let along = if self.chord > 0.0 {
            self.length() / self.chord
        } else {
            1.0
        };
        let mut kappa = 0.0f32;
        for i in 0..=4 * LENGTH_SAMPLES {
            let s = i as f32 / (4 * LENGTH_SAMPLES) as f32;
            let d = self.derivative(s);
            let speed = d.length();
            if speed > 1e-6 * self.chord.max(1e-6) {
                kappa = kappa.max(d.perp_dot(self.second_derivative(s)).abs() / (speed * speed * speed));
            }
        }
        let most = along * (1.0 + max_abs_v.abs() * kappa);
        if most.is_finite() { most.max(1.0) } else { 1.0 }
    }

    /// The parameter whose arc length is the fraction `f` of the whole.
    fn parameter(&self, f: f32) -> f32 {
        let target = f * self.lengths[LENGTH_SAMPLES];
        let i = self
            .lengths
            .partition_point(|&l| l < target)
            .clamp(1, LENGTH_SAMPLES);
        let (a, b) = (self.lengths[i - 1], self.lengths[i]);
        let within = if b > a { (target - a) / (b - a) } else { 0.0 };
        (i as f32 - 1.0 + within) / LENGTH_SAMPLES as f32
    }

    /// Maps bone-local `(u, v)` (u along the chord from `j1`, v across toward the front) onto
    /// the curve: `u` as a fraction of the chord is the same fraction of the curve's length.
    /// Points before `j1` or past `j2` follow the end tangents.
    #[must_use]
    pub fn frame(&self, u: f32, v: f32) -> ArcFrame {
        let f = if self.chord > 0.0 { u / self.chord } else { 0.0 };
        let total = self.lengths[LENGTH_SAMPLES];
        let (base, tangent) = if f < 0.0 {
            let t = self.derivative(0.0).normalize_or(Vec2::X);
            (self.points[0] + t * (f * total), t)
        } else if f > 1.0 {
            let t = self.derivative(1.0).normalize_or(Vec2::X);
            (self.points[3] + t * ((f - 1.0) * total), t)
        } else {
            let s = self.parameter(f);
            (self.at(s), self.derivative(s).normalize_or(Vec2::X))
        };
        let normal = self.front * perp(tangent);
        ArcFrame {
            point: base + normal * v,
            tangent,
            normal,
        }
    }
}

/// The two spans of a limb whose bones follow `upper` and `lower` arcs: the outer ends keep
/// their arcs' tangents, the middle joint takes the bisector of the two arcs' tangents there.
#[must_use]
pub fn limb_spans(upper: &BoneArc, lower: &BoneArc) -> (CurveSpan, CurveSpan) {
    (
        bone_span(upper, None, Some(lower)),
        bone_span(lower, Some(upper), None),
    )
}

/// The tangent two arcs share where `first` ends and `second` starts: the bisector of their
/// own tangents there (the second's own when the two point straight back at each other).
#[must_use]
pub fn shared_tangent(first: &BoneArc, second: &BoneArc) -> Vec2 {
    let arrive = first.frame(first.length(), 0.0).tangent;
    let leave = second.frame(0.0, 0.0).tangent;
    (arrive + leave).normalize_or(leave)
}

/// The span of one bone of a chain, for chains of any length: its ends keep its arc's
/// tangents, except where a neighbour continues it (`before` ends where it starts, `after`
/// starts where it ends), where the two share [`shared_tangent`]. The spans of a chain built
/// bone by bone this way meet with one tangent at every inner joint.
#[must_use]
pub fn bone_span(arc: &BoneArc, before: Option<&BoneArc>, after: Option<&BoneArc>) -> CurveSpan {
    let start = arc.frame(0.0, 0.0);
    let end = arc.frame(arc.length(), 0.0);
    let t1 = before.map_or(start.tangent, |b| shared_tangent(b, arc));
    let t2 = after.map_or(end.tangent, |a| shared_tangent(arc, a));
    let front = arc.normal().dot(perp(arc.axis())).signum();
    CurveSpan::new(start.point, end.point, t1, t2, front)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn limb(k1: f32, k2: f32) -> (BoneArc, BoneArc) {
        let hip = Vec2::new(0.0, 100.0);
        let knee = Vec2::new(10.0, 60.0);
        let ankle = Vec2::new(0.0, 20.0);
        (
            BoneArc::new(hip, knee, 1.0, k1),
            BoneArc::new(knee, ankle, 1.0, k2),
        )
    }

    #[test]
    fn joints_stay_and_the_tangent_is_shared() {
        for (k1, k2) in [(0.5, 0.5), (0.6, -0.6), (0.0, 0.0), (-0.3, 0.8)] {
            let (a, b) = limb(k1, k2);
            let (s1, s2) = limb_spans(&a, &b);
            assert!(s1.frame(0.0, 0.0).point.distance(Vec2::new(0.0, 100.0)) < 1e-3);
            assert!(s1.frame(a.length(), 0.0).point.distance(Vec2::new(10.0, 60.0)) < 1e-3);
            assert!(s2.frame(0.0, 0.0).point.distance(Vec2::new(10.0, 60.0)) < 1e-3);
            assert!(s2.frame(b.length(), 0.0).point.distance(Vec2::new(0.0, 20.0)) < 1e-3);
            let t_in = s1.frame(a.length(), 0.0).tangent;
            let t_out = s2.frame(0.0, 0.0).tangent;
            assert!(t_in.distance(t_out) < 1e-3, "G1 at the joint for {k1}, {k2}");
        }
    }

    #[test]
    fn a_straight_bone_stays_straight() {
        let a = BoneArc::new(Vec2::ZERO, Vec2::new(0.0, -50.0), 1.0, 0.0);
        let b = BoneArc::new(Vec2::new(0.0, -50.0), Vec2::new(0.0, -100.0), 1.0, 0.0);
        let (s1, _) = limb_spans(&a, &b);
        for u in [0.0, 10.0, 25.0, 40.0] {
            let p = s1.frame(u, 3.0).point;
            assert!((p - Vec2::new(3.0, -u)).length() < 1e-2, "{p}");
        }
    }

    #[test]
    fn a_chain_of_three_shares_a_tangent_at_both_inner_joints() {
        let a = BoneArc::new(Vec2::ZERO, Vec2::new(30.0, 0.0), 1.0, 0.5);
        let b = BoneArc::new(Vec2::new(30.0, 0.0), Vec2::new(50.0, -20.0), 1.0, -0.4);
        let c = BoneArc::new(Vec2::new(50.0, -20.0), Vec2::new(55.0, -50.0), 1.0, 0.3);
        let (sa, sb, sc) = (
            bone_span(&a, None, Some(&b)),
            bone_span(&b, Some(&a), Some(&c)),
            bone_span(&c, Some(&b), None),
        );
        let tangent_at = |s: &CurveSpan, arc: &BoneArc, end: bool| {
            s.frame(if end { arc.length() } else { 0.0 }, 0.0).tangent
        };
        assert!(tangent_at(&sa, &a, true).distance(tangent_at(&sb, &b, false)) < 1e-4);
        assert!(tangent_at(&sb, &b, true).distance(tangent_at(&sc, &c, false)) < 1e-4);
        // The outer ends keep their own arcs' tangents.
        assert!(tangent_at(&sa, &a, false).distance(a.frame(0.0, 0.0).tangent) < 1e-4);
        assert!(tangent_at(&sc, &c, true).distance(c.frame(c.length(), 0.0).tangent) < 1e-4);
    }

    #[test]
    fn stretch_bounds_the_local_to_world_scale() {
        let (a, b) = limb(0.9, -0.6);
        let (s1, _) = limb_spans(&a, &b);
        let v = 6.0;
        let bound = s1.stretch(v);
        let step = a.length() / 400.0;
        for i in 0..400 {
            let u = i as f32 * step;
            for side in [-v, v] {
                let d = s1.frame(u + step, side).point.distance(s1.frame(u, side).point);
                assert!(d / step <= bound * 1.02, "at u = {u}: {} > {bound}", d / step);
            }
        }
        let straight = BoneArc::new(Vec2::ZERO, Vec2::new(0.0, -50.0), 1.0, 0.0);
        let s = bone_span(&straight, None, None);
        assert!((s.stretch(5.0) - 1.0).abs() < 1e-3);
    }

    #[test]
    fn opposite_bends_make_an_s() {
        let (a, b) = limb(0.7, -0.7);
        let (s1, s2) = limb_spans(&a, &b);
        // The upper span's middle lies on its arc's bulge side, the lower's on the other side.
        let side = |arc: &BoneArc, p: Vec2| (p - arc.point(0.0, 0.0)).dot(arc.normal());
        assert!(side(&a, s1.frame(a.length() / 2.0, 0.0).point) > 0.5);
        assert!(side(&b, s2.frame(b.length() / 2.0, 0.0).point) < -0.5);
    }
}
