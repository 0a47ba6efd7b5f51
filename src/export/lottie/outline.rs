//! A stroke's art as cubic Bezier paths, bent: each segment of its path data carried through
//! its bone's map and fitted with cubics, a limb's tube built from offsets of its bent
//! centreline with round caps, as the rasterizer's tube is built from polylines.
//!
//! The paths of a stroke have the same vertices on every frame: a [`Fitter`] first grows each
//! curve's piece count to what the worst frame needs, then fits every frame with those counts.

use glam::Vec2;
use kurbo::{ParamCurve, ParamCurveArclen, ParamCurveDeriv, PathEl, PathSeg, Point};

use super::fit::{Cubic, fit_pieces, pieces_needed};
use crate::geom::{StrokeStyle, bez_path};
use crate::rig2d::{BoneId, Rig};

/// The handle of a quarter circle of radius 1 drawn as one cubic, `4/3 tan(pi/8)`.
const QUARTER: f32 = 0.552_284_8;

/// Arc length samples along one segment, at `t = k / ARC_SAMPLES`.
const ARC_SAMPLES: usize = 8;

/// Two local tangents further apart than this (radians) make a corner, where a limb's tube is
/// cut into pieces with round caps, as the rasterizer cuts it at a sharp turn.
const CORNER: f64 = 1e-3;

/// One closed or open path as Lottie holds it: vertices with their in and out handles
/// relative to the vertex.
#[derive(Clone, Debug, Default, PartialEq)]
pub(super) struct BezierPath {
    pub v: Vec<Vec2>,
    pub i: Vec<Vec2>,
    pub o: Vec<Vec2>,
    pub closed: bool,
}

impl BezierPath {
    fn start(p: Vec2) -> BezierPath {
        BezierPath {
            v: vec![p],
            i: vec![Vec2::ZERO],
            o: vec![Vec2::ZERO],
            closed: false,
        }
    }

    /// A cubic from the last vertex (which `c[0]` repeats) to `c[3]`.
    fn cubic(&mut self, c: &Cubic) {
        let last = self.v.len() - 1;
        self.o[last] = c[1] - self.v[last];
        self.v.push(c[3]);
        self.i.push(c[2] - c[3]);
        self.o.push(Vec2::ZERO);
    }

    fn line(&mut self, to: Vec2) {
        let from = *self.v.last().expect("a started path");
        self.cubic(&[from, from, to, to]);
    }

    /// Closes the path; `onto_start`: the last vertex is the first, by construction, and the
    /// two are merged (so every frame has the same vertices).
    fn close(&mut self, onto_start: bool) {
        self.closed = true;
        if onto_start && self.v.len() > 1 {
            self.v.pop();
            self.o.pop();
            let last_in = self.i.pop().expect("as many handles as vertices");
            self.i[0] = last_in;
        }
    }
}

/// Chooses and keeps how many cubics each curve of a path is fitted with.
#[derive(Clone, Debug)]
pub(super) struct Fitter {
    counts: Vec<usize>,
    next: usize,
    /// Grow the counts to what this frame needs (the first pass over the frames).
    pub grow: bool,
    /// In world units.
    pub tolerance: f32,
}

impl Fitter {
    pub fn new(tolerance: f32) -> Fitter {
        Fitter {
            counts: Vec::new(),
            next: 0,
            grow: true,
            tolerance,
        }
    }

    /// Each curve's piece count so far, in the order the curves are met.
    pub fn counts(&self) -> &[usize] {
        &self.counts
    }

    /// Starts a frame: curves are met in the same order on every frame.
    pub fn restart(&mut self) {
        self.next = 0;
    }

    fn curve(&mut self, f: &dyn Fn(f32) -> Vec2, out: &mut Vec<Cubic>) {
        if self.counts.len() <= self.next {
            self.counts.push(1);
        }
        let n = &mut self.counts[self.next];
        self.next += 1;
        if self.grow {
            *n = pieces_needed(f, *n, self.tolerance);
        }
        fit_pieces(f, *n, out);
    }
}

/// How a stroke's art maps to where it is drawn: through its chain's deformers (by chain
/// bone), or as it is (art placed by a transform).
pub(super) type ArtMap<'a> = &'a dyn Fn(usize, Vec2) -> Vec2;

/// One segment of a stroke's path data, on one bone of its chain.
#[derive(Clone, Debug)]
struct LocalSeg {
    seg: PathSeg,
    /// The chain bone that carries it.
    bone: usize,
    /// Local arc length from the run's start at `t = k / ARC_SAMPLES`.
    arc: [f32; ARC_SAMPLES + 1],
    /// It continues the segment before it smoothly, on the same bone.
    smooth: bool,
}

impl LocalSeg {
    fn point(&self, t: f32) -> Vec2 {
        let p = self.seg.eval(f64::from(t));
        Vec2::new(p.x as f32, p.y as f32)
    }

    fn arc_at(&self, t: f32) -> f32 {
        let x = t.clamp(0.0, 1.0) * ARC_SAMPLES as f32;
        let k = (x as usize).min(ARC_SAMPLES - 1);
        self.arc[k] + (self.arc[k + 1] - self.arc[k]) * (x - k as f32)
    }
}

/// One subpath of the path data.
#[derive(Clone, Debug)]
struct LocalRun {
    segs: Vec<LocalSeg>,
    closed: bool,
    /// Its last point is its first, on the same bone: closing it adds no segment.
    ends_at_start: bool,
}

/// A stroke's art, parsed once and split where its chain changes bone.
#[derive(Clone, Debug)]
pub(super) struct StrokeArt {
    pub name: String,
    pub style: StrokeStyle,
    pub bones: Vec<BoneId>,
    /// Where each chain bone starts along the chain's x (setup lengths).
    pub starts: Vec<f32>,
    runs: Vec<LocalRun>,
}

impl StrokeArt {
    /// The art of stroke `index` of `rig`.
    pub fn new(rig: &Rig, index: usize) -> StrokeArt {
        let s = &rig.strokes()[index];
        let path = bez_path(s.path());
        let mut starts = Vec::with_capacity(s.bones().len());
        let mut at = 0.0;
        for &b in s.bones() {
            starts.push(at);
            at += rig.bone(b).length();
        }
        let mut art = StrokeArt {
            name: s.name().to_string(),

            style: StrokeStyle {
                fill: s.fill(),
                ink: s.ink(),
                ink_width: s.ink_width(),
                width: s.width(),
            },
            bones: s.bones().to_vec(),
            starts,
            runs: Vec::new(),
        };
        art.read_runs(&path);
        art
    }

    /// The chain bone that carries local `x`, as [`crate::geom::ChainMap::piece_of`] finds it.
    fn bone_of(&self, x: f64) -> usize {
        self.starts[1..].partition_point(|&s| f64::from(s) <= x)
    }

    fn read_runs(&mut self, path: &kurbo::BezPath) {
        let (mut start, mut last) = (Point::ZERO, Point::ZERO);
        let mut segs: Vec<PathSeg> = Vec::new();
        let flush = |segs: &mut Vec<PathSeg>, closed: bool, art: &mut StrokeArt| {
            if !segs.is_empty() {
                art.push_run(segs, closed);
            }
            segs.clear();
        };
        for el in path.elements() {
            match *el {
                PathEl::MoveTo(p) => {
                    flush(&mut segs, false, self);
                    (start, last) = (p, p);
                }
                PathEl::LineTo(p) => {
                    segs.push(PathSeg::Line(kurbo::Line::new(last, p)));
                    last = p;
                }
                PathEl::QuadTo(a, p) => {
                    segs.push(PathSeg::Quad(kurbo::QuadBez::new(last, a, p)));
                    last = p;
                }
                PathEl::CurveTo(a, b, p) => {
                    segs.push(PathSeg::Cubic(kurbo::CubicBez::new(last, a, b, p)));
                    last = p;
                }
                PathEl::ClosePath => {
                    if last != start {
                        segs.push(PathSeg::Line(kurbo::Line::new(last, start)));
                    }
                    flush(&mut segs, true, self);
                    // Drawing on after a closepath starts again at the subpath's start.
                    last = start;
                }
            }
        }
        flush(&mut segs, false, self);
    }

    fn push_run(&mut self, segs: &[PathSeg], closed: bool) {
        let mut run = LocalRun {
            segs: Vec::new(),
            closed,
            ends_at_start: false,
        };
        let mut s = 0.0f32;
        for seg in segs {
            for piece in split_at(seg, &self.starts[1..]) {
                let mid = piece.eval(0.5);
                let bone = self.bone_of(mid.x);
                let mut arc = [s; ARC_SAMPLES + 1];
                for (k, a) in arc.iter_mut().enumerate().skip(1) {
                    let t = k as f64 / ARC_SAMPLES as f64;
                    *a = s + piece.subsegment(0.0..t).arclen(1e-4) as f32;
                }
                s = arc[ARC_SAMPLES];
                let smooth = run.segs.last().is_some_and(|prev: &LocalSeg| {
                    prev.bone == bone && turn(end_tangent(&prev.seg), start_tangent(&piece)) <= CORNER
                });
                run.segs.push(LocalSeg {
                    seg: piece,
                    bone,
                    arc,
                    smooth,
                });
            }
        }
        if let (Some(first), Some(last)) = (run.segs.first(), run.segs.last()) {
            run.ends_at_start = closed && first.bone == last.bone && first.seg.start() == last.seg.end();
        }
        if !run.segs.is_empty() {
            self.runs.push(run);
        }
    }

    /// A shape's outline or a line, as paths through `map`.
    pub fn outline(&self, map: ArtMap<'_>, fitter: &mut Fitter, out: &mut Vec<BezierPath>) {
        let mut cubics = Vec::new();
        for run in &self.runs {
            let first = &run.segs[0];
            let mut path = BezierPath::start(map(first.bone, first.point(0.0)));
            for (j, seg) in run.segs.iter().enumerate() {
                let f = |t: f32| map(seg.bone, seg.point(t));
                if j > 0 && seg.bone != run.segs[j - 1].bone {
                    // Across a joint the two bones may put the same local point in two
                    // places: a straight connector, as the rasterizer draws it.
                    path.line(f(0.0));
                }
                cubics.clear();
                fitter.curve(&f, &mut cubics);
                for c in &cubics {
                    path.cubic(c);
                }
            }
            if run.closed {
                path.close(run.ends_at_start);
            }
            out.push(path);
        }
    }

    /// A limb's tube, its half-widths grown by `grow`, as closed pieces to fill with the
    /// nonzero rule: the left offsets forward, a round cap, the right offsets back, a round
    /// cap. The tube is cut where its centreline has a corner or changes bone.
    pub fn tube(&self, grow: f32, map: ArtMap<'_>, fitter: &mut Fitter, out: &mut Vec<BezierPath>) {
        let half = [0.5 * self.style.width[0] + grow, 0.5 * self.style.width[1] + grow];
        for run in &self.runs {
            let total = run.segs.last().map_or(0.0, |s| s.arc[ARC_SAMPLES]);
            let width = |seg: &LocalSeg, t: f32| {
                let k = if total > 0.0 {
                    (seg.arc_at(t) / total).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                half[0] + (half[1] - half[0]) * k
            };
            let mut first = 0;
            for j in 1..=run.segs.len() {
                if j == run.segs.len() || !run.segs[j].smooth {
                    let piece = Piece {
                        segs: &run.segs[first..j],
                        map,
                        width: &width,
                    };
                    out.push(piece.outline(fitter));
                    first = j;
                }
            }
        }
    }
}

/// Smooth segments of one tube between two cuts.
struct Piece<'a> {
    segs: &'a [LocalSeg],
    map: ArtMap<'a>,
    width: &'a dyn Fn(&LocalSeg, f32) -> f32,
}

impl Piece<'_> {
    /// Point, unit tangent and half-width of segment `seg`'s bent centreline at `t`.
    fn frame(&self, seg: &LocalSeg, t: f32) -> (Vec2, Vec2, f32) {
        let centre = |t: f32| (self.map)(seg.bone, seg.point(t));
        let tangent = super::fit::derivative(&centre, t, 0.0, 1.0).normalize_or(Vec2::X);
        (centre(t), tangent, (self.width)(seg, t))
    }

    fn side(&self, seg: &LocalSeg, sign: f32, t: f32) -> Vec2 {
        let (p, tangent, h) = self.frame(seg, t);
        p + crate::bend::perp(tangent) * (sign * h)
    }

    fn outline(&self, fitter: &mut Fitter) -> BezierPath {
        let (first, last) = (&self.segs[0], &self.segs[self.segs.len() - 1]);
        let mut path = BezierPath::start(self.side(first, 1.0, 0.0));
        let mut cubics = Vec::new();
        for seg in self.segs {
            cubics.clear();
            fitter.curve(&|t| self.side(seg, 1.0, t), &mut cubics);
            for c in &cubics {
                path.cubic(c);
            }
        }
        // The end cap: from the left side round the tip to the right side.
        let (p, t, h) = self.frame(last, 1.0);
        let n = crate::bend::perp(t);
        let (a, m, b) = (self.side(last, 1.0, 1.0), p + t * h, self.side(last, -1.0, 1.0));
        let k = QUARTER * h;
        path.cubic(&[a, a + t * k, m + n * k, m]);
        path.cubic(&[m, m - n * k, b + t * k, b]);
        // The right side, back.
        let mut right = Vec::new();
        for seg in self.segs.iter().rev() {
            cubics.clear();
            fitter.curve(&|t| self.side(seg, -1.0, t), &mut cubics);
            right.extend(cubics.iter().rev().map(|c| [c[3], c[2], c[1], c[0]]));
        }
        for c in &right {
            path.cubic(c);
        }
        // The start cap, back onto the first vertex.
        let (p, t, h) = self.frame(first, 0.0);
        let n = crate::bend::perp(t);
        let (b, m, a) = (self.side(first, -1.0, 0.0), p - t * h, self.side(first, 1.0, 0.0));
        let k = QUARTER * h;
        path.cubic(&[b, b - t * k, m - n * k, m]);
        path.cubic(&[m, m + n * k, a - t * k, a]);
        path.close(true);
        path
    }
}

/// `seg` cut where its x crosses one of `at`.
fn split_at(seg: &PathSeg, at: &[f32]) -> Vec<PathSeg> {
    let x = |t: f64| seg.eval(t).x;
    let mut cuts: Vec<f64> = Vec::new();
    const STEPS: usize = 32;
    for &b in at {
        let b = f64::from(b);
        for k in 0..STEPS {
            let (mut lo, mut hi) = (k as f64 / STEPS as f64, (k + 1) as f64 / STEPS as f64);
            let (below, above) = (x(lo) - b, x(hi) - b);
            if above == 0.0 {
                // On a sample: the next interval starts there and is not searched for it.
                cuts.push(hi);
                continue;
            }
            if below * above >= 0.0 {
                continue;
            }
            for _ in 0..40 {
                let mid = 0.5 * (lo + hi);
                if (x(lo) - b) * (x(mid) - b) <= 0.0 {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            cuts.push(0.5 * (lo + hi));
        }
    }
    cuts.sort_by(f64::total_cmp);
    cuts.retain(|&t| t > 1e-9 && t < 1.0 - 1e-9);
    let mut out = Vec::with_capacity(cuts.len() + 1);
    let mut t0 = 0.0;
    for t1 in cuts.into_iter().chain(std::iter::once(1.0)) {
        out.push(seg.subsegment(t0..t1));
        t0 = t1;
    }
    out
}

fn start_tangent(seg: &PathSeg) -> kurbo::Vec2 {
    tangent_at(seg, 0.0)
}

fn end_tangent(seg: &PathSeg) -> kurbo::Vec2 {
    tangent_at(seg, 1.0)
}

/// The direction of `seg` at an end, past handles of length 0.
fn tangent_at(seg: &PathSeg, t: f64) -> kurbo::Vec2 {
    let d = match seg {
        PathSeg::Line(l) => l.deriv().eval(t).to_vec2(),
        PathSeg::Quad(q) => q.deriv().eval(t).to_vec2(),
        PathSeg::Cubic(c) => c.deriv().eval(t).to_vec2(),
    };
    if d.hypot2() > 1e-18 {
        d
    } else {
        // A handle on its vertex: the direction a little way in.
        let inward = if t == 0.0 { 1e-3 } else { 1.0 - 1e-3 };
        let chord = seg.eval(inward) - seg.eval(t);
        if t == 0.0 { chord } else { -chord }
    }
}

fn turn(a: kurbo::Vec2, b: kurbo::Vec2) -> f64 {
    let (la, lb) = (a.hypot(), b.hypot());
    if la == 0.0 || lb == 0.0 {
        return 0.0;
    }
    (a.dot(b) / (la * lb)).clamp(-1.0, 1.0).acos()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn limb_rig() -> Rig {
        Rig::from_json(
            r##"{ "format": "toonbend/1", "fps": 24,
              "bones": [ { "name": "a", "length": 30 }, { "name": "b", "parent": "a", "length": 30 } ],
              "strokes": [
                { "name": "leg", "bones": ["a", "b"], "kind": "limb", "path": "M0,0 L60,0",
                  "width": [10, 6], "fill": "#ffffff", "ink": "#000000" },
                { "name": "shape", "bones": ["a"], "kind": "shape", "path": "M0,0 C5,5 10,5 15,0 Z",
                  "fill": "#ffffff" }
              ],
              "clips": { "still": { "frames": 1, "timelines": {} } } }"##,
        )
        .unwrap()
    }

    /// Stroke `index` of [`limb_rig`] as drawn in the rig: its tube, or its outline.
    fn as_drawn(index: usize, tube: bool) -> Vec<BezierPath> {
        let art = StrokeArt::new(&limb_rig(), index);
        let (mut out, mut fitter) = (Vec::new(), Fitter::new(0.01));
        let identity = |_: usize, p: Vec2| p;
        if tube {
            art.tube(0.0, &identity, &mut fitter, &mut out);
        } else {
            art.outline(&identity, &mut fitter, &mut out);
        }
        out
    }

    #[test]
    fn a_straight_two_bone_limb_is_two_capped_pieces_at_its_widths() {
        let out = as_drawn(0, true);
        assert_eq!(out.len(), 2, "cut where the chain changes bone");
        for path in &out {
            assert!(path.closed);
            // One cubic a side and two a cap.
            assert_eq!(path.v.len(), 6);
        }
        // The first piece starts at the left offset of 0 (half-width 5) and its cap reaches
        // past the start by the half-width.
        assert!(out[0].v[0].distance(Vec2::new(0.0, 5.0)) < 1e-4, "{:?}", out[0].v);
        assert!(out[0].v.iter().any(|v| v.distance(Vec2::new(-5.0, 0.0)) < 1e-4));
        // The taper: at x = 30 the half-width is 4.
        assert!(out[0].v.iter().any(|v| v.distance(Vec2::new(30.0, 4.0)) < 1e-3));
    }

    #[test]
    fn a_closed_shape_keeps_its_cubics_and_merges_its_closing_vertex() {
        let out = as_drawn(1, false);
        assert_eq!(out.len(), 1);
        let p = &out[0];
        // The cubic, then the closing line back to the start (its end merged into the first).
        assert_eq!(p.v.len(), 2);
        assert!(p.closed);
        assert!(p.o[0].distance(Vec2::new(5.0, 5.0)) < 1e-3, "{:?}", p.o);
    }
}
