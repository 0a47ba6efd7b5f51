//! The stage under the character: the ground line with tick marks fixed in the world (so a
//! travelling walk shows its travel), and a soft contact shadow under each caster that
//! shrinks and fades as it lifts.

use glam::Vec2;
use tiny_skia::{
    Color, GradientStop, Paint, PathBuilder, PixmapMut, Point, RadialGradient, Rect, SpreadMode, Transform,
};

use crate::anim::Pose;
use crate::geom::DeformedFrame;
use crate::rig2d::{BoneId, Rgba, Rig};

/// The shadow's colour at its centre: a warm dark brown, a third opaque.
const SHADOW: (u8, u8, u8, f32) = (72, 54, 38, 0.34);

/// The stage of one clip, fixed when the renderer is built.
#[derive(Clone, Debug)]
pub(crate) struct StagePlan {
    /// The ground's y in world axes.
    pub ground: f32,
    /// `1.0` when y is up, `-1.0` when down: `y * up` is a height.
    pub up: f32,
    /// What casts shadows.
    pub casters: Vec<Caster>,
    /// World distance between tick marks.
    pub spacing: f32,
    /// The character's height in world units (over the clip), for line weights.
    pub height: f32,
}

/// A bone that casts a contact shadow, and the strokes drawn on it alone.
#[derive(Clone, Debug)]
pub(crate) struct Caster {
    pub bone: BoneId,
    /// Positions in the deformed frame (drawing order) of the strokes on this bone alone.
    pub strokes: Vec<usize>,
}

/// Where a caster is on one frame: its horizontal extent and its lowest height.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Footprint {
    pub x0: f32,
    pub x1: f32,
    /// The smallest `y * up` of its art.
    pub low: f32,
}

impl Caster {
    /// The caster on `bone`, with its strokes located in drawing order.
    pub fn new(rig: &Rig, bone: BoneId) -> Caster {
        let strokes = rig
            .draw_order()
            .iter()
            .enumerate()
            .filter(|&(_, &i)| rig.strokes()[i].bones() == [bone])
            .map(|(pos, _)| pos)
            .collect();
        Caster { bone, strokes }
    }

    /// Its footprint on one frame: from its own art, or from its joints when it has none.
    pub fn measure(&self, frame: &DeformedFrame, pose: &Pose, up: f32) -> Footprint {
        let mut f = Footprint {
            x0: f32::INFINITY,
            x1: f32::NEG_INFINITY,
            low: f32::INFINITY,
        };
        let take = |f: &mut Footprint, p: Vec2| {
            f.x0 = f.x0.min(p.x);
            f.x1 = f.x1.max(p.x);
            f.low = f.low.min(p.y * up);
        };
        for &pos in &self.strokes {
            if let Some(b) = frame.strokes().get(pos).and_then(|s| s.bounds()) {
                take(&mut f, b.min);
                take(&mut f, b.max);
            }
        }
        if !f.low.is_finite() {
            let b = pose.bone(self.bone);
            take(&mut f, b.start);
            take(&mut f, b.end);
        }
        f
    }
}

/// The ground line and its tick marks on one frame, in pixels.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct GroundMarks {
    /// The line across the canvas, `[left, top, right, bottom]`.
    pub line: [f32; 4],
    /// Line weight of the ticks.
    pub weight: f32,
    /// Each tick from the line down: `[x0, y0, x1, y1]`.
    pub ticks: Vec<[f32; 4]>,
}

/// Where the ground is drawn on a `w` x `h` canvas through `transform`.
pub(crate) fn ground_marks(plan: &StagePlan, transform: Transform, w: f32, h: f32) -> GroundMarks {
    let scale = transform.sx.abs();
    let mut at = Point::from_xy(0.0, plan.ground);
    transform.map_point(&mut at);
    let gy = at.y;
    let weight = (plan.height * scale * 0.008).max(1.0);
    let mut marks = GroundMarks {
        line: [0.0, gy - 0.5 * weight, w, gy + 0.5 * weight],
        weight,
        ticks: Vec::new(),
    };
    // Ticks at multiples of the spacing in world x, so they slide under a followed walker.
    let inverse = transform.invert().unwrap_or_default();
    let (mut left, mut right) = (Point::from_xy(0.0, gy), Point::from_xy(w, gy));
    inverse.map_point(&mut left);
    inverse.map_point(&mut right);
    let (x0, x1) = (left.x.min(right.x), left.x.max(right.x));
    let spacing = plan.spacing;
    if spacing <= 0.0 || spacing.is_nan() || ((x1 - x0) / spacing) > 10_000.0 {
        return marks;
    }
    let depth = (plan.height * scale * 0.035).max(2.0);
    let lean = 0.6 * depth;
    let first = (x0 / spacing).floor() as i64 - 1;
    let last = (x1 / spacing).ceil() as i64 + 1;
    for k in first..=last {
        let mut p = Point::from_xy(k as f32 * spacing, plan.ground);
        transform.map_point(&mut p);
        if p.x < -depth || p.x > w + depth {
            continue;
        }
        // A short hatch below the line, leaning back like a cartoon's ground marks.
        marks
            .ticks
            .push([p.x, gy, p.x - lean, (gy + depth).min(h + depth)]);
    }
    marks
}

/// Draws the ground line across the canvas and its tick marks, through `transform`.
pub(crate) fn draw_ground(plan: &StagePlan, colour: Rgba, transform: Transform, pixmap: &mut PixmapMut<'_>) {
    let (w, h) = (pixmap.width() as f32, pixmap.height() as f32);
    let marks = ground_marks(plan, transform, w, h);
    let paint = super::paint(colour);
    let [l, t, r, b] = marks.line;
    if let Some(rect) = Rect::from_ltrb(l, t, r, b) {
        pixmap.fill_rect(rect, &paint, Transform::identity(), None);
    }
    let mut pb = PathBuilder::new();
    for [x0, y0, x1, y1] in &marks.ticks {
        pb.move_to(*x0, *y0);
        pb.line_to(*x1, *y1);
    }
    if let Some(path) = pb.finish() {
        let stroke = tiny_skia::Stroke {
            width: marks.weight,
            line_cap: tiny_skia::LineCap::Round,
            ..tiny_skia::Stroke::default()
        };
        pixmap.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
    }
}

/// A contact shadow on one frame, in pixels: an ellipse filled with a radial gradient.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ShadowOval {
    /// Centre.
    pub centre: [f32; 2],
    /// Radii.
    pub radii: [f32; 2],
    /// The gradient from the centre out: offset, then straight RGBA from 0 to 1.
    pub stops: [(f32, [f32; 4]); 3],
}

/// The shadows under the casters of one frame, through `transform`.
pub(crate) fn shadow_ovals(
    plan: &StagePlan,
    frame: &DeformedFrame,
    pose: &Pose,
    transform: Transform,
) -> impl Iterator<Item = ShadowOval> {
    let scale = transform.sx.abs();
    plan.casters.iter().filter_map(move |c| {
        let f = c.measure(frame, pose, plan.up);
        let (centre, rx, ry, alpha) = shadow_shape(plan, f)?;
        let mut p = Point::from_xy(centre, plan.ground);
        transform.map_point(&mut p);
        let (rx, ry) = (rx * scale, ry * scale);
        if !(rx >= 0.5 && ry >= 0.25) {
            return None;
        }
        let (r, g, b, a) = SHADOW;
        let colour = |k: f32| {
            [
                r as f32 / 255.0,
                g as f32 / 255.0,
                b as f32 / 255.0,
                a * alpha * k,
            ]
        };
        Some(ShadowOval {
            centre: [p.x, p.y],
            radii: [rx, ry],
            stops: [(0.0, colour(1.0)), (0.55, colour(0.75)), (1.0, colour(0.0))],
        })
    })
}

/// Draws a soft elliptical shadow on the ground under each caster.
pub(crate) fn draw_shadows(
    plan: &StagePlan,
    frame: &DeformedFrame,
    pose: &Pose,
    transform: Transform,
    pixmap: &mut PixmapMut<'_>,
) {
    for oval in shadow_ovals(plan, frame, pose, transform) {
        let [x, y] = oval.centre;
        let [rx, ry] = oval.radii;
        let stops = oval
            .stops
            .iter()
            .map(|&(at, [r, g, b, a])| {
                GradientStop::new(at, Color::from_rgba(r, g, b, a).unwrap_or(Color::TRANSPARENT))
            })
            .collect();
        let Some(shader) = RadialGradient::new(
            Point::from_xy(0.0, 0.0),
            0.0,
            Point::from_xy(0.0, 0.0),
            1.0,
            stops,
            SpreadMode::Pad,
            Transform::from_row(rx, 0.0, 0.0, ry, x, y),
        ) else {
            continue;
        };
        let paint = Paint {
            shader,
            anti_alias: true,
            ..Paint::default()
        };
        if let Some(rect) = Rect::from_xywh(x - rx, y - ry, 2.0 * rx, 2.0 * ry)
            && let Some(path) = PathBuilder::from_oval(rect)
        {
            pixmap.fill_path(
                &path,
                &paint,
                tiny_skia::FillRule::Winding,
                Transform::identity(),
                None,
            );
        }
    }
}

/// The shadow of a footprint: centre x, radii and opacity, in world units. It is as wide as
/// the caster on the ground and shrinks and fades as the caster lifts by its own length.
pub(crate) fn shadow_shape(plan: &StagePlan, f: Footprint) -> Option<(f32, f32, f32, f32)> {
    if !(f.x0.is_finite() && f.x1.is_finite() && f.low.is_finite()) {
        return None;
    }
    let size = (f.x1 - f.x0).max(plan.height * 0.05);
    let lift = (f.low - plan.ground * plan.up).max(0.0);
    let k = 1.0 / (1.0 + 2.5 * lift / size);
    let rx = 0.5 * size * 1.15 * (0.45 + 0.55 * k);
    Some((0.5 * (f.x0 + f.x1), rx, rx * 0.24, k))
}
