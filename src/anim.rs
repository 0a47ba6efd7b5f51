//! Sampling a clip's timelines and forward kinematics: the world position of every joint at
//! any frame, fractional or beyond the clip (a looping clip's later cycles keep travelling).

use glam::Vec2;

use crate::rig2d::{BoneId, Clip, ClipId, Interpolation, Key, Rig};

/// A bone in world space on one frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BonePose {
    /// The bone's start joint (`j1` of the bend math).
    pub start: Vec2,
    /// The bone's end joint (`j2`).
    pub end: Vec2,
    /// World rotation of the bone's axis, radians.
    pub angle: f32,
    /// Factor on the setup length from the stretch timeline.
    pub stretch: f32,
}

impl BonePose {
    /// The current length.
    #[must_use]
    pub fn length(&self) -> f32 {
        (self.end - self.start).length()
    }

    /// The unit axis from start to end.
    #[must_use]
    pub fn axis(&self) -> Vec2 {
        Vec2::from_angle(self.angle)
    }

    /// Maps a bone-local point (x along the bone, y across, in setup units) to world space,
    /// rigidly, with the stretch applied along the bone.
    #[must_use]
    pub fn to_world(&self, local: Vec2) -> Vec2 {
        self.start + self.axis().rotate(Vec2::new(local.x * self.stretch, local.y))
    }
}

/// Every bone in world space on one frame, indexed like [`Rig::bones`].
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Pose {
    /// One entry per bone.
    pub bones: Vec<BonePose>,
}

impl Pose {
    /// One bone.
    #[must_use]
    pub fn bone(&self, id: BoneId) -> &BonePose {
        &self.bones[id.index()]
    }
}

/// Values a timeline can interpolate.
pub trait Lerp: Copy {
    /// `a + (b - a) * t`.
    fn lerp(a: Self, b: Self, t: f32) -> Self;
}

impl Lerp for f32 {
    fn lerp(a: f32, b: f32, t: f32) -> f32 {
        a + (b - a) * t
    }
}

impl Lerp for Vec2 {
    fn lerp(a: Vec2, b: Vec2, t: f32) -> Vec2 {
        a + (b - a) * t
    }
}

/// The cubic Bezier `(0,0) (x1,y1) (x2,y2) (1,1)` as a function y(x), as Spine's curves.
#[must_use]
pub fn bezier_ease(c: [f32; 4], x: f32) -> f32 {
    let [x1, y1, x2, y2] = c;
    let bez = |p1: f32, p2: f32, s: f32| {
        let m = 1.0 - s;
        3.0 * m * m * s * p1 + 3.0 * m * s * s * p2 + s * s * s
    };
    // x(s) is monotonic for x1, x2 in [0, 1]: bisection always converges.
    let (mut lo, mut hi) = (0.0f32, 1.0f32);
    for _ in 0..32 {
        let mid = 0.5 * (lo + hi);
        if bez(x1, x2, mid) < x {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    bez(y1, y2, 0.5 * (lo + hi))
}

fn between<T: Lerp>(a: &Key<T>, b_value: T, span: f32, t: f32) -> T {
    let x = if span > 0.0 {
        (t / span).clamp(0.0, 1.0)
    } else {
        0.0
    };
    match a.interpolation {
        Interpolation::Linear => T::lerp(a.value, b_value, x),
        Interpolation::Stepped => a.value,
        Interpolation::Bezier(c) => T::lerp(a.value, b_value, bezier_ease(c, x)),
    }
}

/// A timeline's value at `frame` within one cycle (`0 <= frame <= frames`).
///
/// Before the first key and after the last, a clip that does not loop holds the end values;
/// a looping clip goes on from the last key to the first key of the next cycle.
#[must_use]
pub fn evaluate<T: Lerp>(keys: &[Key<T>], frame: f32, frames: f32, looping: bool) -> Option<T> {
    let first = keys.first()?;
    let last = keys.last()?;
    if frame < first.frame {
        if looping {
            // From the previous cycle's last key.
            let span = first.frame + frames - last.frame;
            return Some(between(last, first.value, span, frame + frames - last.frame));
        }
        return Some(first.value);
    }
    if frame >= last.frame {
        if looping && last.frame < frames {
            let span = first.frame + frames - last.frame;
            return Some(between(last, first.value, span, frame - last.frame));
        }
        return Some(last.value);
    }
    // The last key with key.frame <= frame; keys are in increasing order. A NaN frame fails
    // both tests above and lands here with no such key: it takes the first key's value.
    let i = keys.partition_point(|k| k.frame <= frame);
    let (Some(a), Some(b)) = (i.checked_sub(1).and_then(|i| keys.get(i)), keys.get(i)) else {
        return Some(first.value);
    };
    Some(between(a, b.value, b.frame - a.frame, frame - a.frame))
}

/// Splits a frame into the cycle it is in and its place in that cycle.
fn cycle_of(clip: &Clip, frame: f32) -> (f32, f32) {
    let n = clip.frames() as f32;
    if !frame.is_finite() {
        // No place in time: the clip's start, never a NaN pose.
        return (0.0, 0.0);
    }
    if clip.looping() && n > 0.0 {
        let cycle = (frame / n).floor();
        (cycle, frame - cycle * n)
    } else {
        (0.0, frame.clamp(0.0, n))
    }
}

/// Samples the pose of `clip` at `frame` into `out`, reusing its storage.
///
/// A looping clip's frame `frames` is the next cycle's frame 0; its translations carry on from
/// cycle to cycle (by their change over one cycle), so a keyed walk keeps travelling. A clip
/// that does not loop holds its ends. `clip: None` gives the setup pose.
pub fn sample_into(rig: &Rig, clip: Option<ClipId>, frame: f32, out: &mut Pose) {
    out.bones.clear();
    let clip = clip.map(|c| rig.clip(c));
    let (cycle, local) = clip.map_or((0.0, 0.0), |c| cycle_of(c, frame));
    // The clip's animated bones, in bone order, walked beside the bones.
    let mut animated = clip.map_or(&[][..], |c| c.animated()).iter().peekable();
    for (i, bone) in rig.bones().iter().enumerate() {
        let (mut rotation, mut offset, mut stretch) = (bone.rotation(), bone.offset(), 1.0);
        let timelines = animated.next_if(|(b, _)| b.index() == i).map(|(_, t)| t);
        if let (Some(c), Some(t)) = (clip, timelines) {
            let (n, lp) = (c.frames() as f32, c.looping());
            if let Some(r) = evaluate(&t.rotate, local, n, lp) {
                rotation += r;
            }
            if let Some(d) = evaluate(&t.translate, local, n, lp) {
                offset += d;
                if cycle != 0.0 {
                    let per_cycle = evaluate(&t.translate, n, n, lp).unwrap_or(d)
                        - evaluate(&t.translate, 0.0, n, lp).unwrap_or(d);
                    offset += per_cycle * cycle;
                }
            }
            if let Some(s) = evaluate(&t.stretch, local, n, lp) {
                stretch = s;
            }
        }
        let (start, angle) = match bone.parent() {
            None => (offset, rotation),
            Some(p) => {
                let parent = out.bones[p.index()];
                (parent.to_world(offset), parent.angle + rotation)
            }
        };
        let end = start + Vec2::from_angle(angle) * (bone.length() * stretch);
        out.bones.push(BonePose {
            start,
            end,
            angle,
            stretch,
        });
    }
}

/// The pose of `clip` at `frame`; see [`sample_into`].
#[must_use]
pub fn sample(rig: &Rig, clip: Option<ClipId>, frame: f32) -> Pose {
    let mut pose = Pose {
        bones: Vec::with_capacity(rig.bones().len()),
    };
    sample_into(rig, clip, frame, &mut pose);
    pose
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key(frame: f32, value: f32) -> Key<f32> {
        Key {
            frame,
            value,
            interpolation: Interpolation::Linear,
        }
    }

    #[test]
    fn linear_keys_interpolate_and_hold() {
        let k = [key(2.0, 10.0), key(6.0, 30.0)];
        assert_eq!(evaluate(&k, 0.0, 8.0, false), Some(10.0));
        assert_eq!(evaluate(&k, 4.0, 8.0, false), Some(20.0));
        assert_eq!(evaluate(&k, 8.0, 8.0, false), Some(30.0));
    }

    #[test]
    fn looping_keys_wrap_to_the_first() {
        let k = [key(0.0, 0.0), key(4.0, 40.0)];
        assert_eq!(evaluate(&k, 6.0, 8.0, true), Some(20.0));
        assert_eq!(evaluate(&k, 8.0, 8.0, true), Some(0.0));
    }

    #[test]
    fn stepped_holds_until_the_next_key() {
        let k = [
            Key {
                frame: 0.0,
                value: 1.0,
                interpolation: Interpolation::Stepped,
            },
            key(4.0, 5.0),
        ];
        assert_eq!(evaluate(&k, 3.9, 8.0, false), Some(1.0));
        assert_eq!(evaluate(&k, 4.0, 8.0, false), Some(5.0));
    }

    #[test]
    fn bezier_ease_is_monotonic_and_fixed_at_the_ends() {
        let c = [0.25, 0.0, 0.75, 1.0];
        assert!(bezier_ease(c, 0.0).abs() < 1e-5);
        assert!((bezier_ease(c, 1.0) - 1.0).abs() < 1e-5);
        assert!((bezier_ease(c, 0.5) - 0.5).abs() < 1e-4);
        assert!(bezier_ease(c, 0.2) < 0.2, "an ease-in starts slow");
        let mut last = 0.0;
        for i in 0..=20 {
            let y = bezier_ease(c, i as f32 / 20.0);
            assert!(y >= last - 1e-6);
            last = y;
        }
    }
}
