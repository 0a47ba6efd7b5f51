//! A stroke's path: its SVG path data read into absolute segments in the bone's (or chain's)
//! local frame. [`StrokePath::parse`] reads it (the loader does, once, for every stroke);
//! the geometry flattens it.
//!
//! Coordinates are `f64`, the precision they were read in: relative moves add up as any SVG
//! reader adds them, and the geometry flattens in `f64` too.

use glam::DVec2;

/// A radius at most this small draws the arc as a straight line (SVG draws a zero radius
/// so; the geometry's arc conversion treats radii this small as zero).
pub const STRAIGHT_ARC_RADIUS: f64 = 1e-5;

/// One segment of a [`StrokePath`]. Every point is absolute; `H`/`V` are lines, and the
/// smooth `S`/`T` have their reflected control points written out.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PathSegment {
    /// Starts a subpath at the point.
    MoveTo(DVec2),
    /// A straight line to the point.
    LineTo(DVec2),
    /// A quadratic Bezier curve: its control point, then its end.
    QuadTo(DVec2, DVec2),
    /// A cubic Bezier curve: its two control points, then its end.
    CubicTo(DVec2, DVec2, DVec2),
    /// An elliptical arc from the current point, as SVG's `A` gives it.
    ArcTo(EllipticalArc),
    /// A straight line back to the subpath's start, closing it.
    Close,
}

/// An elliptical arc in SVG's endpoint form: where it ends, on which ellipse, and which of
/// the four arcs through both ends it is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EllipticalArc {
    /// The ellipse's radii as written: their signs do not matter, and radii too small to
    /// reach from one end to the other are scaled up until they do (as SVG says).
    pub radii: DVec2,
    /// The angle from the frame's x axis to the ellipse's, radians.
    pub x_rotation: f64,
    /// The arc that sweeps more than half a turn.
    pub large_arc: bool,
    /// The arc that runs at increasing angles (from +x toward +y).
    pub sweep: bool,
    /// The end.
    pub to: DVec2,
}

/// An arc in centre form: the result of SVG's conversion from the endpoint form (SVG 1.1,
/// implementation notes F.6.5 and F.6.6).
#[derive(Clone, Copy, Debug, PartialEq)]
struct CentreArc {
    centre: DVec2,
    radii: DVec2,
    /// The x axis of the ellipse: `(cos, sin)` of the rotation.
    axis: DVec2,
    start_angle: f64,
    sweep_angle: f64,
}

impl CentreArc {
    /// The point at angle `t` of the ellipse.
    fn at(&self, t: f64) -> DVec2 {
        let (s, c) = t.sin_cos();
        let local = DVec2::new(self.radii.x * c, self.radii.y * s);
        self.centre + self.axis.rotate(local)
    }

    /// Whether angle `t` lies on the arc.
    fn covers(&self, t: f64) -> bool {
        let tau = std::f64::consts::TAU;
        let from_start = if self.sweep_angle >= 0.0 {
            (t - self.start_angle).rem_euclid(tau)
        } else {
            (self.start_angle - t).rem_euclid(tau)
        };
        from_start <= self.sweep_angle.abs()
    }
}

impl EllipticalArc {
    /// Whether the arc from `from` is drawn as a straight line: a radius of (nearly) zero,
    /// or both ends at one point.
    #[must_use]
    pub fn is_straight(&self, from: DVec2) -> bool {
        self.radii.x.abs() <= STRAIGHT_ARC_RADIUS
            || self.radii.y.abs() <= STRAIGHT_ARC_RADIUS
            || from == self.to
    }

    /// The smallest box that holds the arc drawn from `from`: its lowest and highest x and
    /// y. Not finite when the numbers overflow.
    #[must_use]
    pub fn bounds(&self, from: DVec2) -> (DVec2, DVec2) {
        let (mut lo, mut hi) = (from.min(self.to), from.max(self.to));
        let Some(arc) = self.centre_form(from) else {
            return (lo, hi);
        };
        let finite = arc.centre.is_finite() && arc.radii.is_finite();
        if !(finite && arc.start_angle.is_finite() && arc.sweep_angle.is_finite()) {
            return (DVec2::splat(f64::NAN), DVec2::splat(f64::NAN));
        }
        // Where the ellipse's x and y are extreme: x'(t) = 0 and y'(t) = 0, half a turn apart.
        let (rx, ry) = (arc.radii.x, arc.radii.y);
        let (cos, sin) = (arc.axis.x, arc.axis.y);
        let tx = (-ry * sin).atan2(rx * cos);
        let ty = (ry * cos).atan2(rx * sin);
        for t in [tx, ty] {
            for t in [t, t + std::f64::consts::PI] {
                if arc.covers(t) {
                    let p = arc.at(t);
                    lo = lo.min(p);
                    hi = hi.max(p);
                }
            }
        }
        (lo, hi)
    }

    /// The centre form of the arc from `from`; `None` when it is drawn straight.
    fn centre_form(&self, from: DVec2) -> Option<CentreArc> {
        if self.is_straight(from) {
            return None;
        }
        let mut radii = self.radii.abs();
        let axis = DVec2::from_angle(self.x_rotation);
        // F.6.5.1: the half chord in the ellipse's axes.
        let p = DVec2::new(axis.x, -axis.y).rotate(0.5 * (from - self.to));
        // F.6.6.2: radii too small to span the chord are scaled up.
        let reach = (p.x / radii.x).powi(2) + (p.y / radii.y).powi(2);
        if reach > 1.0 {
            radii *= reach.sqrt();
        }
        // F.6.5.2: the centre in the ellipse's axes.
        let (rxpy, rypx) = (radii.x * p.y, radii.y * p.x);
        let sum = rxpy * rxpy + rypx * rypx;
        let rxry = radii.x * radii.y;
        let sign = if self.large_arc == self.sweep { -1.0 } else { 1.0 };
        let k = sign * ((rxry * rxry - sum) / sum).abs().sqrt();
        let c = DVec2::new(k * rxpy / radii.y, -k * rypx / radii.x);
        // F.6.5.3 and F.6.5.5-6: the centre in the frame, and the angles.
        let centre = axis.rotate(c) + 0.5 * (from + self.to);
        let start = DVec2::new((p.x - c.x) / radii.x, (p.y - c.y) / radii.y);
        let end = DVec2::new((-p.x - c.x) / radii.x, (-p.y - c.y) / radii.y);
        let start_angle = start.y.atan2(start.x);
        let tau = std::f64::consts::TAU;
        let mut sweep_angle = (end.y.atan2(end.x) - start_angle) % tau;
        if self.sweep && sweep_angle < 0.0 {
            sweep_angle += tau;
        } else if !self.sweep && sweep_angle > 0.0 {
            sweep_angle -= tau;
        }
        Some(CentreArc {
            centre,
            radii,
            axis,
            start_angle,
            sweep_angle,
        })
    }
}

/// A stroke's path: subpaths, each opened by a [`PathSegment::MoveTo`].
#[derive(Clone, Debug, PartialEq, Default)]
pub struct StrokePath {
    pub(crate) segments: Vec<PathSegment>,
}

impl StrokePath {
    /// The segments in order; the first is a [`PathSegment::MoveTo`].
    #[must_use]
    pub fn segments(&self) -> &[PathSegment] {
        &self.segments
    }
}
