//! Adaptive flattening through the bend: a stroke's Bezier path is flattened in its local
//! frame, then every line segment is subdivided until its bent image is within a tolerance
//! of the true bent curve.

use glam::Vec2;
use kurbo::{BezPath, PathEl, Point, Shape};

use super::polyline::{Polylines, distance_to_segment};
use crate::rig2d::BoneId;
use crate::solve::BoneDeform;

/// Deepest halving of one local segment: 2^14 pieces, far past any sane tolerance, so a
/// degenerate mapping cannot recurse without end.
const MAX_DEPTH: u32 = 14;

/// Most points one stroke's path flattens to: past them, segments are no longer subdivided and
/// the rest of the path is left out. The loader's `max_art_reach` keeps art this far from its bones'
/// scale out of every rig it loads, but a tolerance far below the art's size (asked by a
/// caller, or a huge canvas) could still ask for billions; this bounds the work of a frame.
pub const MAX_FLAT_POINTS: usize = 1 << 16;

/// Two mapped points closer than this fraction of the tolerance are one point.
const SAME_POINT: f32 = 1e-3;

/// How the local frame of a stroke on a chain of bones maps to world: `x` runs along the
/// whole chain (setup lengths); a point in bone `k`'s stretch of `x` goes through bone `k`'s
/// deformer with the lengths of the bones before it taken off. The first bone takes
/// everything before 0, the last everything past its start.
#[derive(Clone, Copy, Debug)]
pub struct ChainMap<'a> {
    deformers: &'a [BoneDeform],
    bones: &'a [BoneId],
    starts: &'a [f32],
    /// Every bone of the chain is straight: the map is affine within each bone, so a local
    /// segment maps onto the segment between its mapped ends.
    rigid: bool,
}

impl<'a> ChainMap<'a> {
    /// The map of a chain `bones` whose bones start at `starts` (cumulative setup lengths,
    /// `starts[0] == 0`), with each bone's deformer in `deformers` (indexed by bone).
    ///
    /// # Panics
    /// If `bones` is empty or `starts` is not as long as `bones`.
    #[must_use]
    pub fn new(deformers: &'a [BoneDeform], bones: &'a [BoneId], starts: &'a [f32]) -> ChainMap<'a> {
        assert!(
            !bones.is_empty() && bones.len() == starts.len(),
            "ChainMap: bad chain"
        );
        let straight = |arc: &crate::bend::BoneArc| arc.bend() == 0.0;
        let rigid = bones.iter().all(|b| {
            let d = &deformers[b.index()];
            d.hose.is_none() && straight(&d.arc) && d.blend.is_none_or(|(pair, _)| straight(&pair))
        });
        ChainMap {
            deformers,
            bones,
            starts,
            rigid,
        }
    }

    /// The bone of the chain (its index in the chain) that carries local `x`.
    #[must_use]
    pub fn piece_of(&self, x: f32) -> usize {
        // The last bone whose start is at or before x.
        self.starts[1..].partition_point(|&s| s <= x)
    }

    /// Maps a local point through chain bone `k`.
    #[must_use]
    pub fn map_in(&self, k: usize, p: Vec2) -> Vec2 {
        let d = &self.deformers[self.bones[k].index()];
        d.map(Vec2::new(p.x - self.starts[k], p.y))
    }

    /// Maps a local point through the bone that carries it.
    #[must_use]
    pub fn map(&self, p: Vec2) -> Vec2 {
        self.map_in(self.piece_of(p.x), p)
    }

    /// How much thinner the chain's art is drawn: 1, or below it for a hose stretched past
    /// its length (its stretch factor, see [`HoseCurve::width_scale`](crate::hose::HoseCurve::width_scale)).
    #[must_use]
    pub fn hose_stretch(&self) -> f32 {
        self.bones
            .iter()
            .find_map(|b| self.deformers[b.index()].hose)
            .map_or(1.0, |h| h.curve.scale().max(1.0))
    }

    /// Chain-bone boundaries strictly between `a` and `b`.
    fn boundaries_between(&self, a: f32, b: f32) -> impl Iterator<Item = f32> + '_ {
        let (lo, hi) = if a < b { (a, b) } else { (b, a) };
        self.starts[1..]
            .iter()
            .copied()
            .filter(move |&s| lo < s && s < hi)
    }

    /// An upper bound on how much the map stretches a local length, for a path whose `|y|`
    /// stays below `max_abs_y`: the stretch timeline along the bone times the arc's
    /// tangential scale `(1 + v / R) (k/2) / sin(k/2)` at the farthest offset (for a bone on
    /// an S-bend, its span's [`stretch`](crate::sbend::CurveSpan::stretch)).
    #[must_use]
    pub fn lipschitz(&self, max_abs_y: f32) -> f32 {
        let mut most = 1.0f32;
        for b in self.bones {
            let d = &self.deformers[b.index()];
            let half = 0.5 * d.arc.bend().abs();
            let l = d.arc.length();
            let along = if let Some(h) = &d.hose {
                // Along the hose `rate * scale` per setup unit, times `1 + |v| kappa` across
                // it; a corner bends nothing between its points.
                let c = &h.curve;
                h.rate * c.scale() * (1.0 + max_abs_y * c.width_scale() * c.max_curvature())
            } else if let Some(span) = &d.span {
                span.stretch(max_abs_y)
            } else if l > 0.0 && half > 0.0 {
                (1.0 + 2.0 * max_abs_y * half.sin() / l) / crate::bend::sinc(half)
            } else {
                1.0
            };
            most = most
                .max(along.abs() * d.pose.stretch.max(1.0))
                .max(d.pose.stretch);
        }
        if most.is_finite() { most } else { 1.0 }
    }
}

/// Where the flattener writes: the mapped points, and for each the local arc length from
/// the start of its run (what a tapered limb reads its width from). Both are appended to;
/// they must hold the same number of points.
#[derive(Debug)]
pub struct FlatSink<'a> {
    /// Mapped points.
    pub lines: &'a mut Polylines,
    /// Local arc length of each point, run by run (parallel to `lines`' points).
    pub arc: &'a mut Vec<f32>,
}

/// Flattens `path` (local frame) through `chain` so that the drawn polyline stays within
/// `tolerance` (world units) of the bent curve.
///
/// Half the tolerance goes to kurbo's flattening in the local frame (scaled down by the map's
/// largest stretch), half to subdividing each local segment until its mapped midpoint and
/// quarter points lie within that distance of the mapped chord: a straight local segment on a
/// bent bone becomes an arc of short chords, not one kinked line. Segments are first cut at
/// the chain's bone boundaries, where the map changes bone.
pub fn flatten_mapped(
    path: &BezPath,
    max_abs_y: f32,
    chain: &ChainMap<'_>,
    tolerance: f32,
    sink: FlatSink<'_>,
) {
    let extent = path.bounding_box();
    let size = extent.width().max(extent.height()).max(1e-3) as f32;
    // A tolerance far below the path's own size would only burn time; NaN falls to the floor.
    let tolerance = tolerance.max(size * 1e-6);
    // Never finer than 1e-5 of the path's size (under a tenth of a pixel for a path that
    // fits a canvas of 8192 pixels): bounds the lines kurbo makes of a curve, whatever the
    // map's stretch.
    let local_tol = f64::from(0.5 * tolerance / chain.lipschitz(max_abs_y)).max(f64::from(size) * 1e-5);
    let mut f = Flattener {
        chain,
        tol: 0.5 * tolerance,
        same: tolerance * SAME_POINT,
        out: sink.lines,
        arc: sink.arc,
        start: Vec2::ZERO,
        last: Vec2::ZERO,
        s: 0.0,
        closed: false,
    };
    kurbo::flatten(path, local_tol, |el| f.element(el));
    f.out.end_run(false);
    debug_assert_eq!(f.arc.len(), f.out.points().len());
}

struct Flattener<'c, 'a> {
    chain: &'c ChainMap<'c>,
    tol: f32,
    same: f32,
    out: &'a mut Polylines,
    arc: &'a mut Vec<f32>,
    start: Vec2,
    last: Vec2,
    s: f32,
    /// The previous run was closed and no moveto has come since.
    closed: bool,
}

fn v2(p: Point) -> Vec2 {
    Vec2::new(p.x as f32, p.y as f32)
}

impl Flattener<'_, '_> {
    fn element(&mut self, el: PathEl) {
        match el {
            PathEl::MoveTo(p) => {
                self.out.end_run(false);
                self.begin(v2(p));
            }
            PathEl::LineTo(p) => {
                if self.closed {
                    // SVG: drawing on after a closepath starts again at the subpath's start.
                    self.begin(self.start);
                }
                self.segment(self.last, v2(p));
                self.last = v2(p);
            }
            PathEl::ClosePath => {
                if self.last != self.start {
                    self.segment(self.last, self.start);
                }
                // A closed polyline does not repeat its first point.
                if self.out.open_len() > 1
                    && let Some(end) = self.out.open_last()
                    && end.distance(self.chain.map(self.start)) <= self.same
                {
                    self.out.discard_last_open();
                    self.arc.pop();
                }
                self.out.end_run(true);
                self.last = self.start;
                self.closed = true;
            }
            // kurbo::flatten emits lines only.
            PathEl::QuadTo(..) | PathEl::CurveTo(..) => {}
        }
    }

    fn begin(&mut self, p: Vec2) {
        self.start = p;
        self.last = p;
        self.s = 0.0;
        self.closed = false;
        self.emit(self.chain.map(p));
    }

    /// Whether the stroke has its [`MAX_FLAT_POINTS`] (finished runs and the open one).
    fn full(&self) -> bool {
        self.out.points().len() + self.out.open_len() >= MAX_FLAT_POINTS
    }

    fn emit(&mut self, p: Vec2) {
        // Past the budget the rest of the path is left out: only a path far finer than its
        // tolerance, or far larger than its bones, gets there.
        if self.full() {
            return;
        }
        self.out.push(p);
        self.arc.push(self.s);
    }

    /// Emits `p` at local arc length `s`.
    fn emit_at(&mut self, p: Vec2, s: f32) {
        self.s = s;
        self.emit(p);
    }

    /// One local segment: cut at bone boundaries, each piece mapped through its own bone.
    fn segment(&mut self, a: Vec2, b: Vec2) {
        let d = b - a;
        let mut cuts = [0.0f32; 8];
        let mut n = 0;
        if d.x != 0.0 {
            for x in self.chain.boundaries_between(a.x, b.x) {
                if n == cuts.len() {
                    break;
                }
                cuts[n] = (x - a.x) / d.x;
                n += 1;
            }
        }
        cuts[..n].sort_by(f32::total_cmp);
        let mut t0 = 0.0;
        for &t1 in cuts[..n].iter().chain(std::iter::once(&1.0)) {
            let (pa, pb) = (a + d * t0, if t1 == 1.0 { b } else { a + d * t1 });
            let k = self.chain.piece_of(((pa + pb) * 0.5).x);
            let (ma, mb) = (self.chain.map_in(k, pa), self.chain.map_in(k, pb));
            // Across a joint the two bones may put the same local point in two places
            // (off the centreline): join them with a straight connector.
            if self
                .out
                .open_last()
                .is_none_or(|last| last.distance(ma) > self.same)
            {
                self.emit(ma);
            }
            let s0 = self.s;
            let length = pa.distance(pb);
            if self.chain.rigid {
                // Nothing to subdivide: the mapped chord is the mapped segment.
                self.emit_at(mb, s0 + length);
            } else {
                let mid = self.chain.map_in(k, (pa + pb) * 0.5);
                self.subdivide(k, [pa, pb], [ma, mb], mid, [s0, s0 + length], 0);
            }
            self.s = s0 + length;
            t0 = t1;
        }
    }

    /// Emits the interior points and the end of local segment `p` (mapped `m`, its midpoint
    /// mapped `mid`), halving until the mapped curve is within the tolerance of its chords.
    fn subdivide(&mut self, k: usize, p: [Vec2; 2], m: [Vec2; 2], mid: Vec2, s: [f32; 2], depth: u32) {
        if self.full() {
            self.emit_at(m[1], s[1]);
            return;
        }
        let q1 = self.chain.map_in(k, p[0].lerp(p[1], 0.25));
        let q3 = self.chain.map_in(k, p[0].lerp(p[1], 0.75));
        let err = distance_to_segment(mid, m[0], m[1])
            .max(distance_to_segment(q1, m[0], m[1]))
            .max(distance_to_segment(q3, m[0], m[1]));
        // A NaN error stops too: nothing finer would help.
        if err <= self.tol || err.is_nan() || depth >= MAX_DEPTH {
            self.emit_at(m[1], s[1]);
            return;
        }
        let pm = (p[0] + p[1]) * 0.5;
        let sm = 0.5 * (s[0] + s[1]);
        self.subdivide(k, [p[0], pm], [m[0], mid], q1, [s[0], sm], depth + 1);
        self.subdivide(k, [pm, p[1]], [mid, m[1]], q3, [sm, s[1]], depth + 1);
    }
}
