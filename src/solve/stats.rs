//! How a bone's bend behaves over a cycle: the figures the summaries and the README quote.

/// How a bone's bend behaves over one cycle: what the closing notes and the README quote.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BendStats {
    /// Mean |bend|, radians.
    pub mean_abs: f32,
    /// Largest |bend|, radians.
    pub max_abs: f32,
    /// Frames whose bend has the opposite sign of the next frame's (wrapping on a loop).
    pub sign_flips: usize,
    /// Sign flips where both bends are at least [`BendStats::VISIBLE`]: the pops an eye catches.
    pub visible_flips: usize,
    /// Largest `|bend[t+1] - bend[t]|`, radians (wrapping on a loop).
    pub max_jump: f32,
}

impl BendStats {
    /// The smallest bend that counts toward [`BendStats::visible_flips`]: 2 degrees.
    pub const VISIBLE: f32 = 2.0 * std::f32::consts::PI / 180.0;

    /// The statistics of one series.
    #[must_use]
    pub fn of(series: &[f32], looping: bool) -> BendStats {
        let n = series.len();
        let mut stats = BendStats {
            mean_abs: 0.0,
            max_abs: 0.0,
            sign_flips: 0,
            visible_flips: 0,
            max_jump: 0.0,
        };
        if n == 0 {
            return stats;
        }
        for (t, &b) in series.iter().enumerate() {
            stats.mean_abs += b.abs() / n as f32;
            stats.max_abs = stats.max_abs.max(b.abs());
            let next = if t + 1 < n {
                series[t + 1]
            } else if looping && n > 1 {
                series[0]
            } else {
                continue;
            };
            if b * next < 0.0 {
                stats.sign_flips += 1;
                if b.abs() >= Self::VISIBLE && next.abs() >= Self::VISIBLE {
                    stats.visible_flips += 1;
                }
            }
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
        let s = BendStats::of(&[0.1, 0.2, -0.1, -0.2], true);
        assert_eq!(s.sign_flips, 2);
        assert!((s.max_abs - 0.2).abs() < 1e-6);
        let s = BendStats::of(&[0.1, 0.2, -0.1, -0.2], false);
        assert_eq!(s.sign_flips, 1);
        assert_eq!(s.visible_flips, 1);
        let s = BendStats::of(&[0.1, -0.01, 0.1], false);
        assert_eq!((s.sign_flips, s.visible_flips), (2, 0));
    }
}
