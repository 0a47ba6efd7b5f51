//! The tiny-skia painter: a frame's [composition](super::compose) rasterized into a
//! caller-owned pixmap, anti-aliased, and the helpers that map the model's paint and
//! polylines onto tiny-skia's.

use tiny_skia::{
    Color, FillRule, GradientStop, LineCap, LineJoin, LinearGradient, Paint, PathBuilder, PixmapMut, Point,
    RadialGradient, Rect, SpreadMode, Stroke, Transform,
};

use super::compose::{Fade, GroupStack, Painter, Part, PathStyle, paint_strokes};
use super::stage::{GroundMarks, SHADOW, SHADOW_STOPS, ShadowOval};
use crate::geom::{Bounds, DeformedFrame, Polylines};
use crate::rig2d::{Rgba, YAxis};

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
/// anti-aliased, in the frame's drawing order, as [`paint_strokes`] orders them. Nothing
/// else is drawn: clear the pixmap first.
pub fn draw_frame(frame: &DeformedFrame, transform: Transform, pixmap: &mut PixmapMut<'_>) {
    let mut painter = PixmapPainter::new(pixmap);
    painter.begin_group(super::compose::CHARACTER_GROUP, transform);
    paint_strokes(frame.strokes(), &mut painter);
    painter.end_group();
}

/// Paints into a pixmap: the stage in pixels, groups through their transforms.
pub struct PixmapPainter<'p, 'q> {
    pixmap: &'p mut PixmapMut<'q>,
    /// The open groups' transforms, innermost last.
    groups: GroupStack,
}

impl<'p, 'q> PixmapPainter<'p, 'q> {
    /// A painter drawing into `pixmap`.
    pub fn new(pixmap: &'p mut PixmapMut<'q>) -> PixmapPainter<'p, 'q> {
        PixmapPainter {
            pixmap,
            groups: GroupStack::default(),
        }
    }

    fn transform(&self) -> Transform {
        self.groups.current()
    }
}

impl Painter for PixmapPainter<'_, '_> {
    fn clear(&mut self, _width: u32, _height: u32, background: Rgba) {
        let c = background;
        self.pixmap.fill(Color::from_rgba8(c.r, c.g, c.b, c.a));
    }

    fn ground(&mut self, marks: &GroundMarks, colour: Rgba) {
        let w = self.pixmap.width() as f32;
        let paint = paint(colour);
        let (gy, weight) = (marks.y, marks.weight);
        if let Some(r) = Rect::from_ltrb(0.0, gy - 0.5 * weight, w, gy + 0.5 * weight) {
            self.pixmap.fill_rect(r, &paint, Transform::identity(), None);
        }
        let mut pb = PathBuilder::new();
        for (a, b) in &marks.ticks {
            pb.move_to(a.x, a.y);
            pb.line_to(b.x, b.y);
        }
        if let Some(path) = pb.finish() {
            let stroke = Stroke {
                width: weight,
                line_cap: LineCap::Round,
                ..Stroke::default()
            };
            self.pixmap
                .stroke_path(&path, &paint, &stroke, Transform::identity(), None);
        }
    }

    fn shadow(&mut self, o: &ShadowOval) {
        let (r, g, b, a) = SHADOW;
        let colour = |k: f32| {
            Color::from_rgba(
                f32::from(r) / 255.0,
                f32::from(g) / 255.0,
                f32::from(b) / 255.0,
                a * o.alpha * k,
            )
            .unwrap_or(Color::TRANSPARENT)
        };
        let stops = SHADOW_STOPS
            .iter()
            .map(|&(at, k)| GradientStop::new(at, colour(k)))
            .collect();
        let Some(shader) = RadialGradient::new(
            Point::from_xy(0.0, 0.0),
            0.0,
            Point::from_xy(0.0, 0.0),
            1.0,
            stops,
            SpreadMode::Pad,
            Transform::from_row(o.rx, 0.0, 0.0, o.ry, o.cx, o.cy),
        ) else {
            return;
        };
        let paint = Paint {
            shader,
            anti_alias: true,
            ..Paint::default()
        };
        if let Some(oval) = Rect::from_xywh(o.cx - o.rx, o.cy - o.ry, 2.0 * o.rx, 2.0 * o.ry)
            && let Some(path) = PathBuilder::from_oval(oval)
        {
            self.pixmap
                .fill_path(&path, &paint, FillRule::Winding, Transform::identity(), None);
        }
    }

    fn begin_group(&mut self, _name: &str, transform: Transform) {
        self.groups.push(transform);
    }

    fn end_group(&mut self) {
        self.groups.pop();
    }

    fn path(&mut self, part: &Part<'_>, style: PathStyle) {
        let Some(path) = path_of_all(part.runs()) else {
            return;
        };
        let transform = self.transform();
        if let Some(colour) = style.fill {
            self.pixmap
                .fill_path(&path, &paint(colour), FillRule::Winding, transform, None);
        }
        if let Some((colour, width)) = style.ink {
            let stroke = Stroke {
                width,
                line_cap: LineCap::Round,
                line_join: LineJoin::Round,
                ..Stroke::default()
            };
            self.pixmap
                .stroke_path(&path, &paint(colour), &stroke, transform, None);
        }
    }

    fn fade(&mut self, fade: &Fade<'_>) {
        let Some((first, rest)) = fade.outline.split_first() else {
            return;
        };
        let ink = fade.colour;
        let colour = |opacity: f32| {
            Color::from_rgba(
                f32::from(ink.r) / 255.0,
                f32::from(ink.g) / 255.0,
                f32::from(ink.b) / 255.0,
                (opacity * f32::from(ink.a) / 255.0).clamp(0.0, 1.0),
            )
            .unwrap_or(Color::BLACK)
        };
        let Some(shader) = LinearGradient::new(
            Point::from_xy(fade.from.x, fade.from.y),
            Point::from_xy(fade.to.x, fade.to.y),
            vec![
                GradientStop::new(0.0, colour(fade.opacity)),
                GradientStop::new(1.0, colour(0.0)),
            ],
            SpreadMode::Pad,
            Transform::identity(),
        ) else {
            return;
        };
        let mut pb = PathBuilder::with_capacity(rest.len() + 2, rest.len() + 1);
        pb.move_to(first.x, first.y);
        for p in rest {
            pb.line_to(p.x, p.y);
        }
        pb.close();
        let Some(path) = pb.finish() else { return };
        let paint = Paint {
            shader,
            anti_alias: true,
            ..Paint::default()
        };
        let transform = self.transform();
        self.pixmap
            .fill_path(&path, &paint, FillRule::Winding, transform, None);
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
