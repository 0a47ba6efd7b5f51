//! The bend options a binding is given, as plain numbers and the library's words, checked and
//! turned into [`SolveOptions`] for a clip and [`RealtimeOptions`] for a bender: one set of
//! options for every caller, read by the same `FromStr` as the rig file and the command line.

use std::f32::consts::PI;

use toonbend::words::Named;
use toonbend::{BendTuning, Curve, MotionSpace, RealtimeOptions, Smoothing, SolveOptions};

use crate::error::{Error, Result};

/// Options as a foreign caller gives them: `None` (or `false`) keeps the rig's own setting.
/// Angles are radians, as everywhere in the API.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct OptionWords<'a> {
    /// Largest bend of every bone, radians, from 0 to pi; 0 draws the animation straight.
    pub b_max: Option<f32>,
    /// Full-bend speed of every bone, rig units per second, above 0.
    pub v_max: Option<f32>,
    /// A hinge blended into its hyperextended pair over this many radians before its limit
    /// (above 0, at most pi / 2), instead of the paper's switch.
    pub hyper_blend: Option<f32>,
    /// A [`Smoothing`] word: `none`, `paper`, `gaussian[:SIGMA]`, `spring[:HALF_LIFE_S]`.
    pub smoothing: Option<&'a str>,
    /// A [`Curve`] word: `paper`, `sin2`, `smoothstep`.
    pub curve: Option<&'a str>,
    /// A [`MotionSpace`] word: `world`, `root`.
    pub motion_space: Option<&'a str>,
    /// Motion measured from the previous frame, as a game must (a clip's solve only).
    pub causal: bool,
    /// Every bend 0 (a clip's solve only).
    pub straight: bool,
    /// Limb chains drawn as S- and C-curves (a clip's solve only).
    pub sbend: bool,
    /// The torso bent along the line of action (a clip's solve only).
    pub bend_torso: bool,
}

impl OptionWords<'_> {
    /// The options of a clip's solve.
    ///
    /// # Errors
    /// An argument error naming the option and what it accepts.
    pub fn solve_options(&self) -> Result<SolveOptions> {
        Ok(SolveOptions {
            tuning: self.tuning()?,
            smoothing: self.smoothing.map(word::<Smoothing>).transpose()?,
            causal: self.causal,
            straight: self.straight,
            sbend: self.sbend,
            bend_torso: self.bend_torso,
            follow_ends: SolveOptions::default().follow_ends,
            hose: SolveOptions::default().hose,
        })
    }

    /// The options of a real-time bender: its smoothing (the steady smoothing when none is
    /// given, as [`RealtimeOptions::default`]) in its causal form, and the tuning.
    ///
    /// # Errors
    /// As [`OptionWords::solve_options`]; also for a smoothing that looks ahead (`gaussian`)
    /// and for the options of a clip's solve alone (`causal`, `straight`, `sbend`,
    /// `bend_torso`).
    pub fn realtime_options(&self) -> Result<RealtimeOptions> {
        let clip_only = [
            ("causal", self.causal),
            ("straight", self.straight),
            ("sbend", self.sbend),
            ("bend_torso", self.bend_torso),
        ];
        if let Some((name, _)) = clip_only.iter().find(|(_, on)| *on) {
            return Err(Error::argument(format!(
                "{name} is an option of a clip's solve; the real-time bender is causal and draws no shapes"
            )));
        }
        let smoothing = match self.smoothing {
            Some(w) => word::<Smoothing>(w)?,
            None => RealtimeOptions::default().smoothing,
        };
        smoothing.causal().map_err(|e| Error::argument(e.to_string()))?;
        Ok(RealtimeOptions {
            smoothing,
            tuning: self.tuning()?,
            follow_ends: RealtimeOptions::default().follow_ends,
            hose: RealtimeOptions::default().hose,
        })
    }

    /// The bend settings replaced, each checked against its range.
    fn tuning(&self) -> Result<BendTuning> {
        let b_max = checked(self.b_max, "b_max", "radians from 0 to pi", |b| {
            (0.0..=PI).contains(&b)
        })?;
        let v_max = checked(
            self.v_max,
            "v_max",
            "a speed above 0 (rig units per second)",
            |v| v > 0.0,
        )?;
        let hyper_blend = checked(
            self.hyper_blend,
            "hyper_blend",
            "radians above 0, at most pi / 2",
            |h| h > 0.0 && h <= 0.5 * PI,
        )?;
        Ok(BendTuning {
            b_max,
            v_max,
            curve: self.curve.map(word::<Curve>).transpose()?,
            motion_space: self.motion_space.map(word::<MotionSpace>).transpose()?,
            hyper_blend,
        })
    }
}

/// `value` when it is finite and `ok`, else an error saying what `name` expects.
fn checked(value: Option<f32>, name: &str, expected: &str, ok: impl Fn(f32) -> bool) -> Result<Option<f32>> {
    match value {
        Some(v) if !(v.is_finite() && ok(v)) => {
            Err(Error::argument(format!("{name}: expected {expected}, found {v}")))
        }
        v => Ok(v),
    }
}

/// A value of `T` by its word, the refusal in the library's own words.
fn word<T: Named>(w: &str) -> Result<T> {
    T::from_str(w).map_err(|e| Error::argument(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_are_read_as_the_rig_file_reads_them() {
        let words = OptionWords {
            smoothing: Some("spring:0.1"),
            curve: Some("sin2"),
            motion_space: Some("root"),
            b_max: Some(0.5),
            ..OptionWords::default()
        };
        let options = words.solve_options().unwrap();
        assert_eq!(options.smoothing, Some(Smoothing::Spring { half_life: 0.1 }));
        assert_eq!(options.tuning.curve, Some(Curve::Sin2));
        assert_eq!(options.tuning.motion_space, Some(MotionSpace::Root));
        assert_eq!(options.tuning.b_max, Some(0.5));
        assert_eq!(
            OptionWords::default().solve_options().unwrap(),
            SolveOptions::default()
        );
    }

    #[test]
    fn bad_words_and_numbers_are_refused_with_what_is_accepted() {
        let err = |w: OptionWords| w.solve_options().unwrap_err().message;
        assert_eq!(
            err(OptionWords {
                smoothing: Some("wobbly"),
                ..OptionWords::default()
            }),
            "unknown smoothing \"wobbly\"; possible values: none, paper, gaussian, spring, steady"
        );
        assert_eq!(
            err(OptionWords {
                b_max: Some(4.0),
                ..OptionWords::default()
            }),
            "b_max: expected radians from 0 to pi, found 4"
        );
        assert!(
            err(OptionWords {
                v_max: Some(f32::NAN),
                ..OptionWords::default()
            })
            .starts_with("v_max")
        );
    }

    #[test]
    fn the_bender_refuses_what_looks_ahead_and_what_only_a_clip_takes() {
        let gaussian = OptionWords {
            smoothing: Some("gaussian"),
            ..OptionWords::default()
        };
        assert!(
            gaussian
                .realtime_options()
                .unwrap_err()
                .message
                .contains("cannot run tick by tick")
        );
        let causal = OptionWords {
            causal: true,
            ..OptionWords::default()
        };
        assert!(
            causal
                .realtime_options()
                .unwrap_err()
                .message
                .starts_with("causal")
        );
        assert_eq!(
            OptionWords::default().realtime_options().unwrap(),
            RealtimeOptions::default()
        );
    }
}
