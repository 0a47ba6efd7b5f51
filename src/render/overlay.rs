//! What a frame may show besides the character, beyond the paper: the line of action drawn
//! over it and speed lines under it. Off by default; the geometry lives in
//! [`line_of_action`](crate::line_of_action) and [`geom::speed_lines`](crate::geom::speed_lines).

use tiny_skia::{
    Color, FillRule, GradientStop, LineCap, LineJoin, LinearGradient, Paint, PathBuilder, PixmapMut, Point,
    SpreadMode, Stroke, Transform,
};

use crate::anim::Pose;
use crate::geom::{DeformedFrame, SpeedLine, SpeedLineSettings};
use crate::line_of_action::line_of_action;
use crate::rig2d::{Rgba, Rig};

/// What is drawn besides the character. `Default`: nothing, the paper's frame.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Overlays {
    /// The line of action, a translucent stroke over the character.
    pub line_of_action: bool,
    /// Speed lines behind the fastest hands and feet; `None` draws none.
    pub motion_lines: Option<SpeedLineSettings>,
}

/// The line of action's colour: an animator's blue pencil, translucent.
pub const LINE_OF_ACTION: Rgba = Rgba {
    r: 0x1f,
    g: 0x8f,
    b: 0xe0,
    a: 0xa8,
};

/// The speed lines' ink when the rig gives none: the walker's outline colour.
const SPEED_INK: Rgba = Rgba {
    r: 0x1d,
    g: 0x1a,
    b: 0x1f,
    a: 0xff,
};

/// The line of action of `pose` as a stroke of `width` world units.
pub(crate) fn draw_line_of_action(
    rig: &Rig,
    pose: &Pose,
    width: f32,
    transform: Transform,
    pixmap: &mut PixmapMut<'_>,
) {
    let Some(line) = line_of_action(rig, pose) else {
        return;
    };
    let points = line.polyline(64);
    let mut pb = PathBuilder::with_capacity(points.len(), points.len());
    pb.move_to(points[0].x, points[0].y);
    for p in &points[1..] {
        pb.line_to(p.x, p.y);
    }
    let Some(path) = pb.finish() else {
        return;
    };
    let stroke = Stroke {
        width,
        line_cap: LineCap::Round,
        line_join: LineJoin::Round,
        ..Stroke::default()
    };
    pixmap.stroke_path(&path, &super::paint(LINE_OF_ACTION), &stroke, transform, None);
}

/// Draws `art` with `lines` among its strokes: each line in the layer of the limb it trails,
/// just below the first stroke on that limb (its end bone and the bendable bones above it),
/// so a near hand's lines cross the body and a far hand's pass behind it. Lines of a limb with
/// no stroke go under everything.
pub(crate) fn draw_with_speed_lines(
    rig: &Rig,
    art: &DeformedFrame,
    lines: &[SpeedLine],
    transform: Transform,
    pixmap: &mut PixmapMut<'_>,
) {
    let strokes = art.strokes();
    let mut layered: Vec<(usize, &SpeedLine)> = lines
        .iter()
        .map(|line| {
            let mut limb = vec![line.bone];
            let mut a = rig.bone(line.bone).parent();
            while let Some(p) = a.filter(|&p| rig.bone(p).bend().is_some()) {
                limb.push(p);
                a = rig.bone(p).parent();
            }
            let mut at = strokes
                .iter()
                .position(|s| rig.strokes()[s.stroke].bones().iter().any(|b| limb.contains(b)))
                .unwrap_or(0);
            // Never between strokes drawn as one shape.
            while at > 0 && strokes[at].joins_previous {
                at -= 1;
            }
            (at, line)
        })
        .collect();
    layered.sort_by_key(|l| l.0);
    let mut drawn = 0;
    for (at, line) in layered {
        super::draw_strokes(&strokes[drawn..at], transform, pixmap);
        draw_speed_lines(rig, std::slice::from_ref(line), transform, pixmap);
        drawn = at;
    }
    super::draw_strokes(&strokes[drawn..], transform, pixmap);
}

/// Fills each speed line's tapered outline with its ink, fading from its opacity at the head
/// to nothing at the tail. The ink is that of the first inked stroke on the line's bone.
pub(crate) fn draw_speed_lines(
    rig: &Rig,
    lines: &[SpeedLine],
    transform: Transform,
    pixmap: &mut PixmapMut<'_>,
) {
    for line in lines {
        let outline = line.outline();
        let (Some(first), Some(head), Some(tail)) =
            (outline.first(), line.points.first(), line.points.last())
        else {
            continue;
        };
        let ink = rig
            .strokes()
            .iter()
            .filter(|s| s.bones().contains(&line.bone))
            .find_map(|s| s.ink())
            .unwrap_or(SPEED_INK);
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
            Point::from_xy(head.x, head.y),
            Point::from_xy(tail.x, tail.y),
            vec![
                GradientStop::new(0.0, colour(line.opacity)),
                GradientStop::new(1.0, colour(0.0)),
            ],
            SpreadMode::Pad,
            Transform::identity(),
        ) else {
            continue;
        };
        let mut pb = PathBuilder::with_capacity(outline.len() + 1, outline.len());
        pb.move_to(first.x, first.y);
        for p in &outline[1..] {
            pb.line_to(p.x, p.y);
        }
        pb.close();
        let Some(path) = pb.finish() else { continue };
        let paint = Paint {
            shader,
            anti_alias: true,
            ..Paint::default()
        };
        pixmap.fill_path(&path, &paint, FillRule::Winding, transform, None);
    }
}
