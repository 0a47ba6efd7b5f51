//! The meshes that carry a stroke's straight art onto its bent shape: for a limb, a strip of
//! rows along its centreline (a centre and two edge vertices each, at the tube's half-width
//! with its ink), fans round its end caps and at every joint and corner, so that each row
//! lands where toonbend's tube puts that part of the limb; for any other stroke, a grid over
//! its art, each vertex carried through the bend point by point. A mesh's topology is fixed;
//! only where its vertices are changes from frame to frame.

use glam::Vec2;

use crate::geom::{ChainMap, Polylines};

/// A join turning more than this (radians) is drawn round on its outer side, as toonbend's
/// tube cuts and caps it there; less, and its outer side is a miter.
pub(super) const ROUND_TURN: f32 = 0.4;

/// Segments of a fan round a joint's outer side (up to half a turn).
const JOIN_SEGMENTS: usize = 8;

/// Segments of an end cap (half a turn).
const CAP_SEGMENTS: usize = 16;

/// Rows per chain length of a limb, at the least: a row every 1/32 of the limb follows a bend
/// of half a turn in steps of under 6 degrees.
const ROWS_PER_LIMB: f32 = 32.0;

/// A mesh: triangles over vertices with their places in the straight art.
#[derive(Clone, Debug, Default, PartialEq)]
pub(super) struct Mesh {
    /// Each vertex's place in the stroke's straight art (chain-local: x along the chain).
    pub local: Vec<Vec2>,
    /// Triangles, by vertex index.
    pub triangles: Vec<[u32; 3]>,
    plan: Plan,
}

/// How to place a mesh's vertices on a frame.
#[derive(Clone, Debug, Default, PartialEq)]
enum Plan {
    /// A limb strip.
    Strip(Vec<Station>),
    /// Every vertex carried through the bend at its own place.
    #[default]
    Pointwise,
}

/// One row of a limb strip.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Station {
    /// Where on the straight centreline.
    at: Vec2,
    /// The straight centreline's direction coming in and going out (equal inside a segment).
    t_in: Vec2,
    t_out: Vec2,
    /// The chain bones that carry the centreline coming in and going out.
    k_in: usize,
    k_out: usize,
    /// The half-width, ink included.
    half: f32,
    kind: StationKind,
    /// The row's first vertex.
    first: u32,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum StationKind {
    /// A row: left, centre, right.
    Row,
    /// A join: centre, then the left fan and the right fan (JOIN_SEGMENTS + 1 each).
    Join,
    /// An end: centre, then the cap fan (CAP_SEGMENTS + 1) from left round to right at the
    /// start, right round to left at the end.
    Start,
    End,
}

impl Mesh {
    /// The strip of a limb whose straight centreline is `centreline` (chain-local), widths
    /// `width` from its start to its end, grown by `ink` on each side, on a chain whose bones
    /// start at `starts` along x (`chain` the straight layout's map).
    pub(super) fn strip(
        centreline: &Polylines,
        width: [f32; 2],
        ink: f32,
        starts: &[f32],
        chain: &ChainMap<'_>,
    ) -> Mesh {
        let mut mesh = Mesh::default();
        let mut stations = Vec::new();
        for (run, _) in centreline.runs() {
            if run.len() < 2 {
                continue;
            }
            let total: f32 = run.windows(2).map(|w| w[0].distance(w[1])).sum();
            let step = (total / ROWS_PER_LIMB).max(1e-4);
            // The points of the run, with rows added so that none is farther than `step` from
            // the next, and at every chain joint it crosses.
            let mut points: Vec<(Vec2, f32, bool)> = vec![(run[0], 0.0, false)];
            let mut s = 0.0;
            for (i, w) in run.windows(2).enumerate() {
                let (a, b) = (w[0], w[1]);
                let len = a.distance(b);
                let mut cuts: Vec<f32> = Vec::new();
                let n = (len / step).ceil().max(1.0) as usize;
                cuts.extend((1..n).map(|j| j as f32 / n as f32));
                if (b.x - a.x).abs() > 0.0 {
                    for &x in &starts[1..] {
                        let t = (x - a.x) / (b.x - a.x);
                        if t > 1e-4 && t < 1.0 - 1e-4 {
                            cuts.push(t);
                        }
                    }
                }
                cuts.sort_by(f32::total_cmp);
                for t in cuts {
                    let p = a.lerp(b, t);
                    let joint = (1..starts.len()).any(|k| (p.x - starts[k]).abs() < 1e-4 * step);
                    points.push((p, s + len * t, joint));
                }
                s += len;
                let corner = i + 2 < run.len() && {
                    let (d0, d1) = ((b - a).normalize_or_zero(), (run[i + 2] - b).normalize_or_zero());
                    d0.perp_dot(d1).abs() > 1e-4 || d0.dot(d1) < 0.0
                };
                let joint = (1..starts.len()).any(|k| (b.x - starts[k]).abs() < 1e-4 * step);
                points.push((b, s, corner || joint));
            }
            let last = points.len() - 1;
            for (i, &(p, s, join)) in points.iter().enumerate() {
                let t_in = if i > 0 {
                    (p - points[i - 1].0).normalize_or_zero()
                } else {
                    Vec2::ZERO
                };
                let t_out = if i < last {
                    (points[i + 1].0 - p).normalize_or_zero()
                } else {
                    t_in
                };
                let t_in = if i == 0 { t_out } else { t_in };
                let k_in = if i > 0 {
                    chain.piece_of(0.5 * (p.x + points[i - 1].0.x))
                } else {
                    chain.piece_of(p.x)
                };
                let k_out = if i < last {
                    chain.piece_of(0.5 * (p.x + points[i + 1].0.x))
                } else {
                    k_in
                };
                let f = if total > 0.0 { s / total } else { 0.0 };
                let kind = match i {
                    0 => StationKind::Start,
                    _ if i == last => StationKind::End,
                    _ if join => StationKind::Join,
                    _ => StationKind::Row,
                };
                stations.push(Station {
                    at: p,
                    t_in,
                    t_out,
                    k_in,
                    k_out,
                    half: 0.5 * (width[0] + (width[1] - width[0]) * f) + ink,
                    kind,
                    first: 0,
                });
            }
            // One run's rows are joined to the next only within the run.
            mesh.add_run(&mut stations);
        }
        mesh
    }

    /// Adds the vertices and triangles of one run's stations (moved into the plan).
    fn add_run(&mut self, stations: &mut Vec<Station>) {
        let mut edges: Vec<([u32; 3], [u32; 3])> = Vec::new();
        for st in stations.iter_mut() {
            st.first = self.local.len() as u32;
            let count = match st.kind {
                StationKind::Row => 3,
                StationKind::Join => 1 + 2 * (JOIN_SEGMENTS + 1),
                StationKind::Start | StationKind::End => 2 + CAP_SEGMENTS,
            };
            self.local.extend(std::iter::repeat_n(Vec2::ZERO, count));
            let f = st.first;
            // (left, centre, right) coming in, and going out.
            let (ins, outs) = match st.kind {
                StationKind::Row => ([f, f + 1, f + 2], [f, f + 1, f + 2]),
                StationKind::Join => {
                    let l0 = f + 1;
                    let r0 = l0 + JOIN_SEGMENTS as u32 + 1;
                    for j in 0..JOIN_SEGMENTS as u32 {
                        self.triangles.push([f, l0 + j, l0 + j + 1]);
                        self.triangles.push([f, r0 + j, r0 + j + 1]);
                    }
                    (
                        [l0, f, r0],
                        [l0 + JOIN_SEGMENTS as u32, f, r0 + JOIN_SEGMENTS as u32],
                    )
                }
                StationKind::Start | StationKind::End => {
                    let c0 = f + 1;
                    for j in 0..CAP_SEGMENTS as u32 {
                        self.triangles.push([f, c0 + j, c0 + j + 1]);
                    }
                    let (first, last) = (c0, c0 + CAP_SEGMENTS as u32);
                    if st.kind == StationKind::Start {
                        ([first, f, last], [first, f, last])
                    } else {
                        ([last, f, first], [last, f, first])
                    }
                }
            };
            edges.push((ins, outs));
        }
        for w in edges.windows(2) {
            let ([la, ca, ra], [lb, cb, rb]) = (w[0].1, w[1].0);
            self.triangles
                .extend([[la, ca, cb], [la, cb, lb], [ca, ra, rb], [ca, rb, cb]]);
        }
        for st in stations.iter() {
            self.place_straight(st);
        }
        match &mut self.plan {
            Plan::Strip(all) => all.append(stations),
            plan => *plan = Plan::Strip(std::mem::take(stations)),
        }
    }

    /// The straight art's place of a station's vertices.
    fn place_straight(&mut self, st: &Station) {
        let (n_in, n_out) = (st.t_in.perp(), st.t_out.perp());
        let out = &mut self.local;
        place(out, st, st.at, st.at, n_in, n_out, st.t_in.perp_dot(st.t_out));
    }

    /// A grid over `bounds` (chain-local) whose cells are at most `step` across, every
    /// vertex carried through the bend at its place.
    pub(super) fn grid(min: Vec2, max: Vec2, step: f32) -> Mesh {
        let size = max - min;
        let nx = (size.x / step).ceil().clamp(1.0, 256.0) as u32;
        let ny = (size.y / step).ceil().clamp(1.0, 256.0) as u32;
        let mut mesh = Mesh::default();
        for j in 0..=ny {
            for i in 0..=nx {
                let f = Vec2::new(i as f32 / nx as f32, j as f32 / ny as f32);
                mesh.local.push(min + size * f);
            }
        }
        let at = |i: u32, j: u32| j * (nx + 1) + i;
        for j in 0..ny {
            for i in 0..nx {
                let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
                mesh.triangles.extend([[a, b, c], [a, c, d]]);
            }
        }
        mesh
    }

    /// Where every vertex is on a frame whose deformers are `deformers` (toonbend's world
    /// axes), into `out`.
    pub(super) fn place_into(&self, chain: &ChainMap<'_>, out: &mut Vec<Vec2>) {
        out.clear();
        out.extend(std::iter::repeat_n(Vec2::ZERO, self.local.len()));
        match &self.plan {
            Plan::Pointwise => {
                for (o, p) in out.iter_mut().zip(&self.local) {
                    *o = chain.map(*p);
                }
            }
            Plan::Strip(stations) => {
                for st in stations {
                    let c = chain.map_in(st.k_in, st.at);
                    let eps = 1e-3 * st.half.max(1e-3);
                    let t_in = (c - chain.map_in(st.k_in, st.at - st.t_in * eps)).normalize_or(st.t_in);
                    let c_out = chain.map_in(st.k_out, st.at);
                    let t_out = (chain.map_in(st.k_out, st.at + st.t_out * eps) - c_out).normalize_or(t_in);
                    let (t_in, t_out) = match st.kind {
                        // Inside a run the centreline is smooth: one direction.
                        StationKind::Row => {
                            let t = (t_in + t_out).normalize_or(t_in);
                            (t, t)
                        }
                        StationKind::Start => (t_out, t_out),
                        StationKind::End => (t_in, t_in),
                        StationKind::Join => (t_in, t_out),
                    };
                    place(out, st, c, c_out, t_in.perp(), t_out.perp(), t_in.perp_dot(t_out));
                }
                for (i, st) in stations.iter().enumerate() {
                    if st.kind == StationKind::Join {
                        inner_corners(stations, i, out);
                    }
                }
            }
        }
    }
}

/// Segments of a limb's edge looked along on each side of a join for where they cross.
const CROSSING_REACH: usize = 12;

/// A join's inner side where toonbend's tube has it: where the edges coming in and going out
/// cross (on bent bones they are arcs, and the miter of their end directions misses them).
fn inner_corners(stations: &[Station], join: usize, out: &mut [Vec2]) {
    let js = JOIN_SEGMENTS as u32;
    let cs = CAP_SEGMENTS as u32;
    // The edge vertex of a station on one side (0 left, 1 right), coming in or going out.
    let edge = |st: &Station, side: usize, going_out: bool| -> u32 {
        let f = st.first;
        match (st.kind, side, going_out) {
            (StationKind::Row, 0, _) => f,
            (StationKind::Row, _, _) => f + 2,
            (StationKind::Join, 0, false) => f + 1,
            (StationKind::Join, 0, true) => f + 1 + js,
            (StationKind::Join, _, false) => f + 2 + js,
            (StationKind::Join, _, true) => f + 2 + 2 * js,
            (StationKind::Start, 0, _) => f + 1,
            (StationKind::Start, _, _) => f + 1 + cs,
            (StationKind::End, 0, _) => f + 1 + cs,
            (StationKind::End, _, _) => f + 1,
        }
    };
    let st = &stations[join];
    for side in 0..2 {
        // Back from the join to the run's start, and on to its end.
        let mut back = vec![out[edge(st, side, false) as usize]];
        for prev in stations[..join].iter().rev().take(CROSSING_REACH) {
            back.push(out[edge(prev, side, true) as usize]);
            if prev.kind != StationKind::Row {
                break;
            }
        }
        let mut ahead = vec![out[edge(st, side, true) as usize]];
        for next in stations[join + 1..].iter().take(CROSSING_REACH) {
            ahead.push(out[edge(next, side, false) as usize]);
            if next.kind != StationKind::Row {
                break;
            }
        }
        let first = edge(st, side, false) as usize;
        let c = out[st.first as usize];
        let middle = out[first + JOIN_SEGMENTS / 2];
        // The outer side (a miter, or round: its middle no farther out than the half-width),
        // or no turn.
        if out[first] == out[first + JOIN_SEGMENTS] || middle.distance(c) <= st.half * (1.0 + 1e-4) {
            continue;
        }
        let crossing = back
            .windows(2)
            .find_map(|a| ahead.windows(2).find_map(|b| cross(a[0], a[1], b[0], b[1])));
        // Edges that never cross (too short to): the miter.
        let p = crossing.unwrap_or(middle);
        for v in &mut out[first..=first + JOIN_SEGMENTS] {
            *v = p;
        }
    }
}

/// Where segments `a0 a1` and `b0 b1` cross, if they do.
fn cross(a0: Vec2, a1: Vec2, b0: Vec2, b1: Vec2) -> Option<Vec2> {
    let (da, db) = (a1 - a0, b1 - b0);
    let den = da.perp_dot(db);
    if den.abs() < 1e-12 {
        return None;
    }
    let t = (b0 - a0).perp_dot(db) / den;
    let u = (b0 - a0).perp_dot(da) / den;
    ((0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&u)).then(|| a0 + da * t)
}

/// The vertices of one station about centre `c` (`c_out` the centre going out, at a join of
/// bones that do not meet), with normals `n_in` and `n_out` and the turn between them (its
/// sine's sign tells the outer side).
fn place(out: &mut [Vec2], st: &Station, c: Vec2, c_out: Vec2, n_in: Vec2, n_out: Vec2, turn_sin: f32) {
    let f = st.first as usize;
    let h = st.half;
    match st.kind {
        StationKind::Row => {
            out[f] = c + n_in * h;
            out[f + 1] = c;
            out[f + 2] = c - n_in * h;
        }
        StationKind::Start | StationKind::End => {
            out[f] = c;
            let from = if st.kind == StationKind::Start {
                n_in
            } else {
                -n_in
            };
            for j in 0..=CAP_SEGMENTS {
                let a = std::f32::consts::PI * j as f32 / CAP_SEGMENTS as f32;
                out[f + 1 + j] = c + Vec2::from_angle(a).rotate(from) * h;
            }
        }
        StationKind::Join => {
            out[f] = c;
            let _ = c_out;
            let turn = n_in.dot(n_out).clamp(-1.0, 1.0).acos().copysign(turn_sin);
            // The miter: the bisector lengthened so each side stays at the half-width.
            let m = (n_in + n_out).normalize_or(n_in);
            let miter = m / m.dot(n_out).max(0.5);
            for (side, start) in [(1.0f32, f + 1), (-1.0, f + 2 + JOIN_SEGMENTS)] {
                // Turning left (positive), the left side is the inner one.
                let outer = side * turn < 0.0;
                for j in 0..=JOIN_SEGMENTS {
                    out[start + j] = if turn.abs() < 1e-6 {
                        c + n_in * (side * h)
                    } else if outer && turn.abs() > ROUND_TURN {
                        let a = turn * j as f32 / JOIN_SEGMENTS as f32;
                        c + Vec2::from_angle(a).rotate(n_in) * (side * h)
                    } else if !outer && j == 0 {
                        // The inner side's ends, until `inner_corners` finds where the edges
                        // cross: the edge coming in, and the edge going out.
                        c + n_in * (side * h)
                    } else if !outer && j == JOIN_SEGMENTS {
                        c + n_out * (side * h)
                    } else {
                        c + miter * (side * h)
                    };
                }
            }
        }
    }
}
