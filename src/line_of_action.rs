//! The line of action: one smooth curve through a pose, from the supporting foot up the spine
//! to the head, as animators draw it over a drawing (an option beyond the paper, which names
//! it as future work in its section 7).

use glam::Vec2;

use crate::anim::Pose;
use crate::rig2d::{BoneId, Rig, YAxis};

/// A cubic Bezier from the supporting limb's end to the top of the spine.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineOfAction {
    /// Control points: start (the foot), two inner controls, end (the head).
    pub points: [Vec2; 4],
}

impl LineOfAction {
    /// The point at parameter `t` in `[0, 1]`.
    #[must_use]
    pub fn point(&self, t: f32) -> Vec2 {
        let [p0, p1, p2, p3] = self.points;
        let m = 1.0 - t;
        p0 * (m * m * m) + p1 * (3.0 * m * m * t) + p2 * (3.0 * m * t * t) + p3 * (t * t * t)
    }

    /// The (unnormalized) tangent at `t`.
    #[must_use]
    pub fn tangent(&self, t: f32) -> Vec2 {
        let [p0, p1, p2, p3] = self.points;
        let m = 1.0 - t;
        (p1 - p0) * (3.0 * m * m) + (p2 - p1) * (6.0 * m * t) + (p3 - p2) * (3.0 * t * t)
    }

    /// `n + 1` points along the curve, for drawing.
    #[must_use]
    pub fn polyline(&self, n: usize) -> Vec<Vec2> {
        (0..=n).map(|i| self.point(i as f32 / n.max(1) as f32)).collect()
    }

    /// The parameter of the curve's point nearest to `p` (sampled, then refined).
    #[must_use]
    pub fn nearest_t(&self, p: Vec2) -> f32 {
        let mut best = (f32::INFINITY, 0.0);
        for i in 0..=64 {
            let t = i as f32 / 64.0;
            let d = self.point(t).distance_squared(p);
            if d < best.0 {
                best = (d, t);
            }
        }
        best.1
    }

    /// How much the curve turns between the points nearest `a` and `b` (radians, signed
    /// counter-clockwise): the central angle a bone from `a` to `b` would bend to follow it.
    #[must_use]
    pub fn turn_between(&self, a: Vec2, b: Vec2) -> f32 {
        let (ta, tb) = (self.nearest_t(a), self.nearest_t(b));
        let (da, db) = (self.tangent(ta), self.tangent(tb));
        if da.length_squared() == 0.0 || db.length_squared() == 0.0 {
            return 0.0;
        }
        da.perp_dot(db).atan2(da.dot(db))
    }
}

/// The bones the line runs through: the spine (from the root, following bones that do not
/// bend, the longest way up) and the supporting limb (the bendable chain whose end is lowest).
#[must_use]
pub fn spine_chain(rig: &Rig) -> Vec<BoneId> {
    let Some(root) = rig.bone_ids().find(|&b| rig.bone(b).parent().is_none()) else {
        return Vec::new();
    };
    // Depth-first: the longest chain of non-bending bones from the root.
    fn longest(rig: &Rig, b: BoneId) -> Vec<BoneId> {
        let mut best = Vec::new();
        for &c in rig.bone(b).children() {
            if rig.bone(c).bend().is_none() {
                let chain = longest(rig, c);
                if chain.len() > best.len() {
                    best = chain;
                }
            }
        }
        let mut out = vec![b];
        out.extend(best);
        out
    }
    longest(rig, root)
}

/// The line of action of `pose`: from the lowest end of a limb hanging off the spine's first
/// bone, through the spine's joints, to the spine's end. `None` when the rig has no limb or
/// too short a spine.
#[must_use]
pub fn line_of_action(rig: &Rig, pose: &Pose) -> Option<LineOfAction> {
    let spine = spine_chain(rig);
    let root = *spine.first()?;
    let up = up(rig);
    // The supporting limb: among the root's bendable descendants, the bone whose end is lowest.
    let mut foot: Option<(f32, BoneId)> = None;
    for b in rig.bone_ids() {
        if !below(rig, b, root) || rig.bone(b).bend().is_none() {
            continue;
        }
        let height = pose.bone(b).end.y * up;
        if foot.is_none_or(|(h, _)| height < h) {
            foot = Some((height, b));
        }
    }
    let (_, foot) = foot?;
    line_through(rig, pose, &spine, foot)
}

/// The line of action of `pose` standing on `foot` (a bendable bone below the spine's first
/// bone): from its end up its limb and the spine. `None` when `foot` is not below the spine's
/// first bone or the line has fewer than three distinct points.
#[must_use]
pub fn line_from(rig: &Rig, pose: &Pose, foot: BoneId) -> Option<LineOfAction> {
    let spine = spine_chain(rig);
    let root = *spine.first()?;
    if !below(rig, foot, root) {
        return None;
    }
    line_through(rig, pose, &spine, foot)
}

/// The limbs a pose may stand on and how much each carries it: every bendable bone below the
/// spine's first bone whose chain ends there (it has no bendable child), weighted by a soft
/// minimum of the heights of their ends, `exp(-(h - lowest) / softness)` normalized. The
/// lowest end carries nearly everything unless another comes within a few `softness` of it,
/// so the weights change smoothly where the support passes from one foot to the other.
/// Weights below 1/1000 are left out.
#[must_use]
pub fn support_weights(rig: &Rig, pose: &Pose, softness: f32) -> Vec<(BoneId, f32)> {
    let spine = spine_chain(rig);
    let Some(&root) = spine.first() else {
        return Vec::new();
    };
    let up = up(rig);
    let ends: Vec<(BoneId, f32)> = rig
        .bone_ids()
        .filter(|&b| rig.bone(b).bend().is_some() && below(rig, b, root))
        .filter(|&b| {
            !rig.bone(b)
                .children()
                .iter()
                .any(|&c| rig.bone(c).bend().is_some())
        })
        .map(|b| (b, pose.bone(b).end.y * up))
        .collect();
    let lowest = ends.iter().map(|e| e.1).fold(f32::INFINITY, f32::min);
    let softness = if softness > 0.0 { softness } else { 1e-6 };
    let mut weights: Vec<(BoneId, f32)> = ends
        .into_iter()
        .map(|(b, h)| (b, (-(h - lowest) / softness).exp()))
        .collect();
    let total: f32 = weights.iter().map(|w| w.1).sum();
    for w in &mut weights {
        w.1 /= total;
    }
    weights.retain(|w| w.1 >= 1e-3);
    let kept: f32 = weights.iter().map(|w| w.1).sum();
    for w in &mut weights {
        w.1 /= kept;
    }
    weights
}

fn up(rig: &Rig) -> f32 {
    match rig.y_axis() {
        YAxis::Up => 1.0,
        YAxis::Down => -1.0,
    }
}

/// Whether `b` hangs below `root` (a descendant, not `root` itself).
fn below(rig: &Rig, b: BoneId, root: BoneId) -> bool {
    let mut a = rig.bone(b).parent();
    while let Some(p) = a {
        if p == root {
            return true;
        }
        a = rig.bone(p).parent();
    }
    false
}

/// The cubic through `foot`'s end, up its limb to the spine's root, then up the spine.
fn line_through(rig: &Rig, pose: &Pose, spine: &[BoneId], foot: BoneId) -> Option<LineOfAction> {
    let root = *spine.first()?;
    let mut points = vec![pose.bone(foot).end];
    // Up the limb to the root, then up the spine.
    let mut b = Some(foot);
    while let Some(id) = b {
        if id == root {
            break;
        }
        points.push(pose.bone(id).start);
        b = rig.bone(id).parent();
    }
    for &s in spine {
        points.push(pose.bone(s).end);
    }
    points.dedup_by(|a, b| a.distance(*b) < 1e-3);
    if points.len() < 3 {
        return None;
    }
    Some(fit_cubic(&points))
}

/// A least-squares cubic Bezier through `points` with its ends fixed, parameterized by chord
/// length: a simple C or S curve, as a line of action is drawn.
#[must_use]
pub fn fit_cubic(points: &[Vec2]) -> LineOfAction {
    let n = points.len();
    let (p0, p3) = (points[0], points[n - 1]);
    let mut t = vec![0.0f32; n];
    for i in 1..n {
        t[i] = t[i - 1] + points[i].distance(points[i - 1]);
    }
    let total = t[n - 1].max(1e-6);
    for v in &mut t {
        *v /= total;
    }
    // Normal equations for the two inner controls.
    let (mut c11, mut c12, mut c22) = (0.0f32, 0.0f32, 0.0f32);
    let (mut x1, mut x2) = (Vec2::ZERO, Vec2::ZERO);
    for (i, &ti) in t.iter().enumerate() {
        let m = 1.0 - ti;
        let (b0, b1, b2, b3) = (m * m * m, 3.0 * m * m * ti, 3.0 * m * ti * ti, ti * ti * ti);
        c11 += b1 * b1;
        c12 += b1 * b2;
        c22 += b2 * b2;
        let r = points[i] - p0 * b0 - p3 * b3;
        x1 += r * b1;
        x2 += r * b2;
    }
    let det = c11 * c22 - c12 * c12;
    let (p1, p2) = if det.abs() > 1e-9 {
        ((x1 * c22 - x2 * c12) / det, (x2 * c11 - x1 * c12) / det)
    } else {
        (p0.lerp(p3, 1.0 / 3.0), p0.lerp(p3, 2.0 / 3.0))
    };
    LineOfAction {
        points: [p0, p1, p2, p3],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fit_reproduces_points_on_a_cubic() {
        let truth = LineOfAction {
            points: [
                Vec2::ZERO,
                Vec2::new(10.0, 30.0),
                Vec2::new(40.0, 30.0),
                Vec2::new(50.0, 0.0),
            ],
        };
        let pts: Vec<Vec2> = (0..=12).map(|i| truth.point(i as f32 / 12.0)).collect();
        let fit = fit_cubic(&pts);
        for p in &pts {
            let q = fit.point(fit.nearest_t(*p));
            assert!(q.distance(*p) < 1.5, "{p} vs {q}");
        }
    }

    #[test]
    fn a_straight_line_does_not_turn() {
        let pts = [Vec2::ZERO, Vec2::new(0.0, 10.0), Vec2::new(0.0, 20.0)];
        let fit = fit_cubic(&pts);
        assert!(fit.turn_between(Vec2::new(0.0, 2.0), Vec2::new(0.0, 18.0)).abs() < 1e-4);
    }

    #[test]
    fn a_left_curving_line_turns_counter_clockwise() {
        let pts: Vec<Vec2> = (0..=8)
            .map(|i| {
                let a = i as f32 / 8.0 * 1.0;
                Vec2::new(100.0 * a.cos(), 100.0 * a.sin())
            })
            .collect();
        let fit = fit_cubic(&pts);
        let turn = fit.turn_between(pts[0], pts[8]);
        assert!((turn - 1.0).abs() < 0.1, "{turn}");
    }
}
