//! The controls of the page, one per look flag: made from the flags clap knows (their help,
//! their words, whether they take a value), with a hint for the ones that want a slider, so
//! that a new look flag is a new control without a change here.

use clap::{ArgAction, CommandFactory};
use serde_json::{Value, json};

use toonbend::Rig;
use toonbend::words::Named;

use super::settings::{HIDDEN, SettingsArgs, round};

/// How a control is drawn, beyond what clap says of its flag.
enum Hint {
    /// A slider from `min` to `max`.
    Range { min: f64, max: f64, step: f64 },
    /// A word, with an optional parameter after a colon (`gaussian:2`).
    WordAndParameter,
    /// These words (clap does not know them: the flag is read by `FromStr`).
    Words(fn() -> Vec<&'static str>),
}

/// The controls that need more than their flag.
const HINTS: &[(&str, Hint)] = &[
    (
        "b-max",
        Hint::Range {
            min: 0.0,
            max: 180.0,
            step: 1.0,
        },
    ),
    (
        "v-max",
        Hint::Range {
            min: 10.0,
            max: 2000.0,
            step: 10.0,
        },
    ),
    (
        "hyper-blend",
        Hint::Range {
            min: 1.0,
            max: 90.0,
            step: 1.0,
        },
    ),
    // The hose's two dials, each from 0 to 1 as in the rig file.
    (
        "roundness",
        Hint::Range {
            min: 0.0,
            max: 1.0,
            step: 0.05,
        },
    ),
    (
        "realism",
        Hint::Range {
            min: 0.0,
            max: 1.0,
            step: 0.05,
        },
    ),
    ("smoothing", Hint::WordAndParameter),
    // `table:FILE` is not offered: no file named by a request is ever read.
    ("curve", Hint::Words(named_curves)),
];

fn named_curves() -> Vec<&'static str> {
    toonbend::Curve::NAMES
        .iter()
        .copied()
        .filter(|&w| w != "table")
        .collect()
}

/// The controls, one per look flag: what the page builds its panel from.
pub fn controls() -> Value {
    let command = SettingsArgs::command();
    let mut out = Vec::new();
    for arg in command.get_arguments() {
        let Some(flag) = arg.get_long() else { continue };
        if HIDDEN.contains(&flag) {
            continue;
        }
        let help = arg.get_help().map(|h| h.to_string()).unwrap_or_default();
        let choices: Vec<String> = arg
            .get_possible_values()
            .iter()
            .filter(|p| !p.is_hide_set())
            .map(|p| p.get_name().to_string())
            .collect();
        let default = arg
            .get_default_values()
            .first()
            .map(|d| d.to_string_lossy().into_owned());
        let mut c = json!({ "flag": flag, "help": help, "default": default });
        let kind = match (arg.get_action(), HINTS.iter().find(|(f, _)| *f == flag)) {
            (ArgAction::SetTrue, _) => "switch",
            (ArgAction::Append, _) => {
                c["choices"] = json!(choices);
                "several"
            }
            (_, Some((_, Hint::Range { min, max, step }))) => {
                c["min"] = json!(min);
                c["max"] = json!(max);
                c["step"] = json!(step);
                "range"
            }
            (_, Some((_, Hint::WordAndParameter))) => {
                c["choices"] = json!(choices);
                "word-and-parameter"
            }
            (_, Some((_, Hint::Words(words)))) => {
                c["choices"] = json!(words());
                "choice"
            }
            _ if !choices.is_empty() => {
                c["choices"] = json!(choices);
                "choice"
            }
            _ => "text",
        };
        c["kind"] = json!(kind);
        out.push(c);
    }
    Value::Array(out)
}

/// What the rig file says for the controls that have a rig-file field, in the words of the
/// flags: where the sliders start.
pub fn rig_values(rig: &Rig) -> Value {
    let g = rig.global_bend();
    json!({
        "b-max": format!("{}", round(g.b_max.to_degrees())),
        "v-max": format!("{}", round(g.v_max)),
        "smoothing": g.smoothing.to_string(),
        "motion-space": g.motion_space.to_string(),
        "curve": g.curve.to_string(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_look_flag_is_a_control() {
        let controls = controls();
        let flags: Vec<&str> = controls
            .as_array()
            .unwrap()
            .iter()
            .map(|c| c["flag"].as_str().unwrap())
            .collect();
        for flag in [
            "b-max",
            "v-max",
            "motion-space",
            "causal",
            "smoothing",
            "curve",
            "hyper-blend",
            "sbend",
            "bend-torso",
            "end-art",
            "overlay",
            "motion-lines",
            "size",
            "framing",
        ] {
            assert!(flags.contains(&flag), "{flag} missing from {flags:?}");
        }
        assert!(!flags.contains(&"straight"));
        let b_max = controls
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["flag"] == "b-max")
            .unwrap();
        assert_eq!(
            (b_max["kind"].as_str(), b_max["max"].as_f64()),
            (Some("range"), Some(180.0))
        );
        let curve = controls
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["flag"] == "curve")
            .unwrap();
        assert_eq!(curve["choices"], json!(["paper", "sin2", "smoothstep"]));
    }
}
