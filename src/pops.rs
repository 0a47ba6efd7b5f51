//! Pops: the frame pairs where a drawn bend snaps, the figure the smoothing is judged by.
//!
//! A pop is a step between two neighbouring frames where the drawn bend either changes sign
//! with both sides at least [`POP_FLIP`] (10 degrees: a C-curve becomes a bow the other way in
//! one frame), or changes by more than [`POP_JUMP_PER_SECOND`] times the step's length (30
//! degrees per 1/24 s: 30 degrees a frame at 24 fps, 12 at 60 Hz). A looping clip also counts
//! its wrap from the last frame to the first.
//!
//! A sign flip, the weaker figure, is a step whose two bends have opposite signs and are both
//! at least [`SIGN_NOISE`] (half a degree): a bend that wanders around zero by rounding (a
//! mirrored rig, a limb held still) does not flip.
//!
//! Depends on nothing: it reads series of bends in radians.

/// The smallest bend on both sides of a sign change that makes it a pop: 10 degrees.
pub const POP_FLIP: f32 = 10.0 * std::f32::consts::PI / 180.0;

/// The largest change of a bend per second that is not a pop: 30 degrees per 1/24 s.
pub const POP_JUMP_PER_SECOND: f32 = 30.0 * 24.0 * std::f32::consts::PI / 180.0;

/// Bends smaller than this (half a degree) have no sign for [`is_sign_flip`].
pub const SIGN_NOISE: f32 = 0.5 * std::f32::consts::PI / 180.0;

/// Whether two neighbouring bends have opposite signs, both at least [`SIGN_NOISE`].
#[must_use]
pub fn is_sign_flip(bend: f32, next: f32) -> bool {
    bend * next < 0.0 && bend.abs() >= SIGN_NOISE && next.abs() >= SIGN_NOISE
}

/// Whether the step from `bend` to `next`, `dt` seconds later, is a pop (see the module).
#[must_use]
pub fn is_pop(bend: f32, next: f32, dt: f32) -> bool {
    let flips = bend * next < 0.0 && bend.abs() >= POP_FLIP && next.abs() >= POP_FLIP;
    flips || (next - bend).abs() > POP_JUMP_PER_SECOND * dt
}

/// The steps of a clip's series: `(bend, next)` for each frame and the next, and on a looping
/// clip of two frames or more the wrap from the last to the first.
pub fn steps(series: &[f32], looping: bool) -> impl Iterator<Item = (f32, f32)> + '_ {
    let wrap = (looping && series.len() > 1).then(|| (series[series.len() - 1], series[0]));
    series.windows(2).map(|w| (w[0], w[1])).chain(wrap)
}

/// The pops of one bone's drawn bends over a clip sampled at `fps`.
#[must_use]
pub fn count_pops(series: &[f32], looping: bool, fps: f32) -> usize {
    let dt = 1.0 / fps;
    steps(series, looping).filter(|&(a, b)| is_pop(a, b, dt)).count()
}

/// The sign flips of one bone's drawn bends over a clip (see [`is_sign_flip`]).
#[must_use]
pub fn count_sign_flips(series: &[f32], looping: bool) -> usize {
    steps(series, looping)
        .filter(|&(a, b)| is_sign_flip(a, b))
        .count()
}

/// Pops counted tick by tick, as a game sees them: each tick brings a bend and its own `dt`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PopCounter {
    last: Option<f32>,
    /// Pops so far.
    pub pops: usize,
    /// Largest change per second between two ticks so far (radians per second).
    pub fastest: f32,
}

impl PopCounter {
    /// Takes the bend of a tick `dt` seconds after the last (the first tick only starts).
    pub fn push(&mut self, bend: f32, dt: f32) {
        if let Some(last) = self.last {
            self.pops += usize::from(is_pop(last, bend, dt));
            if dt > 0.0 {
                self.fastest = self.fastest.max((bend - last).abs() / dt);
            }
        }
        self.last = Some(bend);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const DEG: f32 = std::f32::consts::PI / 180.0;

    #[test]
    fn a_flip_between_visible_bends_pops_and_one_through_a_small_bend_does_not() {
        assert!(is_pop(12.0 * DEG, -11.0 * DEG, 1.0 / 24.0));
        assert!(!is_pop(12.0 * DEG, -9.0 * DEG, 1.0 / 24.0));
        // Through a frame near zero, in two steps of 14 degrees: no pop.
        assert_eq!(count_pops(&[12.0 * DEG, -2.0 * DEG, -12.0 * DEG], false, 24.0), 0);
    }

    #[test]
    fn the_jump_limit_scales_with_the_frame_rate() {
        let (a, b) = (0.0, 20.0 * DEG);
        assert!(!is_pop(a, b, 1.0 / 24.0));
        // 20 degrees in 1/60 s is 50 degrees per 1/24 s.
        assert!(is_pop(a, b, 1.0 / 60.0));
        assert_eq!(count_pops(&[0.0, 20.0 * DEG, 40.0 * DEG], false, 60.0), 2);
        assert_eq!(count_pops(&[0.0, 20.0 * DEG, 40.0 * DEG], false, 24.0), 0);
    }

    #[test]
    fn a_loop_counts_its_wrap() {
        let s = [0.0, 10.0 * DEG, 20.0 * DEG, 40.0 * DEG];
        assert_eq!(count_pops(&s, false, 24.0), 0);
        assert_eq!(count_pops(&s, true, 24.0), 1);
        // One frame has no step, even looping.
        assert_eq!(count_pops(&[1.0], true, 24.0), 0);
    }

    #[test]
    fn noise_around_zero_does_not_flip() {
        let mirrored = [1e-7, -1e-7, 3.0 * DEG, -0.2 * DEG, 2.0 * DEG];
        assert_eq!(count_sign_flips(&mirrored, false), 0);
        assert_eq!(count_sign_flips(&[DEG, -DEG, DEG], true), 2);
    }

    #[test]
    fn the_counter_is_the_clip_count_on_even_ticks() {
        let s = [0.0, 25.0 * DEG, -15.0 * DEG, -10.0 * DEG, 30.0 * DEG];
        let mut c = PopCounter::default();
        for &b in &s {
            c.push(b, 1.0 / 24.0);
        }
        assert_eq!(c.pops, count_pops(&s, false, 24.0));
        assert_eq!(c.pops, 2);
        assert!((c.fastest - 40.0 * DEG * 24.0).abs() < 1e-3);
    }
}
