//! One frame of a rig's art, bent: each stroke's path carried through its bones' deformers
//! and flattened to world-space polylines, limbs built into tubes.

use glam::Vec2;
use kurbo::{BezPath, Shape};

use super::bez::bez_path;
use super::flatten::{ChainMap, FlatSink, flatten_mapped};
use super::polyline::{Bounds, Polylines};
use super::tube::{TubeScratch, tube_outline};
use crate::rig2d::{BoneId, Rgba, Rig, StrokeKind};
use crate::solve::BoneDeform;

/// A rig's art ready to deform: every stroke's path converted once, in drawing order.
#[derive(Clone, Debug)]
pub struct PreparedRig {
    strokes: Vec<PreparedStroke>,
    bones: usize,
}

#[derive(Clone, Debug)]
struct PreparedStroke {
    index: usize,
    kind: StrokeKind,
    bones: Vec<BoneId>,
    /// Where each chain bone starts along the chain's x (setup lengths).
    starts: Vec<f32>,
    path: BezPath,
    max_abs_y: f32,
    style: StrokeStyle,
    joins_previous: bool,
}

/// How a deformed stroke is painted.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StrokeStyle {
    /// Fill colour, if filled.
    pub fill: Option<Rgba>,
    /// Ink colour, if inked.
    pub ink: Option<Rgba>,
    /// Ink width in rig units.
    pub ink_width: f32,
    /// Limb widths at the start and end of the centreline (limbs only).
    pub width: [f32; 2],
}

impl PreparedRig {
    /// Converts every stroke of `rig` (whose paths the loader has read and checked).
    #[must_use]
    pub fn new(rig: &Rig) -> PreparedRig {
        let mut strokes = Vec::with_capacity(rig.strokes().len());
        for index in rig.draw_order() {
            let s = &rig.strokes()[index];
            let path = bez_path(s.path());
            let mut starts = Vec::with_capacity(s.bones().len());
            let mut at = 0.0;
            for &b in s.bones() {
                starts.push(at);
                at += rig.bone(b).length();
            }
            let bbox = path.bounding_box();
            let style = StrokeStyle {
                fill: s.fill(),
                ink: s.ink(),
                ink_width: s.ink_width(),
                width: s.width(),
            };
            let joins_previous = strokes.last().is_some_and(|p: &PreparedStroke| {
                let meet = |a: &[BoneId], b: &[BoneId]| {
                    a.last()
                        .is_some_and(|&end| b.first().and_then(|&f| rig.bone(f).parent()) == Some(end))
                };
                s.kind() == StrokeKind::Limb
                    && p.kind == StrokeKind::Limb
                    && p.style.fill == style.fill
                    && p.style.ink == style.ink
                    && p.style.ink_width == style.ink_width
                    && (meet(&p.bones, s.bones()) || meet(s.bones(), &p.bones))
            });
            strokes.push(PreparedStroke {
                index,
                kind: s.kind(),
                bones: s.bones().to_vec(),
                starts,
                max_abs_y: bbox.y0.abs().max(bbox.y1.abs()) as f32,
                path,
                style,
                joins_previous,
            });
        }
        PreparedRig {
            strokes,
            bones: rig.bones().len(),
        }
    }

    /// Deforms one frame; see [`PreparedRig::deform_into`].
    #[must_use]
    pub fn deform(&self, deformers: &[BoneDeform], tolerance: f32) -> DeformedFrame {
        let mut frame = DeformedFrame::default();
        self.deform_into(deformers, tolerance, &mut frame);
        frame
    }

    /// Deforms one frame into `out`, reusing its storage.
    ///
    /// `deformers` are the frame's [`BoneDeform`]s indexed by bone (as
    /// [`ClipBends::deformers_into`](crate::ClipBends::deformers_into) gives them);
    /// `tolerance` is the largest distance, in world units, between the drawn polylines and
    /// the true bent curves (a renderer passes 0.1 px in world units).
    ///
    /// # Panics
    /// If `deformers` has fewer entries than the rig has bones.
    pub fn deform_into(&self, deformers: &[BoneDeform], tolerance: f32, out: &mut DeformedFrame) {
        assert!(
            deformers.len() >= self.bones,
            "deform_into: one deformer per bone is needed"
        );
        let tolerance = if tolerance.is_finite() && tolerance > 0.0 {
            tolerance
        } else {
            1e-3
        };
        out.strokes
            .resize_with(self.strokes.len(), DeformedStroke::default);
        for (s, o) in self.strokes.iter().zip(&mut out.strokes) {
            o.stroke = s.index;
            o.kind = s.kind;
            o.joins_previous = s.joins_previous;
            o.style = s.style;
            o.centreline.clear();
            o.body.clear();
            o.ink_body.clear();
            out.arc.clear();
            let chain = ChainMap::new(deformers, &s.bones, &s.starts);
            // A limb's outline is offset from its centreline, where a chord's error grows by
            // (R + h) / R on the outside of a bend of radius R: half the tolerance keeps the
            // outline within it down to R = h.
            let flat_tol = if s.kind == StrokeKind::Limb {
                0.5 * tolerance
            } else {
                tolerance
            };
            flatten_mapped(
                &s.path,
                s.max_abs_y,
                &chain,
                flat_tol,
                FlatSink {
                    lines: &mut o.centreline,
                    arc: &mut out.arc,
                },
            );
            if s.kind != StrokeKind::Limb {
                continue;
            }
            let stretch = chain.hose_stretch();
            let mut start = 0;
            for (run, closed) in o.centreline.runs() {
                let arc = &out.arc[start..start + run.len()];
                start += run.len();
                let mut half = [0.5 * s.style.width[0], 0.5 * s.style.width[1]];
                if stretch > 1.0 {
                    let q = area_keeping_width(s.style.width, arc.last().copied().unwrap_or(0.0), stretch);
                    half = half.map(|h| h * q);
                }
                if s.style.fill.is_some() {
                    tube_outline(run, arc, closed, half, tolerance, &mut out.tube, &mut o.body);
                }
                if s.style.ink.is_some() {
                    let grown = half.map(|h| h + s.style.ink_width);
                    tube_outline(run, arc, closed, grown, tolerance, &mut out.tube, &mut o.ink_body);
                }
            }
        }
    }
}

/// The factor on a tube's widths that keeps its area, round caps included, when its
/// centreline of local length `length` is drawn `stretch` times longer: with the mean width
/// `m` and the caps' area `C = pi (w0^2 + w1^2) / 8`, the `q` with
/// `stretch length m q + C q^2 = length m + C`.
#[must_use]
pub fn area_keeping_width(width: [f32; 2], length: f32, stretch: f32) -> f32 {
    let m = 0.5 * (width[0] + width[1]);
    let caps = std::f32::consts::PI * (width[0] * width[0] + width[1] * width[1]) / 8.0;
    let body = length * m;
    let q = if caps > 0.0 {
        let b = stretch * body;
        (-b + (b * b + 4.0 * caps * (body + caps)).sqrt()) / (2.0 * caps)
    } else {
        1.0 / stretch
    };
    if q.is_finite() && q > 0.0 { q.min(1.0) } else { 1.0 }
}

/// One frame of art: every stroke bent and flattened, in drawing order.
#[derive(Clone, Debug, Default)]
pub struct DeformedFrame {
    strokes: Vec<DeformedStroke>,
    arc: Vec<f32>,
    tube: TubeScratch,
}

impl DeformedFrame {
    /// The strokes in drawing order (lower `order` first, ties in file order).
    #[must_use]
    pub fn strokes(&self) -> &[DeformedStroke] {
        &self.strokes
    }

    /// The box of everything drawn, ink included.
    #[must_use]
    pub fn bounds(&self) -> Option<Bounds> {
        self.strokes
            .iter()
            .fold(None, |b, s| Bounds::union_opt(b, s.bounds()))
    }
}

/// One stroke of a frame, bent, in world space.
#[derive(Clone, Debug, PartialEq)]
pub struct DeformedStroke {
    /// Index of the stroke in [`Rig::strokes`].
    pub stroke: usize,
    /// What it draws.
    pub kind: StrokeKind,
    /// Its colours and widths.
    pub style: StrokeStyle,
    /// A limb drawn as one shape with the stroke before it: it comes next in drawing order,
    /// continues that limb's chain at a joint (or is continued by it) and has the same
    /// colours. A renderer inks the whole group before filling any of it, so no ink line
    /// crosses the joint.
    pub joins_previous: bool,
    /// The bent path: for a shape its outline (to fill and ink), for a line the line, for a
    /// limb its centreline.
    pub centreline: Polylines,
    /// A limb's tube at its width, as closed pieces to fill together with the nonzero rule;
    /// empty when the limb has no fill and for other kinds.
    pub body: Polylines,
    /// A limb's tube grown by the ink width on each side, drawn in ink behind `body`; empty
    /// when it has no ink and for other kinds.
    pub ink_body: Polylines,
}

impl Default for DeformedStroke {
    fn default() -> Self {
        DeformedStroke {
            stroke: 0,
            kind: StrokeKind::Line,
            joins_previous: false,
            style: StrokeStyle {
                fill: None,
                ink: None,
                ink_width: 0.0,
                width: [0.0; 2],
            },
            centreline: Polylines::default(),
            body: Polylines::default(),
            ink_body: Polylines::default(),
        }
    }
}

impl DeformedStroke {
    /// The box of what this stroke paints, ink included.
    #[must_use]
    pub fn bounds(&self) -> Option<Bounds> {
        match self.kind {
            StrokeKind::Limb => Bounds::union_opt(self.body.bounds(), self.ink_body.bounds()),
            StrokeKind::Shape | StrokeKind::Line => {
                let ink = if self.style.ink.is_some() {
                    0.5 * self.style.ink_width
                } else {
                    0.0
                };
                self.centreline.bounds().map(|b| b.grow(ink))
            }
        }
    }

    /// The lowest point of what this stroke paints along `down` (a unit vector), ink included.
    #[must_use]
    pub fn extreme(&self, down: Vec2) -> Option<f32> {
        let (points, grow) = match self.kind {
            StrokeKind::Limb if !self.ink_body.is_empty() => (self.ink_body.points(), 0.0),
            StrokeKind::Limb => (self.body.points(), 0.0),
            _ => (
                self.centreline.points(),
                if self.style.ink.is_some() {
                    0.5 * self.style.ink_width
                } else {
                    0.0
                },
            ),
        };
        points
            .iter()
            .map(|p| p.dot(down))
            .reduce(f32::max)
            .map(|m| m + grow)
    }
}
