//! Cubic Beziers fitted to a bent curve given only as a function of its parameter: the ends
//! and end directions are the curve's, the handle lengths put the cubic's midpoint on the
//! curve's (exact to the sixth order for a circular arc), and a curve is cut into as many
//! equal pieces as keep every sample within the tolerance.

use glam::Vec2;

/// A cubic Bezier: start, two handles, end.
pub(super) type Cubic = [Vec2; 4];

/// The most pieces one curve is cut into: far more than any sane tolerance asks for, so a
/// curve that cannot be fitted (a NaN map, a cusp) still ends.
const MAX_PIECES: usize = 64;

/// Where along a piece the fit is checked, besides its ends and its midpoint (which it meets).
const CHECKS: [f32; 6] = [0.125, 0.25, 0.375, 0.625, 0.75, 0.875];

/// A curve's parameter step for its derivatives, as a fraction of the piece fitted: large
/// enough that the difference of two `f32` world points keeps its direction, small enough
/// that the truncation error is far under any tolerance.
const STEP: f32 = 1e-2;

/// The direction of `f` at `t`, from differences that stay inside `[lo, hi]`.
pub(super) fn derivative(f: &dyn Fn(f32) -> Vec2, t: f32, lo: f32, hi: f32) -> Vec2 {
    let h = STEP * (hi - lo);
    // Third order at the ends (exact for a cubic), second in between.
    if t - h < lo {
        (f(t) * -11.0 + f(t + h) * 18.0 - f(t + 2.0 * h) * 9.0 + f(t + 3.0 * h) * 2.0) / (6.0 * h)
    } else if t + h > hi {
        (f(t) * 11.0 - f(t - h) * 18.0 + f(t - 2.0 * h) * 9.0 - f(t - 3.0 * h) * 2.0) / (6.0 * h)
    } else {
        (f(t + h) - f(t - h)) / (2.0 * h)
    }
}

/// One cubic through `f` from `t0` to `t1`.
pub(super) fn fit_cubic(f: &dyn Fn(f32) -> Vec2, t0: f32, t1: f32) -> Cubic {
    let (p0, p3) = (f(t0), f(t1));
    let dt = t1 - t0;
    let (d0, d3) = (derivative(f, t0, t0, t1), derivative(f, t1, t0, t1));
    // Hermite handles: exact for any cubic, and the fallback.
    let hermite = [p0, p0 + d0 * (dt / 3.0), p3 - d3 * (dt / 3.0), p3];
    let (u0, u3) = (d0.normalize_or_zero(), d3.normalize_or_zero());
    if u0 == Vec2::ZERO || u3 == Vec2::ZERO {
        return hermite;
    }
    // B(1/2) = (p0 + 3 p1 + 3 p2 + p3) / 8 with p1 = p0 + a u0, p2 = p3 - b u3:
    // 3 a u0 - 3 b u3 = 8 m - 4 (p0 + p3).
    let rhs = (f(0.5 * (t0 + t1)) * 8.0 - (p0 + p3) * 4.0) / 3.0;
    let det = u0.perp_dot(-u3);
    let chord = p0.distance(p3);
    if det.abs() < 1e-4 {
        return hermite;
    }
    let a = rhs.perp_dot(-u3) / det;
    let b = u0.perp_dot(rhs) / det;
    let sane = |h: f32| h.is_finite() && h > 0.0 && h < 2.0 * chord.max(1e-6);
    if sane(a) && sane(b) {
        [p0, p0 + u0 * a, p3 - u3 * b, p3]
    } else {
        hermite
    }
}

/// The point of cubic `c` at `u`.
pub(super) fn eval(c: &Cubic, u: f32) -> Vec2 {
    let v = 1.0 - u;
    c[0] * (v * v * v) + c[1] * (3.0 * v * v * u) + c[2] * (3.0 * v * u * u) + c[3] * (u * u * u)
}

fn eval_d1(c: &Cubic, u: f32) -> Vec2 {
    let v = 1.0 - u;
    (c[1] - c[0]) * (3.0 * v * v) + (c[2] - c[1]) * (6.0 * v * u) + (c[3] - c[2]) * (3.0 * u * u)
}

fn eval_d2(c: &Cubic, u: f32) -> Vec2 {
    (c[2] - c[1] * 2.0 + c[0]) * (6.0 * (1.0 - u)) + (c[3] - c[2] * 2.0 + c[1]) * (6.0 * u)
}

/// The distance from `p` to cubic `c`, found from the guess `u` by Newton steps.
fn distance_to(c: &Cubic, p: Vec2, mut u: f32) -> f32 {
    for _ in 0..4 {
        let (b, d1, d2) = (eval(c, u) - p, eval_d1(c, u), eval_d2(c, u));
        let den = d1.dot(d1) + b.dot(d2);
        // A NaN stops the steps too.
        if den.abs() <= 1e-12 || den.is_nan() {
            break;
        }
        u = (u - b.dot(d1) / den).clamp(0.0, 1.0);
    }
    eval(c, u).distance(p)
}

/// The largest distance from the curve's samples between `t0` and `t1` to the cubic.
pub(super) fn fit_error(f: &dyn Fn(f32) -> Vec2, c: &Cubic, t0: f32, t1: f32) -> f32 {
    CHECKS
        .iter()
        .map(|&u| distance_to(c, f(t0 + u * (t1 - t0)), u))
        .fold(0.0, |m, d| if d.is_nan() { f32::INFINITY } else { m.max(d) })
}

/// The fewest equal pieces, from `at_least` on, whose cubics are all within `tolerance`.
pub(super) fn pieces_needed(f: &dyn Fn(f32) -> Vec2, at_least: usize, tolerance: f32) -> usize {
    let mut n = at_least.max(1);
    while n < MAX_PIECES {
        let ok = (0..n).all(|i| {
            let (t0, t1) = (i as f32 / n as f32, (i + 1) as f32 / n as f32);
            fit_error(f, &fit_cubic(f, t0, t1), t0, t1) <= tolerance
        });
        if ok {
            break;
        }
        n += 1;
    }
    n
}

/// Appends `n` cubics through `f` over `[0, 1]`, in equal pieces of the parameter.
pub(super) fn fit_pieces(f: &dyn Fn(f32) -> Vec2, n: usize, out: &mut Vec<Cubic>) {
    let n = n.max(1);
    for i in 0..n {
        out.push(fit_cubic(f, i as f32 / n as f32, (i + 1) as f32 / n as f32));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_quarter_circle_is_one_cubic_within_a_thousandth_of_its_radius() {
        let r = 30.0;
        let arc = |t: f32| Vec2::from_angle(t * std::f32::consts::FRAC_PI_2) * r;
        let c = fit_cubic(&arc, 0.0, 1.0);
        assert!(fit_error(&arc, &c, 0.0, 1.0) < 1e-3 * r);
        // The midpoint fit finds the classic handle, 4/3 tan(pi/8) of the radius.
        let k = c[0].distance(c[1]) / r;
        assert!((k - 0.5523).abs() < 2e-3, "{k}");
        assert_eq!(pieces_needed(&arc, 1, 0.05), 1);
    }

    #[test]
    fn a_half_turn_needs_more_pieces_at_a_finer_tolerance() {
        let arc = |t: f32| Vec2::from_angle(t * std::f32::consts::PI) * 100.0;
        let coarse = pieces_needed(&arc, 1, 1.0);
        let fine = pieces_needed(&arc, 1, 0.001);
        assert!(coarse < fine, "{coarse} {fine}");
        let mut cubics = Vec::new();
        fit_pieces(&arc, fine, &mut cubics);
        for (i, c) in cubics.iter().enumerate() {
            let (t0, t1) = (i as f32 / fine as f32, (i + 1) as f32 / fine as f32);
            assert!(fit_error(&arc, c, t0, t1) <= 0.001);
        }
    }

    #[test]
    fn a_cubic_and_a_line_are_reproduced() {
        let c: Cubic = [
            Vec2::ZERO,
            Vec2::new(10.0, 20.0),
            Vec2::new(30.0, -20.0),
            Vec2::new(40.0, 0.0),
        ];
        let f = |t: f32| eval(&c, t);
        let fit = fit_cubic(&f, 0.0, 1.0);
        assert!(fit_error(&f, &fit, 0.0, 1.0) < 1e-3);
        let line = |t: f32| Vec2::new(5.0, 1.0).lerp(Vec2::new(-7.0, 9.0), t);
        assert!(fit_error(&line, &fit_cubic(&line, 0.0, 1.0), 0.0, 1.0) < 1e-4);
    }
}
