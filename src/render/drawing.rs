//! A frame's drawing as data: every shape [`ClipRenderer::paint`] fills or strokes, in pixels
//! and in painting order, for another 2D library to draw the same frame (the benchmark's
//! peer comparison). Serializes to JSON.
//!
//! This is benchmark support, not an export format: its shape follows the painter.

use serde::Serialize;
use tiny_skia::Transform;

use super::clip::ClipRenderer;
use super::frame::FrameScratch;
use super::{Painter, paint_frame, stage};
use crate::geom::Polylines;
use crate::rig2d::Rgba;

/// One frame's drawing on a canvas of `width` x `height` pixels, y down.
#[derive(Clone, Debug, PartialEq, Serialize)]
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
struct Recorder {
    transform: Transform,
    ops: Vec<DrawOp>,
}

impl Recorder {
    fn runs<'l>(&self, lines: &'l Polylines) -> impl Iterator<Item = (Vec<[f32; 2]>, bool)> + 'l {
        let t = self.transform;
        lines.runs().map(move |(run, closed)| {
            let points = run
                .iter()
                .map(|p| {
                    let mut q = tiny_skia::Point::from_xy(p.x, p.y);
                    t.map_point(&mut q);
                    [q.x, q.y]
                })
                .collect();
            (points, closed)
        })
    }
}

impl Painter for Recorder {
    fn fill<'a>(&mut self, all: impl Iterator<Item = &'a Polylines> + Clone, colour: Rgba) {
        let polygons: Vec<Vec<[f32; 2]>> = all.flat_map(|l| self.runs(l).map(|(p, _)| p)).collect();
        if !polygons.is_empty() {
            self.ops.push(DrawOp::Fill {
                colour: rgba(colour),
                polygons,
            });
        }
    }

    fn line(&mut self, lines: &Polylines, colour: Rgba, width: f32) {
        if width <= 0.0 || width.is_nan() || lines.is_empty() {
            return;
        }
        let (lines, closed): (Vec<_>, Vec<_>) = self.runs(lines).unzip();
        // The transform scales alike along both axes (a flip at most).
        let width = width * self.transform.sx.abs();
        self.ops.push(DrawOp::Stroke {
            colour: rgba(colour),
            width,
            lines,
            closed,
        });
    }
}

impl ClipRenderer<'_> {
    /// What [`ClipRenderer::paint`] draws for the frame prepared in `scratch`, as shapes in
    /// pixels: the ground, the shadows, then the character.
    ///
    /// # Panics
    /// If nothing was sampled into `scratch`.
    #[must_use]
    pub fn drawing(&self, scratch: &FrameScratch) -> FrameDrawing {
        let frame = scratch
            .frame()
            .expect("ClipRenderer::sample_into comes before drawing");
        let transform = self.transform(frame);
        let (w, h) = (self.settings.width, self.settings.height);
        let mut ops = Vec::new();
        if let Some(colour) = self.settings.ground {
            let marks = stage::ground_marks(&self.stage, transform, w as f32, h as f32);
            let half = 0.5 * marks.weight;
            ops.push(DrawOp::Rect {
                colour: rgba(colour),
                ltrb: [0.0, marks.y - half, w as f32, marks.y + half],
            });
            if !marks.ticks.is_empty() {
                ops.push(DrawOp::Stroke {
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
        if self.settings.shadows {
            let ovals = stage::shadow_ovals(&self.stage, scratch.art(), scratch.pose(), transform);
            let (r, g, b, a) = stage::SHADOW;
            let rgb = [r, g, b].map(|c| f32::from(c) / 255.0);
            ops.extend(ovals.into_iter().map(|o| {
                DrawOp::Shadow {
                    centre: [o.cx, o.cy],
                    radii: [o.rx, o.ry],
                    stops: stage::SHADOW_STOPS
                        .iter()
                        .map(|&(at, k)| (at, [rgb[0], rgb[1], rgb[2], a * o.alpha * k]))
                        .collect(),
                }
            }));
        }
        let mut recorder = Recorder { transform, ops };
        paint_frame(scratch.art(), &mut recorder);
        FrameDrawing {
            frame,
            width: w,
            height: h,
            background: rgba(self.settings.background),
            ops: recorder.ops,
        }
    }
}
