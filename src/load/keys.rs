//! Timelines' keys: in order, within their clip, their curves usable, their values checked.

use super::Problem;
use super::issues::Issues;
use crate::format::{CurveFile, KeyFile};
use crate::rig2d::ranges::MAX_CURVE_Y;
use crate::rig2d::{Interpolation, Key};

/// A key value out of range: the path suffix of the faulty number and the problem.
pub(super) type Fault = (&'static str, Problem);

/// Why a Bezier curve cannot be used, naming the value.
fn curve_fault(c: [f32; 4]) -> Option<String> {
    const NAMES: [&str; 4] = ["cx1", "cy1", "cx2", "cy2"];
    if let Some(i) = c.iter().position(|v| !v.is_finite()) {
        return Some(format!("must be finite numbers, found {} = {}", NAMES[i], c[i]));
    }
    for i in [0, 2] {
        if !(0.0..=1.0).contains(&c[i]) {
            return Some(format!(
                "needs cx1 and cx2 from 0 to 1 (time runs forward), found {} = {}",
                NAMES[i], c[i]
            ));
        }
    }
    for i in [1, 3] {
        if c[i].abs() > MAX_CURVE_Y {
            return Some(format!(
                "needs cy1 and cy2 from -100 to 100, found {} = {}",
                NAMES[i], c[i]
            ));
        }
    }
    None
}

pub(super) fn keys<T, U>(
    issues: &mut Issues,
    at: &str,
    file: &[KeyFile<T>],
    frames: u32,
    value: impl Fn(&T) -> Result<U, Fault>,
) -> Vec<Key<U>> {
    let mut out = Vec::with_capacity(file.len());
    let mut previous: Option<f32> = None;
    for (i, k) in file.iter().enumerate() {
        let kat = format!("{at}[{i}]");
        if !issues.finite(format!("{kat}.frame"), "frame", k.frame) {
            continue;
        }
        if k.frame < 0.0 || k.frame > frames as f32 {
            issues.push(
                format!("{kat}.frame"),
                Problem::KeyOutsideClip {
                    frame: k.frame,
                    frames,
                },
            );
        }
        match previous {
            Some(p) if k.frame == p => {
                issues.push(format!("{kat}.frame"), Problem::DuplicateKey { frame: k.frame })
            }
            Some(p) if k.frame < p => issues.push(
                format!("{kat}.frame"),
                Problem::KeysOutOfOrder {
                    frame: k.frame,
                    previous: p,
                },
            ),
            _ => {}
        }
        previous = Some(k.frame);
        let interpolation = match k.curve {
            CurveFile::Linear => Interpolation::Linear,
            CurveFile::Stepped => Interpolation::Stepped,
            CurveFile::Bezier(c) => {
                if let Some(reason) = curve_fault(c) {
                    issues.push(format!("{kat}.curve"), Problem::BadCurve { reason });
                }
                Interpolation::Bezier(c)
            }
        };
        match value(&k.value) {
            Ok(v) => out.push(Key {
                frame: k.frame,
                value: v,
                interpolation,
            }),
            Err((suffix, problem)) => issues.push(format!("{kat}.value{suffix}"), problem),
        }
    }
    out
}
