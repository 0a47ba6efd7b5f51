//! What a frame may show besides the character, beyond the paper: the line of action drawn
//! over it and speed lines under it. Off by default; the geometry lives in
//! [`line_of_action`](crate::line_of_action) and [`geom::speed_lines`](crate::geom::speed_lines).

use super::compose::{InkedLine, PlacedFade};
use crate::anim::Pose;
use crate::geom::{DeformedFrame, Polylines, SpeedLine, SpeedLineSettings};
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

/// The line of action of `pose` as an open run of world points, inked at `width`.
pub(crate) fn line_of_action_line(rig: &Rig, pose: &Pose, width: f32) -> Option<InkedLine> {
    let line = line_of_action(rig, pose)?;
    let mut runs = Polylines::default();
    for p in line.polyline(64) {
        runs.push(p);
    }
    runs.end_run(false);
    Some(InkedLine {
        runs,
        colour: LINE_OF_ACTION,
        width,
    })
}

/// Places each speed line in the layer of the limb it trails: just below the first stroke on
/// that limb (its end bone and the bendable bones above it), so a near hand's lines cross
/// the body and a far hand's pass behind it. Lines of a limb with no stroke go under
/// everything. The ink is that of the first inked stroke on the line's bone.
pub(crate) fn place_speed_lines(rig: &Rig, art: &DeformedFrame, lines: &[SpeedLine]) -> Vec<PlacedFade> {
    let strokes = art.strokes();
    let mut placed: Vec<PlacedFade> = lines
        .iter()
        .filter_map(|line| {
            let outline = line.outline();
            let (&from, &to) = (line.points.first()?, line.points.last()?);
            if outline.is_empty() {
                return None;
            }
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
            let colour = rig
                .strokes()
                .iter()
                .filter(|s| s.bones().contains(&line.bone))
                .find_map(|s| s.ink())
                .unwrap_or(SPEED_INK);
            Some(PlacedFade {
                at,
                outline,
                from,
                to,
                colour,
                opacity: line.opacity,
            })
        })
        .collect();
    // Stable: lines at one place keep their order.
    placed.sort_by_key(|l| l.at);
    placed
}
