//! A frame's drawing as data: every shape [`ClipRenderer::paint`] fills or strokes, in pixels
//! and in painting order (a [`Painter`] that records), for another 2D library to draw the same frame (the benchmark's
//! peer comparison). Serializes to JSON.
//!
//! This is benchmark support, not an export format: its shape follows the painter.

use glam::Vec2;
use serde::Serialize;
use tiny_skia::Transform;

use super::clip::ClipRenderer;
use super::compose::{Fade, GroupStack, Painter, Part, PathStyle, paint_scene};
use super::scratch::FrameScratch;
use super::stage::{self, GroundMarks, ShadowOval};
use crate::geom::Polylines;
use crate::rig2d::Rgba;

/// One frame's drawing on a canvas of `width` x `height` pixels, y down.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct FrameDrawing {
    /// The frame drawn.
    pub frame: usize,
    /// Canvas width in pixels.
    pub width: u32,
    /// Canvas height in pixels.
    pub height: u32,
    /// What the canvas is cleared to, straight RGBA.
    pub background: [u8; 4],
    /// The shapes, painted in this order over the background.
    pub ops: Vec<DrawOp>,
}

/// One thing painted, anti-aliased, colours straight RGBA.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(tag = "op", rename_all = "snake_case")]
pub enum DrawOp {
    /// Every polygon filled together as one path with the nonzero rule.
    Fill {
        /// The colour.
        colour: [u8; 4],
        /// Closed polygons, points `[x, y]`.
        polygons: Vec<Vec<[f32; 2]>>,
    },
    /// Polylines stroked at `width` pixels with round caps and joins.
    Stroke {
        /// The colour.
        colour: [u8; 4],
        /// Line width in pixels.
        width: f32,
        /// The lines, points `[x, y]`.
        lines: Vec<Vec<[f32; 2]>>,
        /// Whether each line closes back to its first point.
        closed: Vec<bool>,
    },
    /// An axis-aligned rectangle filled, `[left, top, right, bottom]`.
    Rect {
        /// The colour.
        colour: [u8; 4],
        /// Its sides.
        ltrb: [f32; 4],
    },
    /// A closed polygon filled with one colour whose opacity fades linearly from `opacity`
    /// at `from` to nothing at `to` (a speed line).
    Fade {
        /// The colour (its alpha multiplies the opacity).
        colour: [u8; 4],
        /// The closed outline, points `[x, y]`.
        polygon: Vec<[f32; 2]>,
        /// Where the fade starts.
        from: [f32; 2],
        /// Where it has faded to nothing.
        to: [f32; 2],
        /// Opacity at `from`, 0 to 1.
        opacity: f32,
    },
    /// An ellipse filled with a radial gradient from its centre to its rim (a soft shadow).
    Shadow {
        /// Centre.
        centre: [f32; 2],
        /// Radii along x and y.
        radii: [f32; 2],
        /// Offsets from 0 (centre) to 1 (rim) and straight RGBA from 0 to 1.
        stops: Vec<(f32, [f32; 4])>,
    },
}

fn rgba(c: Rgba) -> [u8; 4] {
    [c.r, c.g, c.b, c.a]
}

/// Records what a painter is asked to paint, mapped to pixels.
#[derive(Default)]
struct Recorder {
    /// The open groups' transforms, innermost last.
    groups: GroupStack,
    drawing: FrameDrawing,
}

impl Recorder {
    fn transform(&self) -> Transform {
        self.groups.current()
    }

    fn point(&self, p: Vec2) -> [f32; 2] {
        let mut q = tiny_skia::Point::from_xy(p.x, p.y);
        self.transform().map_point(&mut q);
        [q.x, q.y]
    }

    fn runs<'l>(&'l self, lines: &'l Polylines) -> impl Iterator<Item = (Vec<[f32; 2]>, bool)> + 'l {
        lines
            .runs()
            .map(move |(run, closed)| (run.iter().map(|&p| self.point(p)).collect(), closed))
    }
}

impl Painter for Recorder {
    fn clear(&mut self, width: u32, height: u32, background: Rgba) {
        self.drawing.width = width;
        self.drawing.height = height;
        self.drawing.background = rgba(background);
    }

    fn ground(&mut self, marks: &GroundMarks, colour: Rgba) {
        let half = 0.5 * marks.weight;
        let w = self.drawing.width as f32;
        self.drawing.ops.push(DrawOp::Rect {
            colour: rgba(colour),
            ltrb: [0.0, marks.y - half, w, marks.y + half],
        });
        if !marks.ticks.is_empty() {
            self.drawing.ops.push(DrawOp::Stroke {
                colour: rgba(colour),
                width: marks.weight,
                closed: vec![false; marks.ticks.len()],
                lines: marks
                    .ticks
                    .iter()
                    .map(|&(a, b)| vec![[a.x, a.y], [b.x, b.y]])
                    .collect(),
            });
        }
    }

    fn shadow(&mut self, o: &ShadowOval) {
        let (r, g, b, a) = stage::SHADOW;
        let rgb = [r, g, b].map(|c| f32::from(c) / 255.0);
        self.drawing.ops.push(DrawOp::Shadow {
            centre: [o.cx, o.cy],
            radii: [o.rx, o.ry],
            stops: stage::SHADOW_STOPS
                .iter()
                .map(|&(at, k)| (at, [rgb[0], rgb[1], rgb[2], a * o.alpha * k]))
                .collect(),
        });
    }

    fn begin_group(&mut self, _name: &str, transform: Transform) {
        self.groups.push(transform);
    }

    fn end_group(&mut self) {
        self.groups.pop();
    }

    fn path(&mut self, part: &Part<'_>, style: PathStyle) {
        if let Some(colour) = style.fill {
            let polygons = part.runs().flat_map(|l| self.runs(l).map(|(p, _)| p)).collect();
            self.drawing.ops.push(DrawOp::Fill {
                colour: rgba(colour),
                polygons,
            });
        }
        if let Some((colour, width)) = style.ink {
            let (lines, closed) = part.runs().flat_map(|l| self.runs(l)).unzip();
            // The transform scales alike along both axes (a flip at most).
            let width = width * self.transform().sx.abs();
            self.drawing.ops.push(DrawOp::Stroke {
                colour: rgba(colour),
                width,
                lines,
                closed,
            });
        }
    }

    fn fade(&mut self, fade: &Fade<'_>) {
        let polygon = fade.outline.iter().map(|&p| self.point(p)).collect();
        self.drawing.ops.push(DrawOp::Fade {
            colour: rgba(fade.colour),
            polygon,
            from: self.point(fade.from),
            to: self.point(fade.to),
            opacity: fade.opacity,
        });
    }
}

impl ClipRenderer<'_> {
    /// What [`ClipRenderer::paint`] draws for the frame prepared in `scratch`, as shapes in
    /// pixels: [`ClipRenderer::scene`] recorded.
    ///
    /// # Panics
    /// If nothing was sampled into `scratch`.
    #[must_use]
    pub fn drawing(&self, scratch: &FrameScratch) -> FrameDrawing {
        let mut recorder = Recorder::default();
        paint_scene(&self.scene(scratch), &mut recorder);
        FrameDrawing {
            frame: scratch
                .frame()
                .expect("ClipRenderer::sample_into comes before drawing"),
            ..recorder.drawing
        }
    }
}
