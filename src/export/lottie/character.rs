//! The character as one Lottie shape layer: a group for every path the composition paints,
//! in its order, each stroke's art in world units under the layer's world-to-canvas
//! transform. A stroke on one bone that stays straight is its art as drawn in the rig, moved
//! by a group transform per frame; every other stroke is a path keyed on every frame, with
//! the same vertices on each.

use std::collections::BTreeMap;

use glam::Vec2;

use super::doc::{self, J, Keys, animated, arr, fixed, group, obj};
use super::outline::{BezierPath, Fitter, StrokeArt};
use super::record::{FrameRecord, Item};
use crate::geom::ChainMap;
use crate::render::Layer;
use crate::solve::BoneDeform;

/// Every recorded frame of one clip, and what its strokes are.
pub(super) struct Frames<'a> {
    pub records: &'a [FrameRecord],
    /// Each frame's deformers, by bone.
    pub deformers: &'a [Vec<BoneDeform>],
    /// Each stroke's art, in drawing order.
    pub art: &'a [StrokeArt],
    pub keys: Keys,
    /// The fit's tolerance, world units.
    pub tolerance: f32,
    /// Decimals of world coordinates.
    pub decimals: i32,
    /// The rig's bones' names, by bone.
    pub bone_names: Vec<String>,
}

/// Where a painted item goes in the painting order, the same on every frame: its stroke's
/// drawing position, speed lines before strokes, a limb's ink before its fill.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
struct Slot {
    at: usize,
    rank: u8,
    nth: usize,
}

fn slot_of(item: &Item, nth_fade: usize) -> Slot {
    match item {
        Item::Fade { at, .. } => Slot {
            at: *at,
            rank: 0,
            nth: nth_fade,
        },
        Item::Strokes { first, layer, .. } => Slot {
            at: *first,
            rank: if *layer == Layer::Ink { 1 } else { 2 },
            nth: 0,
        },
        Item::Line { .. } => Slot {
            at: usize::MAX,
            rank: 0,
            nth: 0,
        },
    }
}

/// What a strokes group draws.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Geometry {
    /// Limb tubes, their half-widths grown by this.
    Tube(f32),
    /// Shapes' outlines and lines.
    Outline,
}

impl Frames<'_> {
    /// The character's shape layers, top first, numbered from `first_ind` and parented to
    /// the layer `parent` (which places world units on the canvas).
    pub fn layers(&self, first_ind: usize, parent: usize) -> Vec<J> {
        // Every slot and, per frame, its item.
        let mut slots: BTreeMap<Slot, Vec<Option<&Item>>> = BTreeMap::new();
        let n = self.records.len();
        for (f, record) in self.records.iter().enumerate() {
            let mut fades: BTreeMap<usize, usize> = BTreeMap::new();
            for item in &record.items {
                let nth = match item {
                    Item::Fade { at, .. } => {
                        let k = fades.entry(*at).or_default();
                        *k += 1;
                        *k - 1
                    }
                    _ => 0,
                };
                slots.entry(slot_of(item, nth)).or_insert_with(|| vec![None; n])[f] = Some(item);
            }
        }
        let mut painted = Vec::with_capacity(slots.len());
        for items in slots.values() {
            let any = items
                .iter()
                .flatten()
                .next()
                .copied()
                .expect("a slot has an item");
            let present: Vec<bool> = items.iter().map(Option::is_some).collect();
            match any {
                Item::Strokes {
                    first,
                    count,
                    layer,
                    style,
                } => {
                    let strokes = *first..*first + *count;
                    let art = &self.art[*first];
                    // A limb's ink is its tube grown by the ink width, filled under its fill
                    // tube, as the rasterizer draws it (a stroke under the fill would do in
                    // one group, but not every player keeps a group's styles in order).
                    let (geometry, styles) = match layer {
                        Layer::Ink => (
                            Geometry::Tube(art.style.ink_width),
                            vec![doc::fill(style.fill.expect("an ink part is filled with the ink"))],
                        ),
                        Layer::Fill => (
                            Geometry::Tube(0.0),
                            style.fill.map(doc::fill).into_iter().collect(),
                        ),
                        _ => {
                            let mut styles = Vec::new();
                            if let Some((ink, width)) = style.ink {
                                styles.push(doc::stroke(ink, fixed(doc::num(width, self.decimals))));
                            }
                            if let Some(fill) = style.fill {
                                styles.push(doc::fill(fill));
                            }
                            (Geometry::Outline, styles)
                        }
                    };
                    painted.push(self.strokes_group(strokes, geometry, styles, &present));
                }
                Item::Fade { .. } => painted.push((None, self.fade_group(items))),
                Item::Line { .. } => painted.push((None, self.line_group(items))),
            }
        }
        // Strokes that follow one another on one rigid bone share a layer moved by its
        // transform; the strokes between them share a layer that does not move.
        let mut runs: Vec<(Option<usize>, Vec<J>)> = Vec::new();
        for (bone, g) in painted {
            match runs.last_mut() {
                Some((b, groups)) if *b == bone => groups.push(g),
                _ => runs.push((bone, vec![g])),
            }
        }
        let n = self.records.len();
        let mut layers: Vec<J> = runs
            .into_iter()
            .enumerate()
            .map(|(k, (bone, mut groups))| {
                groups.reverse();
                let (name, ks) = match bone {
                    Some(b) => (self.bone_names[b].clone(), self.bone_transform(b)),
                    None => (format!("strokes {k}"), doc::identity(true)),
                };
                let mut layer = doc::shape_layer(&name, first_ind + k, n, ks, groups);
                if let J::Obj(fields) = &mut layer {
                    fields.insert(3, ("parent", J::from(parent)));
                }
                layer
            })
            .collect();
        layers.reverse();
        layers
    }

    /// Whether stroke `pos` is on one bone that is straight, and unstretched, on every frame:
    /// then its art is placed by that bone's transform alone.
    fn rigid(&self, pos: usize) -> bool {
        let art = &self.art[pos];
        let [bone] = art.bones[..] else { return false };
        self.deformers.iter().all(|d| {
            let d = &d[bone.index()];
            d.arc.bend() == 0.0
                && d.blend.is_none()
                && d.span.is_none()
                && (d.pose.stretch - 1.0).abs() < 1e-6
        })
    }

    /// The paths of strokes `strokes` (drawing positions) on frame `f` through their chains,
    /// or as drawn in the rig (in their bone's units) when `f` is `None`.
    fn paths(
        &self,
        strokes: &std::ops::Range<usize>,
        geometry: Geometry,
        f: Option<usize>,
        fitter: &mut Fitter,
    ) -> Vec<BezierPath> {
        fitter.restart();
        let mut out = Vec::new();
        for art in &self.art[strokes.clone()] {
            let chain = f.map(|f| ChainMap::new(&self.deformers[f], &art.bones, &art.starts));
            let map = |k: usize, p: Vec2| chain.as_ref().map_or(p, |c| c.map_in(k, p));
            match geometry {
                Geometry::Tube(grow) => art.tube(grow, &map, fitter, &mut out),
                Geometry::Outline => art.outline(&map, fitter, &mut out),
            }
        }
        out
    }

    fn strokes_group(
        &self,
        strokes: std::ops::Range<usize>,
        geometry: Geometry,
        styles: Vec<J>,
        present: &[bool],
    ) -> (Option<usize>, J) {
        let name = self.art[strokes.clone()]
            .iter()
            .map(|a| a.name.as_str())
            .collect::<Vec<_>>()
            .join(", ");
        let d = self.decimals;
        let shown = animated(
            present
                .iter()
                .map(|&p| J::from(if p { 100 } else { 0 }))
                .collect(),
            Keys::Hold,
        );
        let mut fitter = Fitter::new(self.tolerance);
        let mut items = Vec::new();
        let mut on_bone = None;
        let tr = if strokes.len() == 1 && self.rigid(strokes.start) {
            on_bone = Some(self.art[strokes.start].bones[0].index());
            for p in self.paths(&strokes, geometry, None, &mut fitter) {
                items.push(obj! { "ty": "sh", "ks": fixed(doc::path(&p, d)) });
            }
            doc::faded(shown, false)
        } else {
            // First every frame grows the curves' piece counts, then every frame fitted
            // before the counts last grew is fitted again with the counts the worst one needs.
            let mut fitted = Vec::with_capacity(self.records.len());
            for f in 0..self.records.len() {
                let paths = self.paths(&strokes, geometry, Some(f), &mut fitter);
                fitted.push((paths, fitter.counts().to_vec()));
            }
            fitter.grow = false;
            let frames: Vec<Vec<BezierPath>> = fitted
                .into_iter()
                .enumerate()
                .map(|(f, (paths, counts))| {
                    if counts == fitter.counts() {
                        paths
                    } else {
                        self.paths(&strokes, geometry, Some(f), &mut fitter)
                    }
                })
                .collect();
            for k in 0..frames[0].len() {
                debug_assert!(
                    frames
                        .iter()
                        .all(|paths| paths[k].v.len() == frames[0][k].v.len())
                );
                let values = frames.iter().map(|paths| doc::path(&paths[k], d)).collect();
                items.push(obj! { "ty": "sh", "ks": animated(values, self.keys) });
            }
            doc::faded(shown, false)
        };
        items.extend(styles);
        (on_bone, group(&name, items, tr))
    }

    /// The layer transform that places art drawn on `bone` (bone-local units) on every frame.
    ///
    /// A layer's, not a group's: rasterlottie 0.3 reads a keyed group rotation through a cache
    /// keyed by the address of a temporary copy, so two keyed group rotations in one file
    /// read each other's keys; a layer's rotation is read in place.
    fn bone_transform(&self, bone: usize) -> J {
        let d = self.decimals;
        let mut angle = 0.0f32;
        let (mut p, mut r) = (Vec::new(), Vec::new());
        for (k, deformers) in self.deformers.iter().enumerate() {
            let pose = &deformers[bone].pose;
            // Unwrapped, so that a key to the next frame turns the short way.
            let a = pose.angle.to_degrees();
            angle = if k == 0 {
                a
            } else {
                a + 360.0 * ((angle - a) / 360.0).round()
            };
            p.push(doc::point(pose.start, d));
            r.push(doc::num(angle, 3));
        }
        doc::transform(
            animated(p, self.keys),
            animated(r, self.keys),
            fixed(arr![100, 100]),
            fixed(J::from(100)),
            true,
        )
    }

    /// A speed line: its outline on every frame (with as many points as it has at most),
    /// filled with its fade; hidden where a frame has none.
    fn fade_group(&self, items: &[Option<&Item>]) -> J {
        let d = self.decimals;
        let fades: Vec<_> = items
            .iter()
            .map(|i| match i {
                Some(Item::Fade {
                    outline,
                    from,
                    to,
                    colour,
                    opacity,
                    ..
                }) => Some((outline, *from, *to, *colour, *opacity)),
                _ => None,
            })
            .collect();
        let fallback = fades.iter().flatten().next().copied().expect("a fade");
        let most = fades.iter().flatten().map(|f| f.0.len()).max().unwrap_or(0);
        let at = |k: usize| fades[k].unwrap_or(fallback);
        let n = items.len();
        let outline = (0..n)
            .map(|k| doc::path(&polygon(&pad(at(k).0, true, most), true), d))
            .collect();
        let stops = (0..n)
            .map(|k| {
                let (_, _, _, c, opacity) = at(k);
                let ch = |v: u8| doc::num(f32::from(v) / 255.0, 4);
                let head = (opacity * f32::from(c.a) / 255.0).clamp(0.0, 1.0);
                arr![
                    0,
                    ch(c.r),
                    ch(c.g),
                    ch(c.b),
                    1,
                    ch(c.r),
                    ch(c.g),
                    ch(c.b),
                    0,
                    doc::num(head, 4),
                    1,
                    0
                ]
            })
            .collect();
        let gradient = obj! {
            "ty": "gf", "t": 1, "o": fixed(J::from(100)), "r": 1,
            "s": animated((0..n).map(|k| doc::point(at(k).1, d)).collect(), self.keys),
            "e": animated((0..n).map(|k| doc::point(at(k).2, d)).collect(), self.keys),
            "g": obj! { "p": 2, "k": animated(stops, self.keys) }
        };
        let shown = (0..n)
            .map(|k| J::from(if fades[k].is_some() { 100 } else { 0 }))
            .collect();
        let tr = doc::faded(animated(shown, Keys::Hold), false);
        group(
            "speed line",
            vec![obj! { "ty": "sh", "ks": animated(outline, self.keys) }, gradient],
            tr,
        )
    }

    /// The line of action: each run a stroked path, hidden where a frame has fewer runs.
    fn line_group(&self, items: &[Option<&Item>]) -> J {
        let d = self.decimals;
        let lines: Vec<_> = items
            .iter()
            .map(|i| match i {
                Some(Item::Line { runs, colour, width }) => Some((runs, *colour, *width)),
                _ => None,
            })
            .collect();
        let (_, colour, width) = lines.iter().flatten().next().copied().expect("a line");
        let most_runs = lines.iter().flatten().map(|l| l.0.len()).max().unwrap_or(0);
        let mut groups = Vec::new();
        for r in 0..most_runs {
            let run_at = |k: usize| lines[k].and_then(|l| l.0.get(r));
            let fallback = (0..items.len()).find_map(run_at).expect("some frame has the run");
            let most = (0..items.len())
                .filter_map(run_at)
                .map(|r| r.0.len())
                .max()
                .unwrap_or(0);
            let values = (0..items.len())
                .map(|k| {
                    let (points, closed) = run_at(k).unwrap_or(fallback);
                    doc::path(&polygon(&pad(points, *closed, most), *closed), d)
                })
                .collect();
            let shown = (0..items.len())
                .map(|k| J::from(if run_at(k).is_some() { 100 } else { 0 }))
                .collect();
            let tr = doc::faded(animated(shown, Keys::Hold), false);
            groups.push(group(
                &format!("run {r}"),
                vec![
                    obj! { "ty": "sh", "ks": animated(values, self.keys) },
                    doc::stroke(colour, fixed(doc::num(width, d))),
                ],
                tr,
            ));
        }
        group("line-of-action", groups, doc::identity(false))
    }
}

/// A polyline as a path of straight segments.
fn polygon(points: &[Vec2], closed: bool) -> BezierPath {
    BezierPath {
        v: points.to_vec(),
        i: vec![Vec2::ZERO; points.len()],
        o: vec![Vec2::ZERO; points.len()],
        closed,
    }
}

/// `points` with points added at the middle of the longest edges until there are `n`: the
/// same polyline, with as many vertices as on any other frame.
fn pad(points: &[Vec2], closed: bool, n: usize) -> Vec<Vec2> {
    let mut out = points.to_vec();
    if out.is_empty() {
        return out;
    }
    while out.len() < n {
        let edges = if closed { out.len() } else { out.len() - 1 };
        let longest = (0..edges.max(1)).max_by(|&a, &b| {
            let len = |i: usize| out[i].distance(out[(i + 1) % out.len()]);
            len(a).total_cmp(&len(b))
        });
        let i = longest.unwrap_or(0);
        let mid = out[i].lerp(out[(i + 1) % out.len()], 0.5);
        out.insert(i + 1, mid);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rig2d::Rgba;

    #[test]
    fn padding_keeps_the_polyline_and_reaches_the_count() {
        let square = [Vec2::ZERO, Vec2::X, Vec2::ONE, Vec2::Y];
        let padded = pad(&square, true, 7);
        assert_eq!(padded.len(), 7);
        for p in &square {
            assert!(padded.contains(p));
        }
        let open = pad(&[Vec2::ZERO, Vec2::new(4.0, 0.0)], false, 3);
        assert_eq!(open, [Vec2::ZERO, Vec2::new(2.0, 0.0), Vec2::new(4.0, 0.0)]);
    }

    #[test]
    fn slots_put_speed_lines_before_their_stroke_and_ink_before_fill() {
        let fade = Item::Fade {
            at: 3,
            outline: vec![],
            from: Vec2::ZERO,
            to: Vec2::ZERO,
            colour: Rgba {
                r: 0,
                g: 0,
                b: 0,
                a: 255,
            },
            opacity: 1.0,
        };
        let style = crate::render::PathStyle {
            fill: None,
            ink: None,
        };
        let strokes = |layer| Item::Strokes {
            first: 3,
            count: 1,
            layer,
            style,
        };
        let (f, ink, fill) = (
            slot_of(&fade, 0),
            slot_of(&strokes(Layer::Ink), 0),
            slot_of(&strokes(Layer::Fill), 0),
        );
        assert!(f < ink && ink < fill);
        let next = Item::Strokes {
            first: 4,
            count: 1,
            layer: Layer::Shape,
            style,
        };
        assert!(fill < slot_of(&next, 0));
    }
}
