//! A limb's tapered tube around its bent centreline, as closed outlines to fill.
//!
//! The tube is cut into pieces where the centreline turns sharply (at a folded joint, or where
//! it curves tighter than the tube is wide) and each piece is one closed outline: the left
//! offsets forward, a round cap, the right offsets back, a round cap. Every piece winds the
//! same way, so filling all of them as one path with the nonzero rule gives their union: the
//! round caps close every joint, and since the union is one shape there is no seam where the
//! pieces meet. The offsets are taken in world space from the bent centreline, so the width
//! is the same whether the limb is bent or straight.

use glam::Vec2;

use super::polyline::Polylines;

/// A vertex where the centreline turns more than this (radians) cuts the tube: a miter there
/// would reach past `1 / cos(turn / 2)` of the width.
const MAX_TURN: f32 = 0.4;

/// A vertex whose estimated radius of curvature is below this many half-widths cuts the tube:
/// the inner offset would fold over itself.
const MIN_RADIUS: f32 = 1.5;

/// Reusable storage of [`tube_outline`].
#[derive(Clone, Debug, Default)]
pub struct TubeScratch {
    p: Vec<Vec2>,
    h: Vec<f32>,
    d: Vec<Vec2>,
    cut: Vec<bool>,
}

/// Appends the closed outlines of a tube around one centreline run to `out`.
///
/// `points` is the bent centreline and `arc` the local arc length at each point (the width
/// goes from `half[0]` to `half[1]`, half-widths, by the fraction of the run's local length,
/// which bending does not change). `closed` adds the segment back to the first point.
/// `tolerance` bounds the chord error of the round caps.
pub fn tube_outline(
    points: &[Vec2],
    arc: &[f32],
    closed: bool,
    half: [f32; 2],
    tolerance: f32,
    scratch: &mut TubeScratch,
    out: &mut Polylines,
) {
    let TubeScratch { p, h, d, cut } = scratch;
    p.clear();
    h.clear();
    let total = arc.last().copied().unwrap_or(0.0);
    let same = tolerance * 1e-3;
    let width_at = |s: f32| {
        let t = if total > 0.0 {
            (s / total).clamp(0.0, 1.0)
        } else {
            0.0
        };
        half[0] + (half[1] - half[0]) * t
    };
    for (&q, &s) in points.iter().zip(arc) {
        if !q.is_finite() {
            continue;
        }
        if p.last().is_some_and(|last| last.distance(q) <= same) {
            continue;
        }
        p.push(q);
        h.push(width_at(s));
    }
    if closed && p.len() > 2 {
        p.push(p[0]);
        h.push(h[0]);
    }
    match p.len() {
        0 => return,
        1 => {
            circle(p[0], h[0], tolerance, out);
            return;
        }
        _ => {}
    }
    d.clear();
    d.extend(p.windows(2).map(|w| (w[1] - w[0]).normalize_or_zero()));
    cut.clear();
    cut.push(true);
    for i in 1..p.len() - 1 {
        let turn = d[i - 1].dot(d[i]).clamp(-1.0, 1.0).acos();
        let shortest = p[i].distance(p[i - 1]).min(p[i].distance(p[i + 1]));
        cut.push(turn > MAX_TURN || shortest < MIN_RADIUS * h[i] * turn);
    }
    cut.push(true);
    let mut i0 = 0;
    for (i1, _) in cut.iter().enumerate().skip(1).filter(|(_, c)| **c) {
        // A centreline cut at every vertex (a huge limb at a tiny tolerance) would give each
        // vertex two round caps: past this many points the rest of the outline is left out.
        if out.points().len() >= MAX_TUBE_POINTS {
            break;
        }
        piece(p, h, d, i0, i1, tolerance, out);
        i0 = i1;
    }
}

/// One closed piece from vertex `i0` to vertex `i1`, clockwise in y-up axes.
fn piece(p: &[Vec2], h: &[f32], d: &[Vec2], i0: usize, i1: usize, tolerance: f32, out: &mut Polylines) {
    let normal = |i: usize| -> Vec2 {
        if i == i0 {
            perp(d[i0])
        } else if i == i1 {
            perp(d[i1 - 1])
        } else {
            // The miter direction, lengthened so each side stays at the half-width.
            let (a, b) = (perp(d[i - 1]), perp(d[i]));
            let m = (a + b).normalize_or_zero();
            m / m.dot(b).max(0.5)
        }
    };
    for i in i0..=i1 {
        out.push(p[i] + normal(i) * h[i]);
    }
    cap(p[i1], d[i1 - 1], perp(d[i1 - 1]), h[i1], tolerance, out);
    for i in (i0..=i1).rev() {
        out.push(p[i] - normal(i) * h[i]);
    }
    cap(p[i0], -d[i0], -perp(d[i0]), h[i0], tolerance, out);
    out.end_run(true);
}

/// Most points of one outline: four times the most a centreline flattens to.
pub const MAX_TUBE_POINTS: usize = 4 * super::flatten::MAX_FLAT_POINTS;

/// The inner points of a half circle around `c` from `c + n r` through `c + forward r`.
fn cap(c: Vec2, forward: Vec2, n: Vec2, r: f32, tolerance: f32, out: &mut Polylines) {
    let steps = arc_steps(r, tolerance, std::f32::consts::PI);
    for j in 1..steps {
        let a = std::f32::consts::PI * j as f32 / steps as f32;
        out.push(c + (n * a.cos() + forward * a.sin()) * r);
    }
}

fn circle(c: Vec2, r: f32, tolerance: f32, out: &mut Polylines) {
    let steps = arc_steps(r, tolerance, std::f32::consts::TAU);
    for j in 0..steps {
        let a = -std::f32::consts::TAU * j as f32 / steps as f32;
        out.push(c + Vec2::from_angle(a) * r);
    }
    out.end_run(true);
}

/// Chords for an arc of `angle` on radius `r` with sagitta at most `tolerance`.
fn arc_steps(r: f32, tolerance: f32, angle: f32) -> usize {
    if r <= tolerance || r.is_nan() {
        return 4;
    }
    let step = 2.0 * (1.0 - tolerance / r).acos();
    ((angle / step).ceil() as usize).clamp(4, 256)
}

fn perp(v: Vec2) -> Vec2 {
    crate::bend::perp(v)
}

/// Twice the signed area of a closed polyline (positive counter-clockwise in y-up axes).
#[must_use]
pub fn signed_area2(run: &[Vec2]) -> f32 {
    let n = run.len();
    (0..n).map(|i| run[i].perp_dot(run[(i + 1) % n])).sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::polyline::distance_to_polyline;

    fn arc_lengths(p: &[Vec2]) -> Vec<f32> {
        let mut s = vec![0.0];
        for w in p.windows(2) {
            s.push(s.last().unwrap() + w[0].distance(w[1]));
        }
        s
    }

    #[test]
    fn a_straight_tube_is_one_clockwise_piece_at_its_half_width() {
        let line: Vec<Vec2> = (0..=10).map(|i| Vec2::new(i as f32 * 10.0, 0.0)).collect();
        let mut out = Polylines::default();
        tube_outline(
            &line,
            &arc_lengths(&line),
            false,
            [5.0, 5.0],
            0.01,
            &mut TubeScratch::default(),
            &mut out,
        );
        assert_eq!(out.run_count(), 1);
        let (run, closed) = out.runs().next().unwrap();
        assert!(closed);
        assert!(signed_area2(run) < 0.0, "clockwise");
        for &q in run {
            let dist = distance_to_polyline(q, &line);
            assert!((dist - 5.0).abs() < 1e-3, "{q} is {dist} from the centreline");
        }
    }

    #[test]
    fn a_folded_centreline_is_cut_into_pieces_that_wind_alike() {
        // A hairpin: out along x, then back at a steep angle.
        let line = [Vec2::ZERO, Vec2::new(50.0, 0.0), Vec2::new(10.0, 12.0)];
        let mut out = Polylines::default();
        tube_outline(
            &line,
            &arc_lengths(&line),
            false,
            [4.0, 4.0],
            0.01,
            &mut TubeScratch::default(),
            &mut out,
        );
        assert_eq!(out.run_count(), 2);
        for (run, _) in out.runs() {
            assert!(signed_area2(run) < 0.0);
        }
    }

    #[test]
    fn the_taper_follows_the_arc_length() {
        let line = [Vec2::ZERO, Vec2::new(100.0, 0.0)];
        let mut out = Polylines::default();
        tube_outline(
            &line,
            &[0.0, 100.0],
            false,
            [10.0, 4.0],
            0.01,
            &mut TubeScratch::default(),
            &mut out,
        );
        let (run, _) = out.runs().next().unwrap();
        // The first two points are the left offsets of the two ends.
        assert!(
            (run[0].y - 10.0).abs() < 1e-4 && (run[1].y - 4.0).abs() < 1e-4,
            "{run:?}"
        );
    }
}
