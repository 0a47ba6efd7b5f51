//! Figure 8: the signed interpolation curve `raw` against the motion direction `theta`, the
//! standard curve (no child) dashed and the curve skewed by a child joint solid, for a joint
//! that favours concave bends (`child_bias +1`) and one that favours convex (`-1`).
//!
//! The numbers come from [`crate::bend::interpolate`] and [`crate::bend::child_skew`], the
//! same functions the solve uses; this module only samples them, and the plot module
//! ([`plot_curves`](super::plot_curves)) draws them.

use glam::Vec2;

use super::error::FigureError;
use crate::bend::{self, Curve};

/// What the Figure 8 plot shows and how large it is.
#[derive(Clone, Debug, PartialEq)]
pub struct CurvePlot {
    /// Width in pixels. Default 1200.
    pub width: u32,
    /// Height in pixels. Default 900.
    pub height: u32,
    /// The child joint's threshold `alpha`, degrees. Default 60.
    pub alpha_deg: f32,
    /// The angle `phi` the limb turns at the child joint, degrees. Default 40, so that the skew
    /// `alpha - phi` is 20 degrees: the convex lobe clearly narrower and lower, still visible.
    pub phi_deg: f32,
    /// The magnitude curves drawn, each in its own colour. Default the paper's alone.
    pub curves: Vec<Curve>,
    /// Samples over 0..360 degrees (both ends included). Default 1441 (every quarter degree).
    pub samples: usize,
}

impl Default for CurvePlot {
    fn default() -> Self {
        CurvePlot {
            width: 1200,
            height: 900,
            alpha_deg: 60.0,
            phi_deg: 40.0,
            curves: vec![Curve::Paper],
            samples: 1441,
        }
    }
}

/// The smallest plot that leaves room for its labels.
pub const MIN_PLOT_SIZE: (u32, u32) = (400, 300);
/// The largest side, against runaway memory (the plot is drawn at twice this internally).
pub const MAX_PLOT_SIDE: u32 = 8192;

impl CurvePlot {
    /// Every curve variant, as `--all-curves` draws them.
    #[must_use]
    pub fn all_curves() -> Vec<Curve> {
        vec![Curve::Paper, Curve::Sin2, Curve::Smoothstep]
    }

    /// The skew of the curve, radians, for `child_bias` (+1 or -1), through the solve's own
    /// [`bend::child_skew`] on a bone along +x whose child turns by `phi`.
    #[must_use]
    pub fn skew(&self, child_bias: f32) -> f32 {
        let phi = self.phi_deg.to_radians();
        let j2 = Vec2::ZERO;
        let j3 = Vec2::from_angle(phi);
        bend::child_skew(Vec2::X, j2, j3, self.alpha_deg.to_radians(), child_bias).1
    }

    /// Checks sizes and angles.
    pub fn check(&self) -> Result<(), FigureError> {
        let (min_w, min_h) = MIN_PLOT_SIZE;
        if self.width < min_w
            || self.height < min_h
            || self.width > MAX_PLOT_SIDE
            || self.height > MAX_PLOT_SIDE
        {
            return Err(FigureError::BadSize {
                width: self.width,
                height: self.height,
                reason: "the curve plot must be from 400x300 to 8192x8192 pixels",
            });
        }
        for a in [self.alpha_deg, self.phi_deg] {
            if !(a.is_finite() && (0.0..=180.0).contains(&a)) {
                return Err(FigureError::BadAngle(a));
            }
        }
        if self.curves.is_empty() {
            return Err(FigureError::Empty("no curves to plot"));
        }
        if self.samples < 2 {
            return Err(FigureError::Empty("a curve needs at least 2 samples"));
        }
        Ok(())
    }

    /// The curves to draw: for each curve, the standard one and the skewed ones.
    #[must_use]
    pub fn series(&self) -> Vec<CurveSeries> {
        let mut out = Vec::new();
        for &curve in &self.curves {
            for child_bias in [1.0, -1.0] {
                let skew = self.skew(child_bias);
                out.push(CurveSeries {
                    curve,
                    child_bias,
                    skew,
                    standard: sample(curve, 0.0, self.samples),
                    with_child: sample(curve, skew, self.samples),
                });
            }
        }
        out
    }
}

/// One curve sampled for one child bias.
#[derive(Clone, Debug, PartialEq)]
pub struct CurveSeries {
    /// The magnitude curve.
    pub curve: Curve,
    /// +1 (favours concave) or -1 (favours convex).
    pub child_bias: f32,
    /// The skew `max(0, alpha - phi) * child_bias`, radians.
    pub skew: f32,
    /// `(theta in degrees, raw)` with no child influence.
    pub standard: Vec<(f64, f64)>,
    /// `(theta in degrees, raw)` with the child's skew.
    pub with_child: Vec<(f64, f64)>,
}

/// `raw` over `theta` in 0..=360 degrees at `samples` evenly spaced points.
#[must_use]
pub fn sample(curve: Curve, skew: f32, samples: usize) -> Vec<(f64, f64)> {
    let n = samples.max(2);
    (0..n)
        .map(|i| {
            let deg = 360.0 * i as f64 / (n - 1) as f64;
            let (_, raw) = bend::interpolate((deg as f32).to_radians(), skew, curve);
            (deg, f64::from(raw))
        })
        .collect()
}

/// The area under `|raw|` where `raw` has the given sign, in degree units (trapezoids).
#[must_use]
pub fn lobe_area(points: &[(f64, f64)], positive: bool) -> f64 {
    points
        .windows(2)
        .map(|w| {
            let pick = |v: f64| if (v > 0.0) == positive { v.abs() } else { 0.0 };
            (w[1].0 - w[0].0) * (pick(w[0].1) + pick(w[1].1)) / 2.0
        })
        .sum()
}

/// The name of a curve as the command line spells it.
#[must_use]
pub fn curve_name(curve: Curve) -> &'static str {
    match curve {
        Curve::Paper => "paper",
        Curve::Sin2 => "sin2",
        Curve::Smoothstep => "smoothstep",
        Curve::Table(_) => "table",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn skew_comes_from_alpha_and_phi_with_the_bias_sign() {
        let plot = CurvePlot::default();
        assert!((plot.skew(1.0).to_degrees() - 20.0).abs() < 1e-3);
        assert!((plot.skew(-1.0).to_degrees() + 20.0).abs() < 1e-3);
        let bent = CurvePlot {
            phi_deg: 70.0,
            ..CurvePlot::default()
        };
        assert_eq!(bent.skew(1.0), 0.0);
    }

    #[test]
    fn the_standard_curve_has_two_lobes_per_half_turn() {
        let pts = sample(Curve::Paper, 0.0, 1441);
        // Zeros at the quadrant marks, peaks of +1 at 45 and 225, -1 at 135 and 315.
        let at = |deg: f64| pts.iter().find(|p| (p.0 - deg).abs() < 1e-9).unwrap().1;
        for z in [0.0, 90.0, 180.0, 270.0, 360.0] {
            assert!(at(z).abs() < 1e-5, "{z}: {}", at(z));
        }
        for (deg, want) in [(45.0, 1.0), (135.0, -1.0), (225.0, 1.0), (315.0, -1.0)] {
            assert!((at(deg) - want).abs() < 1e-5, "{deg}");
        }
        let (convex, concave) = (lobe_area(&pts, true), lobe_area(&pts, false));
        assert!((convex - concave).abs() < 0.5, "{convex} {concave}");
    }

    #[test]
    fn child_influence_widens_one_lobe_and_shrinks_the_other() {
        let plot = CurvePlot::default();
        for s in plot.series() {
            let std_convex = lobe_area(&s.standard, true);
            let convex = lobe_area(&s.with_child, true);
            let concave = lobe_area(&s.with_child, false);
            if s.child_bias > 0.0 {
                assert!(
                    concave > std_convex * 1.2 && convex < std_convex * 0.8,
                    "{convex} {concave}"
                );
            } else {
                assert!(
                    convex > std_convex * 1.2 && concave < std_convex * 0.8,
                    "{convex} {concave}"
                );
            }
        }
    }

    #[test]
    fn bad_plots_are_refused() {
        let small = CurvePlot {
            width: 100,
            ..CurvePlot::default()
        };
        assert!(matches!(small.check(), Err(FigureError::BadSize { .. })));
        let nan = CurvePlot {
            alpha_deg: f32::NAN,
            ..CurvePlot::default()
        };
        assert!(matches!(nan.check(), Err(FigureError::BadAngle(_))));
        let none = CurvePlot {
            curves: vec![],
            ..CurvePlot::default()
        };
        assert!(matches!(none.check(), Err(FigureError::Empty(_))));
    }
}
