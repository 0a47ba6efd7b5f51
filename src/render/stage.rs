//! The stage under the character: the ground line with tick marks fixed in the world (so a
//! travelling walk shows its travel), and a soft contact shadow under each caster that
//! shrinks and fades as it lifts.

use glam::Vec2;
use tiny_skia::{Point, Transform};

use crate::anim::Pose;
use crate::geom::DeformedFrame;
use crate::rig2d::{BoneId, Rig};

/// The shadow's colour at its centre: a warm dark brown, a third opaque.
pub const SHADOW: (u8, u8, u8, f32) = (72, 54, 38, 0.34);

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

/// The ground line and its tick marks on a canvas, in pixels.
#[derive(Clone, Debug, PartialEq)]
pub struct GroundMarks {
    /// The line's y.
    pub y: f32,
    /// The line's and the ticks' weight.
    pub weight: f32,
    /// Each tick as a segment, drawn with round caps.
    pub ticks: Vec<(Point, Point)>,
}

/// Where the ground line and its ticks fall on a `width` x `height` canvas through `transform`.
pub(crate) fn ground_marks(plan: &StagePlan, transform: Transform, width: f32, height: f32) -> GroundMarks {
    let (w, h) = (width, height);
    let scale = transform.sx.abs();
    let mut at = Point::from_xy(0.0, plan.ground);
    transform.map_point(&mut at);
    let gy = at.y;
    let mut marks = GroundMarks {
        y: gy,
        weight: (plan.height * scale * 0.008).max(1.0),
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
        marks.ticks.push((
            Point::from_xy(p.x, gy),
            Point::from_xy(p.x - lean, (gy + depth).min(h + depth)),
        ));
    }
    marks
}

/// A contact shadow on a canvas, in pixels: an ellipse filled with [`SHADOW`] fading out
/// through [`SHADOW_STOPS`], its opacity scaled by `alpha`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShadowOval {
    /// Centre x.
    pub cx: f32,
    /// Centre y.
    pub cy: f32,
    /// Radius along x.
    pub rx: f32,
    /// Radius along y.
    pub ry: f32,
    /// The factor on [`SHADOW`]'s opacity (1 on the ground, less as the caster lifts).
    pub alpha: f32,
}

/// The radial stops of a shadow: offset from the centre (0) to the rim (1), and the factor
/// on the shadow's opacity there.
pub const SHADOW_STOPS: [(f32, f32); 3] = [(0.0, 1.0), (0.55, 0.75), (1.0, 0.0)];

/// The contact shadows of one frame on the canvas through `transform`.
pub(crate) fn shadow_ovals(
    plan: &StagePlan,
    frame: &DeformedFrame,
    pose: &Pose,
    transform: Transform,
) -> Vec<ShadowOval> {
    let scale = transform.sx.abs();
    let mut out = Vec::with_capacity(plan.casters.len());
    for c in &plan.casters {
        let f = c.measure(frame, pose, plan.up);
        let Some((centre, rx, ry, alpha)) = shadow_shape(plan, f) else {
            continue;
        };
        let mut p = Point::from_xy(centre, plan.ground);
        transform.map_point(&mut p);
        let (rx, ry) = (rx * scale, ry * scale);
        if rx >= 0.5 && ry >= 0.25 {
            out.push(ShadowOval {
                cx: p.x,
                cy: p.y,
                rx,
                ry,
                alpha,
            });
        }
    }
    out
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
