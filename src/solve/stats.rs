//! How a bone's bend behaves over a cycle: the figures the summaries and the README quote.

use crate::pops::{self, is_pop, is_sign_flip};

/// How a bone's bend behaves over one cycle: what the closing notes and the README quote.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BendStats {
    /// Mean |bend|, radians.
    pub mean_abs: f32,
    /// Largest |bend|, radians.
    pub max_abs: f32,
    /// Steps whose two bends have opposite signs, both at least [`pops::SIGN_NOISE`] (wrapping
    /// on a loop): a bend wandering about zero by rounding does not flip.
    pub sign_flips: usize,
    /// Sign flips where both bends are at least [`BendStats::VISIBLE`].
    pub visible_flips: usize,
    /// Steps that pop ([`pops::is_pop`]): a flip between bends of 10 degrees or more, or a
    /// change faster than 30 degrees per 1/24 s.
    pub pops: usize,
    /// Largest `|bend[t+1] - bend[t]|`, radians (wrapping on a loop).
    pub max_jump: f32,
}

impl BendStats {
    /// The smallest bend that counts toward [`BendStats::visible_flips`]: 2 degrees.
    pub const VISIBLE: f32 = 2.0 * std::f32::consts::PI / 180.0;

    /// The statistics of one series sampled at `fps`.
    #[must_use]
    pub fn of(series: &[f32], looping: bool, fps: f32) -> BendStats {
        let n = series.len().max(1) as f32;
        let mut stats = BendStats {
            mean_abs: series.iter().map(|b| b.abs()).sum::<f32>() / n,
            max_abs: series.iter().fold(0.0, |m, b| m.max(b.abs())),
            sign_flips: 0,
            visible_flips: 0,
            pops: 0,
            max_jump: 0.0,
        };
        for (b, next) in pops::steps(series, looping) {
            if is_sign_flip(b, next) {
                stats.sign_flips += 1;
                if b.abs() >= Self::VISIBLE && next.abs() >= Self::VISIBLE {
                    stats.visible_flips += 1;
                }
            }
            stats.pops += usize::from(is_pop(b, next, 1.0 / fps));
            stats.max_jump = stats.max_jump.max((next - b).abs());
        }
        stats
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stats_count_flips_across_the_loop() {
        let s = BendStats::of(&[0.1, 0.2, -0.1, -0.2], true, 24.0);
        assert_eq!(s.sign_flips, 2);
        assert!((s.max_abs - 0.2).abs() < 1e-6);
        let s = BendStats::of(&[0.1, 0.2, -0.1, -0.2], false, 24.0);
        assert_eq!(s.sign_flips, 1);
        assert_eq!(s.visible_flips, 1);
        let s = BendStats::of(&[0.1, -0.01, 0.1], false, 24.0);
        assert_eq!((s.sign_flips, s.visible_flips), (2, 0));
        // Below half a degree a bend has no sign.
        let s = BendStats::of(&[0.1, -0.001, 0.1], false, 24.0);
        assert_eq!(s.sign_flips, 0);
    }

    #[test]
    fn stats_count_pops() {
        // 0.2 rad is 11 degrees: both changes of sign are between bends of 10 degrees or more.
        let s = BendStats::of(&[0.2, -0.2, -0.2, 0.3], false, 24.0);
        assert_eq!(s.pops, 2);
        // 0.4 rad (23 degrees) in a frame: within 30 degrees per 1/24 s, not within 12 at 60.
        assert_eq!(BendStats::of(&[0.0, 0.4], false, 24.0).pops, 0);
        assert_eq!(BendStats::of(&[0.0, 0.4], false, 60.0).pops, 1);
    }
}
