//! The bend options as Python keywords, read into the words `toonbend-embed` checks for every
//! binding: `b_max`, `v_max`, `hyper_blend` (radians, rig units per second), `smoothing`,
//! `curve`, `motion_space` (the rig file's words), `causal`, `straight`, `sbend`,
//! `bend_torso`.

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use toonbend_embed::OptionWords;

/// The keywords a solve, a render and a bender take.
pub(crate) const NAMES: &[&str] = &[
    "b_max",
    "v_max",
    "hyper_blend",
    "smoothing",
    "curve",
    "motion_space",
    "causal",
    "straight",
    "sbend",
    "bend_torso",
];

/// Options read from keywords, owning their words.
#[derive(Clone, Debug, Default)]
pub(crate) struct Options {
    numbers: [Option<f32>; 3],
    words: [Option<String>; 3],
    flags: [bool; 4],
}

impl Options {
    /// Reads `kwargs`; a keyword that is no option is a `TypeError`, a value of the wrong type
    /// too. `None` keeps the rig's setting.
    pub fn read(kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Options> {
        let mut o = Options::default();
        let Some(kwargs) = kwargs else { return Ok(o) };
        for (key, value) in kwargs.iter() {
            let key: String = key.extract()?;
            let Some(at) = NAMES.iter().position(|n| *n == key) else {
                return Err(PyTypeError::new_err(format!(
                    "unknown option '{key}'; the options are {}",
                    NAMES.join(", ")
                )));
            };
            if value.is_none() {
                continue;
            }
            let typed = |what: &str| PyTypeError::new_err(format!("option '{key}' must be {what}"));
            match at {
                0..=2 => o.numbers[at] = Some(value.extract::<f32>().map_err(|_| typed("a number"))?),
                3..=5 => {
                    o.words[at - 3] = Some(value.extract::<String>().map_err(|_| typed("a word (str)"))?)
                }
                _ => o.flags[at - 6] = value.is_truthy()?,
            }
        }
        Ok(o)
    }

    /// The options as words for `toonbend-embed`.
    pub fn words(&self) -> OptionWords<'_> {
        let [b_max, v_max, hyper_blend] = self.numbers;
        let [smoothing, curve, motion_space] = &self.words;
        let [causal, straight, sbend, bend_torso] = self.flags;
        OptionWords {
            b_max,
            v_max,
            hyper_blend,
            smoothing: smoothing.as_deref(),
            curve: curve.as_deref(),
            motion_space: motion_space.as_deref(),
            causal,
            straight,
            sbend,
            bend_torso,
        }
    }
}
