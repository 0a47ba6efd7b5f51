//! Speed lines for a still (implied motion, which the paper names as future work in its
//! section 7): a few thin tapered lines trailing behind the fastest limb ends along the path
//! they took over the last few frames, as comics draw them. Pure geometry in world space;
//! the renderer paints them.

use glam::Vec2;

use crate::anim::{self, Pose};
use crate::bend::perp;
use crate::rig2d::{BoneId, ClipId, Rig};

/// How speed lines are chosen and shaped. Lengths are fractions of the character's size
/// (its height), speeds in sizes per second. `Default` gives the values on each field.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedLineSettings {
    /// How far back the trail looks, in frames. Default 4.
    pub window_frames: f32,
    /// The slowest limb end that gets lines, in sizes per second: one line at this speed,
    /// one more for each size per second faster. Default 1.5 (the walker's walk reaches 2, its
    /// run 4, its throwing hand 5).
    pub min_speed: f32,
    /// An end gets lines only when it moves at least this fraction of the fastest end's
    /// speed. Default 0.55.
    pub of_fastest: f32,
    /// At most this many ends get lines. Default 2.
    pub max_ends: usize,
    /// At most this many lines per end. Default 4.
    pub max_lines: usize,
    /// The longest line, as a fraction of the size. Default 0.5.
    pub max_length: f32,
    /// Width at the head of a line, as a fraction of the size. Default 1/75 (a little more
    /// than the walker's outline at the head, so a line reads at thumbnail size).
    pub width: f32,
}

impl Default for SpeedLineSettings {
    fn default() -> Self {
        SpeedLineSettings {
            window_frames: 4.0,
            min_speed: 1.5,
            of_fastest: 0.55,
            max_ends: 2,
            max_lines: 4,
            max_length: 0.5,
            width: 1.0 / 75.0,
        }
    }
}

/// One speed line: a centreline from its head (just behind the limb end) back along the
/// end's path to its tail, tapering and fading toward the tail.
#[derive(Clone, Debug, PartialEq)]
pub struct SpeedLine {
    /// The bone whose art it trails (a hand, a foot).
    pub bone: BoneId,
    /// Centre points, head first.
    pub points: Vec<Vec2>,
    /// Width at the head in world units; the line narrows to nothing at the tail.
    pub width: f32,
    /// Opacity at the head, 0 to 1; it fades to 0 at the tail.
    pub opacity: f32,
}

impl SpeedLine {
    /// The closed outline of the tapered line: one side head to tail, the other back.
    #[must_use]
    pub fn outline(&self) -> Vec<Vec2> {
        let n = self.points.len();
        if n < 2 {
            return Vec::new();
        }
        let mut along = vec![0.0f32; n];
        for i in 1..n {
            along[i] = along[i - 1] + self.points[i].distance(self.points[i - 1]);
        }
        let total = along[n - 1].max(1e-6);
        let mut left = Vec::with_capacity(n);
        let mut right = Vec::with_capacity(n);
        for (i, s) in along.iter().enumerate() {
            let d = self.points[(i + 1).min(n - 1)] - self.points[i.saturating_sub(1)];
            let normal = perp(d.normalize_or(Vec2::X));
            let half = 0.5 * self.width * (1.0 - s / total);
            left.push(self.points[i] + normal * half);
            right.push(self.points[i] - normal * half);
        }
        right.reverse();
        left.extend(right);
        left
    }

    /// Length along the centreline.
    #[must_use]
    pub fn length(&self) -> f32 {
        self.points.windows(2).map(|w| w[0].distance(w[1])).sum()
    }
}

/// A limb end that may get lines: a leaf bone (no children) below a bone that bends.
fn limb_ends(rig: &Rig) -> Vec<BoneId> {
    rig.bone_ids()
        .filter(|&b| rig.bone(b).children().is_empty())
        .filter(|&b| {
            let mut a = rig.bone(b).parent();
            while let Some(p) = a {
                if rig.bone(p).bend().is_some() {
                    return true;
                }
                a = rig.bone(p).parent();
            }
            false
        })
        .collect()
}

/// The point a line trails: the middle of the bone (the middle of a glove or a shoe).
fn tracked(pose: &Pose, b: BoneId) -> Vec2 {
    let p = pose.bone(b);
    (p.start + p.end) * 0.5
}

/// Sub-frame samples per frame of a trail.
const STEPS_PER_FRAME: usize = 4;

/// The speed lines of `frame` of `clip` for a character of `size` (world units, its height):
/// the ends moving fastest over the last frame, in world space, each with lines along the
/// path it took over the last `window_frames`, more and longer the faster it moves.
///
/// A clip that does not loop has no path before its first frame: a trail stops there.
#[must_use]
pub fn speed_lines(
    rig: &Rig,
    clip: ClipId,
    frame: usize,
    size: f32,
    settings: &SpeedLineSettings,
) -> Vec<SpeedLine> {
    let ends = limb_ends(rig);
    if ends.is_empty() || !(size > 0.0 && size.is_finite()) {
        return Vec::new();
    }
    let looping = rig.clip(clip).looping();
    let now = frame as f32;
    let earliest = if looping { f32::NEG_INFINITY } else { 0.0 };
    let steps = (settings.window_frames.max(0.0) * STEPS_PER_FRAME as f32).ceil() as usize;
    // paths[e][k]: end e at now - k / STEPS_PER_FRAME.
    let mut paths = vec![Vec::with_capacity(steps + 1); ends.len()];
    let mut pose = Pose::default();
    for k in 0..=steps {
        let t = now - k as f32 / STEPS_PER_FRAME as f32;
        if t < earliest {
            break;
        }
        anim::sample_into(rig, Some(clip), t, &mut pose);
        for (path, &b) in paths.iter_mut().zip(&ends) {
            path.push(tracked(&pose, b));
        }
    }
    // Speed over the last frame, in sizes per second.
    let speed = |path: &Vec<Vec2>| match path.get(STEPS_PER_FRAME) {
        Some(&before) => path[0].distance(before) * rig.fps() / size,
        None => 0.0,
    };
    let speeds: Vec<f32> = paths.iter().map(speed).collect();
    let fastest = speeds.iter().copied().fold(0.0, f32::max);
    let mut order: Vec<usize> = (0..ends.len())
        .filter(|&e| speeds[e] >= settings.min_speed && speeds[e] >= settings.of_fastest * fastest)
        .collect();
    order.sort_by(|&a, &b| speeds[b].total_cmp(&speeds[a]));
    order.truncate(settings.max_ends);

    let mut lines = Vec::new();
    for e in order {
        let b = ends[e];
        let reach = rig.bone(b).length().max(1e-3);
        // One line at the slowest speed that gets any, one more per size per second faster.
        let count = (1 + (speeds[e] - settings.min_speed).max(0.0).floor() as usize)
            .clamp(1, settings.max_lines.max(1));
        // The lines start behind the hand or shoe, across about half its length.
        let gap = 0.6 * reach;
        let spread = 0.5 * reach;
        let path = &paths[e];
        let longest = (settings.max_length * size).min(trail_length(path) - gap);
        if longest < 0.04 * size {
            continue;
        }
        for i in 0..count {
            let x = if count == 1 {
                0.0
            } else {
                i as f32 / (count - 1) as f32 * 2.0 - 1.0
            };
            // Middle lines longest; a fixed stagger so neighbours do not end together.
            let stagger = [1.0, 0.82, 0.93, 0.74][i % 4];
            let length = longest * (1.0 - 0.3 * x.abs()) * stagger;
            let points = offset_piece(path, gap, gap + length, 0.5 * spread * x);
            if points.len() >= 2 {
                lines.push(SpeedLine {
                    bone: b,
                    points,
                    width: settings.width * size,
                    opacity: 0.85,
                });
            }
        }
    }
    lines
}

fn trail_length(path: &[Vec2]) -> f32 {
    path.windows(2).map(|w| w[0].distance(w[1])).sum()
}

/// The piece of `path` from arc length `from` to `to`, offset sideways by `offset` (toward
/// the left of the path's direction of travel back in time).
fn offset_piece(path: &[Vec2], from: f32, to: f32, offset: f32) -> Vec<Vec2> {
    let mut out = Vec::new();
    let mut at = 0.0f32;
    for (i, w) in path.windows(2).enumerate() {
        let step = w[0].distance(w[1]);
        if step <= 0.0 {
            continue;
        }
        let normal = perp((w[1] - w[0]) / step);
        let (a, b) = (at, at + step);
        if b >= from && a <= to {
            let s0 = ((from - a) / step).clamp(0.0, 1.0);
            let s1 = ((to - a) / step).clamp(0.0, 1.0);
            if out.is_empty() {
                out.push(w[0].lerp(w[1], s0) + normal * offset);
            }
            // Inner vertices take the mean of their two segments' normals.
            let next_normal = path
                .get(i + 2)
                .map_or(normal, |&q| perp((q - w[1]).normalize_or(normal)));
            let n = if s1 < 1.0 {
                normal
            } else {
                (normal + next_normal).normalize_or(normal)
            };
            out.push(w[0].lerp(w[1], s1) + n * offset);
        }
        at = b;
        if at > to {
            break;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_offset_piece_keeps_its_length_and_side() {
        let path: Vec<Vec2> = (0..=10).map(|i| Vec2::new(-(i as f32), 0.0)).collect();
        let piece = offset_piece(&path, 2.0, 6.0, 0.5);
        assert!((trail_length(&piece) - 4.0).abs() < 1e-4);
        assert!((piece[0] - Vec2::new(-2.0, -0.5)).length() < 1e-4, "{piece:?}");
        assert!((piece[piece.len() - 1] - Vec2::new(-6.0, -0.5)).length() < 1e-4);
    }

    #[test]
    fn the_outline_tapers_to_a_point() {
        let line = SpeedLine {
            bone: BoneId(0),
            points: vec![Vec2::ZERO, Vec2::new(-5.0, 0.0), Vec2::new(-10.0, 0.0)],
            width: 2.0,
            opacity: 1.0,
        };
        let o = line.outline();
        assert_eq!(o.len(), 6);
        assert!((o[0].y.abs() - 1.0).abs() < 1e-5 && (o[1].y.abs() - 0.5).abs() < 1e-5);
        assert!(o[2].y.abs() < 1e-5 && o[3].y.abs() < 1e-5);
        assert!((line.length() - 10.0).abs() < 1e-5);
    }
}
