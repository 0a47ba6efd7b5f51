//! A bone's rubber hose: its settings in range, its flop's keys checked.

use super::Problem;
use super::issues::Issues;
use crate::format::{FlopFile, FlopWordFile, HoseFile, OvershootFile};
use crate::rig2d::{Flop, Hose, HoseSettings, Overshoot};

/// A hose's settings, each checked in range.
pub(super) fn hose(issues: &mut Issues, at: &str, hf: &HoseFile) -> Hose {
    if let Some(l) = hf.length {
        issues.size(&format!("{at}.length"), "length", l);
    }
    let unit = |issues: &mut Issues, what: &'static str, v: f32| {
        issues.range(
            &format!("{at}.{what}"),
            what,
            v,
            (0.0..=1.0).contains(&v),
            "from 0 to 1",
        );
    };
    unit(issues, "roundness", hf.roundness);
    unit(issues, "realism", hf.realism);
    issues.range(
        &format!("{at}.flop_frames"),
        "flop_frames",
        hf.flop_frames,
        hf.flop_frames >= 1.0 && hf.flop_frames <= 1000.0,
        "from 1 to 1000",
    );
    let flop = match &hf.flop {
        FlopFile::Word(FlopWordFile::Hinge) => Flop::Hinge,
        FlopFile::Word(FlopWordFile::Auto) => Flop::Auto,
        FlopFile::Keys(keys) => Flop::Keyed(super::keys::keys(
            issues,
            &format!("{at}.flop"),
            keys,
            u32::MAX,
            |&v: &f32| {
                if (-1.0..=1.0).contains(&v) {
                    Ok(v)
                } else {
                    Err((
                        "",
                        Problem::OutOfRange {
                            what: "flop",
                            expected: "from -1 to 1",
                            value: f64::from(v),
                        },
                    ))
                }
            },
        )),
    };
    Hose {
        settings: HoseSettings {
            length: hf.length,
            roundness: hf.roundness,
            realism: hf.realism,
            overshoot: match hf.overshoot {
                OvershootFile::Stretch => Overshoot::Stretch,
                OvershootFile::Clamp => Overshoot::Clamp,
            },
        },
        flop,
        flop_frames: hf.flop_frames,
    }
}
