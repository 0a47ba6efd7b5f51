//! Rasterizing with tiny-skia: a thin layer that paints a [`DeformedFrame`] through a
//! world-to-pixel transform into a caller-owned pixmap, anti-aliased; and [`ClipRenderer`],
//! which frames a whole clip (fit, or following the root), draws the stage (ground line,
//! moving ticks, contact shadows) and the character, frame by frame.
//!
//! ```
//! use toonbend::{Rig, SolveOptions};
//! use toonbend::render::{ClipRenderer, RenderSettings};
//!
//! let rig = Rig::from_json(r##"{
//!   "format": "toonbend/1", "fps": 24,
//!   "bones": [
//!     { "name": "hip", "length": 1 },
//!     { "name": "leg", "parent": "hip", "rotation": -90, "length": 40, "bend": { "front": 1 } }
//!   ],
//!   "strokes": [ { "name": "leg", "bones": ["leg"], "kind": "limb", "path": "M0,0 L40,0",
//!                  "width": [8, 5], "fill": "#2f4b8f", "ink": "#1d1a1f" } ],
//!   "clips": { "swing": { "frames": 8, "loop": true, "timelines": {
//!     "leg": { "rotate": [ { "frame": 0, "value": -30 }, { "frame": 4, "value": 30 } ] } } } }
//! }"##)?;
//! let clip = rig.default_clip().unwrap();
//! let settings = RenderSettings { width: 64, height: 64, ..RenderSettings::default() };
//! let renderer = ClipRenderer::new(&rig, clip, &SolveOptions::default(), &settings)?;
//! let pixmap = renderer.frame_pixmap(3)?;
//! assert_eq!((pixmap.width(), pixmap.height()), (64, 64));
//! // The leg's ink is drawn: not every pixel is the background's.
//! assert!(pixmap.pixels().iter().any(|p| p != &pixmap.pixels()[0]));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod clip;
pub mod drawing;
mod frame;
mod overlay;
pub(crate) mod stage;

pub use clip::{ClipRenderer, Framing, MAX_LOOPED_FRAME, RenderError, RenderSettings};
pub use frame::{FrameScratch, FrameWorker};
pub use overlay::{LINE_OF_ACTION, Overlays};
pub use tiny_skia::{Pixmap, PixmapMut, Transform};

use tiny_skia::{Color, FillRule, LineCap, LineJoin, Paint, PathBuilder, Stroke};

use crate::geom::{Bounds, DeformedFrame, DeformedStroke, Polylines};
use crate::rig2d::{Rgba, StrokeKind, YAxis};

/// The world-to-pixel transform that centres `bounds` on a `width` x `height` canvas at the
/// largest scale leaving `margin` (a fraction of the smaller side) free on every side, with y
/// flipped when the rig's y is up.
#[must_use]
pub fn fit_transform(bounds: Bounds, width: u32, height: u32, margin: f32, y: YAxis) -> Transform {
    let (w, h) = (width as f32, height as f32);
    let m = margin.clamp(0.0, 0.45) * w.min(h);
    let span = bounds.size().max(glam::Vec2::splat(1e-6));
    let s = ((w - 2.0 * m).max(1.0) / span.x).min((h - 2.0 * m).max(1.0) / span.y);
    let sy = if y == YAxis::Up { -s } else { s };
    let c = bounds.centre();
    Transform::from_row(s, 0.0, 0.0, sy, 0.5 * w - s * c.x, 0.5 * h - sy * c.y)
}

/// Paints every stroke of `frame` into `pixmap` through `transform` (world to pixels),
/// anti-aliased, in the frame's drawing order. Nothing else is drawn: clear the pixmap first.
///
/// A limb paints its ink tube, then its fill tube over it, each as one path filled with the
/// nonzero rule, so the ink shows as one outline around the union of its pieces; limbs that
/// [join](DeformedStroke::joins_previous) are inked together, then filled together. A shape
/// is filled, then inked along its outline (round joins and caps); a line is inked (its ink
/// colour, or its fill colour when it has no ink).
pub fn draw_frame(frame: &DeformedFrame, transform: Transform, pixmap: &mut PixmapMut<'_>) {
    draw_strokes(frame.strokes(), transform, pixmap);
}

/// [`draw_frame`] of a run of a frame's strokes in drawing order (starting where no stroke
/// [joins](DeformedStroke::joins_previous) the one before), so that something can be drawn
/// between two runs.
pub(crate) fn draw_strokes(strokes: &[DeformedStroke], transform: Transform, pixmap: &mut PixmapMut<'_>) {
    paint_strokes(strokes, &mut SkiaPainter { transform, pixmap });
}

/// What [`draw_frame`] paints with: tiny-skia, or a recorder of the shapes
/// ([`drawing`]), so that both see one drawing order.
pub(crate) trait Painter {
    /// Fills every run of `all` as one path with the nonzero rule.
    fn fill<'a>(&mut self, all: impl Iterator<Item = &'a Polylines> + Clone, colour: Rgba);
    /// Strokes every run of `lines` at `width` (world units), round caps and joins.
    fn line(&mut self, lines: &Polylines, colour: Rgba, width: f32);
}

/// The drawing order of [`draw_frame`], for any [`Painter`].
pub(crate) fn paint_frame(frame: &DeformedFrame, painter: &mut impl Painter) {
    paint_strokes(frame.strokes(), painter);
}

/// The drawing order of [`draw_strokes`], for any [`Painter`].
pub(crate) fn paint_strokes(strokes: &[DeformedStroke], painter: &mut impl Painter) {
    let mut i = 0;
    while i < strokes.len() {
        let group = 1 + strokes[i + 1..].iter().take_while(|s| s.joins_previous).count();
        let group = &strokes[i..i + group];
        if group.len() > 1 {
            // One path per colour, so the pieces' union is anti-aliased once along its rim.
            let first = &group[0].style;
            if let Some(ink) = first.ink {
                painter.fill(group.iter().map(|s| &s.ink_body), ink);
            }
            if let Some(colour) = first.fill {
                painter.fill(group.iter().map(|s| &s.body), colour);
            }
        } else {
            paint_stroke(&group[0], painter);
        }
        i += group.len();
    }
}

fn paint_stroke(s: &DeformedStroke, painter: &mut impl Painter) {
    let style = &s.style;
    let one = std::iter::once;
    match s.kind {
        StrokeKind::Limb => {
            if let Some(colour) = style.ink {
                painter.fill(one(&s.ink_body), colour);
            }
            if let Some(colour) = style.fill {
                painter.fill(one(&s.body), colour);
            }
        }
        StrokeKind::Shape => {
            if let Some(colour) = style.fill {
                painter.fill(one(&s.centreline), colour);
            }
            if let Some(ink) = style.ink {
                painter.line(&s.centreline, ink, style.ink_width);
            }
        }
        StrokeKind::Line => {
            if let Some(colour) = style.ink.or(style.fill) {
                painter.line(&s.centreline, colour, style.ink_width);
            }
        }
    }
}

/// Paints into a pixmap through a world-to-pixel transform.
struct SkiaPainter<'p, 'q> {
    transform: Transform,
    pixmap: &'p mut PixmapMut<'q>,
}

impl Painter for SkiaPainter<'_, '_> {
    fn fill<'a>(&mut self, all: impl Iterator<Item = &'a Polylines> + Clone, colour: Rgba) {
        if let Some(path) = path_of_all(all) {
            self.pixmap
                .fill_path(&path, &paint(colour), FillRule::Winding, self.transform, None);
        }
    }

    fn line(&mut self, lines: &Polylines, colour: Rgba, width: f32) {
        if width <= 0.0 || width.is_nan() {
            return;
        }
        if let Some(path) = path_of(lines) {
            let stroke = Stroke {
                width,
                line_cap: LineCap::Round,
                line_join: LineJoin::Round,
                ..Stroke::default()
            };
            self.pixmap
                .stroke_path(&path, &paint(colour), &stroke, self.transform, None);
        }
    }
}

/// An anti-aliased solid paint.
#[must_use]
pub fn paint(colour: Rgba) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color(Color::from_rgba8(colour.r, colour.g, colour.b, colour.a));
    p.anti_alias = true;
    p
}

/// The runs of `lines` as one tiny-skia path (closed runs closed); `None` when empty.
#[must_use]
pub fn path_of(lines: &Polylines) -> Option<tiny_skia::Path> {
    path_of_all(std::iter::once(lines))
}

fn path_of_all<'a>(all: impl Iterator<Item = &'a Polylines> + Clone) -> Option<tiny_skia::Path> {
    let (runs, points) = all
        .clone()
        .fold((0, 0), |(r, p), l| (r + l.run_count(), p + l.points().len()));
    let mut pb = PathBuilder::with_capacity(runs * 2 + points, points);
    for lines in all {
        for (run, closed) in lines.runs() {
            let Some((first, rest)) = run.split_first() else {
                continue;
            };
            pb.move_to(first.x, first.y);
            for p in rest {
                pb.line_to(p.x, p.y);
            }
            if closed {
                pb.close();
            }
        }
    }
    pb.finish()
}
