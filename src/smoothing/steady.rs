//! The steady smoothing's math: the pieces that keep a drawn bend from popping (see
//! [`crate::pops`]) while keeping its size, each in a whole-clip form (it may look ahead) and a
//! causal form (tick by tick, as a game runs it).
//!
//! The paper's bends pop for three reasons, and each piece answers one:
//! - the end joint's motion is measured from one frame to the next, so its direction jitters
//!   from frame to frame, and near a zero of the curve the sign with it: the motion is filtered
//!   before the curve ([`smooth_step`], [`MotionFollower`]);
//! - a straight knee leaving its limit swaps the pair's one arc for two arcs of other signs in
//!   one frame: the pair's arc fades in over a band of angles below the limit
//!   ([`pair_weight`]) and over a few frames in time ([`spread_weights`], [`follow_weight`]);
//! - a limb whose direction of motion turns fast (a wrist at the end of its swing) sweeps the
//!   curve's lobes faster than the frames sample them: a guard limits how fast a bend may change
//!   and makes a change of sign pass through a small bend ([`guard_step`], [`guard_clip`]).
//!
//! Depends on [`crate::pops`] alone.

use glam::Vec2;

use crate::pops::{POP_FLIP, POP_JUMP_PER_SECOND};

/// The fastest the guard lets a bend change: 90% of a pop's ([`POP_JUMP_PER_SECOND`]), 27
/// degrees a frame at 24 fps, so rounding can never make a pop of it.
pub const GUARD_RATE: f32 = 0.9 * POP_JUMP_PER_SECOND;

/// A bend that changes sign from beyond this (9 degrees, under [`POP_FLIP`]) first lands
/// within it: the limb passes through nearly straight instead of snapping to the other side.
pub const GUARD_ZERO: f32 = 0.9 * POP_FLIP;

/// The settings of the steady smoothing. `Default` is what the word `steady` gives.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Steady {
    /// The whole-clip motion filter: a Gaussian window over the end joint's frame-to-frame
    /// motion, its standard deviation in frames. Default 2.
    pub sigma: f32,
}

impl Default for Steady {
    fn default() -> Steady {
        Steady { sigma: 2.0 }
    }
}

impl Steady {
    /// How far below a hinge's limit its pair's one arc starts to fade in: 20 degrees.
    pub const BAND: f32 = 20.0 * std::f32::consts::PI / 180.0;

    /// Seconds over which the pair's arc fades in or out at the least: 3 frames at 24 fps.
    pub const BLEND_SECONDS: f32 = 3.0 / 24.0;

    /// The causal motion filter's time constant in seconds, at a clip's `fps`: one frame, so
    /// that the filtered motion lags the joint by about one frame.
    #[must_use]
    pub fn lag_seconds(&self, fps: f32) -> f32 {
        1.0 / fps
    }
}

// The motion.

/// The Gaussian weight of a step `d` frames from the centre, for a window of `sigma` frames.
fn gaussian(d: f32, sigma: f32) -> f32 {
    if d == 0.0 {
        1.0
    } else {
        (-(d * d) / (2.0 * sigma * sigma)).exp()
    }
}

/// The end joint's motion over frame `t`, smoothed: a Gaussian window of `sigma` frames over
/// the frame-to-frame steps `step(i)` (`j2[i + 1] - j2[i]`, or `None` where the clip has no
/// such step), centred on frame `t`'s own step, the one the paper's forward difference reads.
/// `None` where no step within the window exists (a clip of one frame).
///
/// A sigma of 0 (or NaN) is no window: the step itself, or the step before it on a clip's
/// last frame, as the paper's frame rule reads them.
pub fn smooth_step(step: impl Fn(i64) -> Option<Vec2>, t: i64, sigma: f32) -> Option<Vec2> {
    if sigma.is_nan() || sigma <= 0.0 {
        return step(t).or_else(|| step(t - 1));
    }
    let radius = (3.0 * sigma).ceil() as i64;
    let (mut sum, mut weight) = (Vec2::ZERO, 0.0);
    for d in -radius..=radius {
        if let Some(s) = step(t + d) {
            let w = gaussian(d as f32, sigma);
            sum += w * s;
            weight += w;
        }
    }
    (weight > 0.0).then(|| sum / weight)
}

/// The causal motion filter of one end joint: an exponential follower of its velocity.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MotionFollower {
    velocity: Option<Vec2>,
}

impl MotionFollower {
    /// Forgets the past (a cut): the next step measured is taken as it is.
    pub fn reset(&mut self) {
        self.velocity = None;
    }

    /// Takes the step the joint made over the last `dt` seconds and returns the filtered
    /// velocity (rig units per second), following with a time constant of `lag` seconds. The
    /// first step after a reset is taken as it is, so that the filter does not start from rest.
    pub fn follow(&mut self, step: Vec2, dt: f32, lag: f32) -> Vec2 {
        let measured = step / dt;
        let v = match self.velocity {
            None => measured,
            Some(v) if lag > 0.0 => v + (1.0 - (-dt / lag).exp()) * (measured - v),
            Some(_) => measured,
        };
        self.velocity = Some(v);
        v
    }
}

// The hinge.

/// How far a hinge's pair arc is faded in at `interior` (radians, `pi` straight): 0 up to
/// [`Steady::BAND`] below the hinge's limit (less its `tolerance`), 1 at and past it, a
/// smoothstep between. At 1 the pair is drawn on its one arc, as the paper draws a
/// hyperextended pair.
#[must_use]
pub fn pair_weight(interior: f32, limit: f32, tolerance: f32) -> f32 {
    let x = ((interior - (limit - tolerance - Steady::BAND)) / Steady::BAND).clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

/// Spreads a hinge's pair weights over time, looking ahead, into `out`: each frame takes the
/// largest of its neighbours' weights less `1/reach` for each frame away, so the pair's arc
/// fades in `reach` frames before the limit, out `reach` frames after it, and is whole where
/// the pose is at the limit. A looping clip wraps.
///
/// # Panics
/// If `out` and `weights` differ in length.
pub fn spread_weights(weights: &[f32], looping: bool, reach: f32, out: &mut [f32]) {
    assert_eq!(weights.len(), out.len(), "spread_weights: lengths differ");
    let n = weights.len() as i64;
    let radius = if reach > 0.0 {
        (reach.ceil() as i64).min(n)
    } else {
        0
    };
    for (t, slot) in out.iter_mut().enumerate() {
        let mut most = 0.0f32;
        for d in -radius..=radius {
            let i = t as i64 + d;
            let i = if looping {
                i.rem_euclid(n)
            } else if (0..n).contains(&i) {
                i
            } else {
                continue;
            };
            let fall = if d == 0 { 1.0 } else { 1.0 - d.abs() as f32 / reach };
            most = most.max(weights[i as usize] * fall.max(0.0));
        }
        *slot = most;
    }
}

/// The causal form of [`spread_weights`]: the weight moves toward `target` by at most `dt`
/// over [`Steady::BLEND_SECONDS`] a tick, both ways.
#[must_use]
pub fn follow_weight(previous: f32, target: f32, dt: f32) -> f32 {
    let step = dt.max(0.0) / Steady::BLEND_SECONDS;
    target.clamp(previous - step, previous + step)
}

// The guard.

/// One step of the guard: the bend `dt` seconds after `previous`, as near `target` as it may
/// be. It moves at most [`GUARD_RATE`] a second, and one that changes sign from beyond
/// [`GUARD_ZERO`] stops within it for this step. A NaN target holds the previous bend.
#[must_use]
pub fn guard_step(previous: f32, target: f32, dt: f32) -> f32 {
    if target.is_nan() {
        return previous;
    }
    let limit = GUARD_RATE * dt.max(0.0);
    let y = target.clamp(previous - limit, previous + limit);
    if previous.abs() > GUARD_ZERO && previous * y < 0.0 && y.abs() > GUARD_ZERO {
        GUARD_ZERO.copysign(y)
    } else {
        y
    }
}

/// Cycles a looping clip's guard runs at most to settle into a loop of its own.
const LOOP_PASSES: usize = 8;

/// The guard over a clip in one direction of time: forward, or (`reverse`) from the last frame
/// back. A looping clip runs round the cycle until its output repeats, so that its wrap from
/// the last frame to the first obeys the guard too.
fn guard_pass(bends: &[f32], looping: bool, dt: f32, reverse: bool, out: &mut [f32]) {
    let n = bends.len();
    let at = |i: usize| if reverse { n - 1 - i } else { i };
    let mut previous = bends[at(0)];
    for pass in 0..if looping { LOOP_PASSES } else { 1 } {
        let mut settled = pass > 0;
        for i in 0..n {
            let y = guard_step(previous, bends[at(i)], dt);
            settled &= y == out[at(i)];
            out[at(i)] = y;
            previous = y;
        }
        if settled {
            break;
        }
    }
}

/// The guard over one bone's bends of a whole clip at `fps`, into `out`, without lag: the
/// guard run forward and backward in time, the two averaged (which keeps to the rate, being a
/// mean of two series that do), then run forward once more so that every change of sign
/// passes through [`GUARD_ZERO`]. A looping clip wraps.
///
/// # Panics
/// If `out` and `bends` differ in length.
pub fn guard_clip(bends: &[f32], looping: bool, fps: f32, out: &mut [f32]) {
    assert_eq!(bends.len(), out.len(), "guard_clip: lengths differ");
    if bends.is_empty() {
        return;
    }
    let dt = 1.0 / fps;
    let mut forward = vec![0.0; bends.len()];
    guard_pass(bends, looping, dt, false, &mut forward);
    guard_pass(bends, looping, dt, true, out);
    for (o, f) in out.iter_mut().zip(&forward) {
        *o = 0.5 * (*o + f);
    }
    forward.copy_from_slice(out);
    guard_pass(&forward, looping, dt, false, out);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pops::count_pops;

    const DEG: f32 = std::f32::consts::PI / 180.0;

    #[test]
    fn the_guard_passes_through_small_bends_and_keeps_to_its_rate() {
        // A C-curve that becomes a bow the other way in one frame.
        let dt = 1.0 / 24.0;
        let y = guard_step(12.0 * DEG, -40.0 * DEG, dt);
        assert!((y + GUARD_ZERO).abs() < 1e-6, "{}", y.to_degrees());
        // From further out the rate stops it short of zero.
        let y = guard_step(40.0 * DEG, -40.0 * DEG, dt);
        assert!((y - 13.0 * DEG).abs() < 1e-5, "{}", y.to_degrees());
        let y = guard_step(0.0, 60.0 * DEG, dt);
        assert!((y - 27.0 * DEG).abs() < 1e-5, "{}", y.to_degrees());
        // Within the limits the target is met.
        assert_eq!(guard_step(10.0 * DEG, 20.0 * DEG, dt), 20.0 * DEG);
        assert_eq!(guard_step(5.0 * DEG, -5.0 * DEG, dt), -5.0 * DEG);
        assert_eq!(guard_step(0.3, f32::NAN, dt), 0.3);
    }

    #[test]
    fn a_guarded_clip_does_not_pop_and_keeps_a_held_bend() {
        let bends: Vec<f32> = [&[0.0; 2][..], &[70.0; 8], &[-60.0; 8], &[5.0; 2]]
            .concat()
            .iter()
            .map(|d| d * DEG)
            .collect();
        assert!(count_pops(&bends, true, 24.0) > 0);
        let mut out = vec![0.0; bends.len()];
        for looping in [false, true] {
            guard_clip(&bends, looping, 24.0, &mut out);
            assert_eq!(count_pops(&out, looping, 24.0), 0, "{looping}: {out:?}");
            // The held bends are reached: it limits the change, not the bend.
            let (most, least) = out
                .iter()
                .fold((0.0f32, 0.0f32), |(m, l), &b| (m.max(b), l.min(b)));
            assert!(most > 69.0 * DEG && least < -59.0 * DEG, "{out:?}");
        }
    }

    #[test]
    fn the_clip_guard_has_no_lag() {
        // A symmetric bump stays symmetric about its middle.
        let bends: Vec<f32> = [0.0, 0.0, 0.0, 80.0, 0.0, 0.0, 0.0]
            .iter()
            .map(|d| d * DEG)
            .collect();
        let mut out = vec![0.0; 7];
        guard_clip(&bends, false, 24.0, &mut out);
        for i in 0..3 {
            assert!((out[i] - out[6 - i]).abs() < 1e-6, "{out:?}");
        }
        assert!(out[3] > out[2]);
    }

    #[test]
    fn weights_fade_over_the_band_and_spread_over_time() {
        let limit = 178.0 * DEG;
        let tol = 1.0 * DEG;
        assert_eq!(pair_weight(limit - tol, limit, tol), 1.0);
        assert_eq!(pair_weight(150.0 * DEG, limit, tol), 0.0);
        let mid = pair_weight(limit - tol - Steady::BAND / 2.0, limit, tol);
        assert!((mid - 0.5).abs() < 1e-4);
        let mut out = [0.0; 7];
        spread_weights(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0], false, 3.0, &mut out);
        let want = [0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0, 2.0 / 3.0, 1.0 / 3.0, 0.0];
        for (o, w) in out.iter().zip(want) {
            assert!((o - w).abs() < 1e-6, "{out:?}");
        }
        assert_eq!(follow_weight(0.0, 1.0, Steady::BLEND_SECONDS / 2.0), 0.5);
    }

    #[test]
    fn the_motion_window_is_centred_on_the_papers_step() {
        // Steps 1, 2, 3 at frames 0, 1, 2: the window about frame 1 has their mean, 2.
        let step = |i: i64| (0..3).contains(&i).then(|| Vec2::new((i + 1) as f32, 0.0));
        let v = smooth_step(step, 1, 1.0).unwrap();
        assert!((v.x - 2.0).abs() < 1e-6);
        // No window: the step itself, and the one before it past the clip's last step.
        assert_eq!(smooth_step(step, 1, 0.0), Some(Vec2::new(2.0, 0.0)));
        assert_eq!(smooth_step(step, 3, 0.0), Some(Vec2::new(3.0, 0.0)));
        assert_eq!(smooth_step(|_| None, 0, 1.5), None);
        let mut f = MotionFollower::default();
        assert_eq!(f.follow(Vec2::X, 0.5, 1.0), Vec2::new(2.0, 0.0));
        let v = f.follow(Vec2::ZERO, 0.5, 1.0);
        assert!(v.x > 0.0 && v.x < 2.0);
    }
}
