//! The preview's settings: the look flags of the commands that draw, read by the CLI's own
//! parser and checks, so that a bad value gets the message `still` would give.
//!
//! The page sends settings as `{"b-max": "30", "sbend": true, "overlay": ["line-of-action"]}`:
//! each name a look flag without its dashes. They become an argument list and go through clap
//! and [`LookArgs::check`], so a new look flag is read here without a change.

use clap::{CommandFactory, Parser};
use serde_json::{Map, Value, json};

use super::super::look::{Look, LookArgs};

/// The look flags alone, parsed as the drawing commands parse them.
#[derive(Debug, Parser)]
#[command(name = "toonbend preview", no_binary_name = true, disable_help_flag = true)]
pub struct SettingsArgs {
    #[command(flatten)]
    look: LookArgs,
}

/// The largest canvas the preview draws (a request must not make the server allocate
/// gigabytes): 2048 pixels a side.
pub const MAX_SIDE: u32 = 2048;

/// Look flags the page does not offer: `straight` is the left half of the page.
pub const HIDDEN: &[&str] = &["straight"];

/// A number shown to three decimals at most (a degree read back from radians).
pub fn round(v: f32) -> f64 {
    (f64::from(v) * 1000.0).round() / 1000.0
}

/// Settings read and checked.
#[derive(Debug)]
pub struct Settings {
    /// The flags, as they would be typed.
    pub flags: Vec<String>,
    /// The look they give.
    pub look: Look,
}

impl Settings {
    /// One string that tells two settings apart: the key of the frame cache.
    pub fn key(&self) -> String {
        self.flags.join("\u{1f}")
    }

    /// The key of the straight view: without the flags that change only the bends (every
    /// bend is 0 there), so that moving a bend slider does not draw the straight half again.
    pub fn straight_key(&self) -> String {
        let mut kept = Vec::new();
        let mut i = 0;
        while i < self.flags.len() {
            let flag = self.flags[i].as_str();
            let takes_value = takes_value(&self.flags, i);
            if !BEND_ONLY.contains(&flag) {
                kept.extend_from_slice(&self.flags[i..i + if takes_value { 2 } else { 1 }]);
            }
            i += if takes_value { 2 } else { 1 };
        }
        kept.join("\u{1f}")
    }

    /// The flags as one shell line.
    pub fn command_line(&self) -> String {
        self.flags
            .iter()
            .map(|f| shell_quoted(f))
            .collect::<Vec<_>>()
            .join(" ")
    }
}

/// The flags that change the bends and nothing else.
const BEND_ONLY: &[&str] = &[
    "--b-max",
    "--v-max",
    "--motion-space",
    "--causal",
    "--smoothing",
    "--curve",
    "--hyper-blend",
];

/// Whether the flag at `i` of a list made by [`parse`] is followed by its value.
fn takes_value(flags: &[String], i: usize) -> bool {
    flags.get(i + 1).is_some_and(|v| !v.starts_with("--"))
}

/// A word for a POSIX shell: as it is when it is plain, else in single quotes.
fn shell_quoted(s: &str) -> String {
    let plain = !s.is_empty()
        && s.chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_.,:=/+".contains(c));
    if plain {
        s.to_string()
    } else {
        format!("'{}'", s.replace('\'', "'\\''"))
    }
}

/// The settings of a request, checked with the CLI's parser and checks; the error is the
/// message `toonbend still` would print.
pub fn parse(settings: Option<&Value>) -> Result<Settings, String> {
    let empty = Map::new();
    let map = match settings {
        None | Some(Value::Null) => &empty,
        Some(Value::Object(m)) => m,
        Some(_) => return Err("settings: expected an object of flags and values".into()),
    };
    let known = SettingsArgs::command();
    let mut flags = Vec::new();
    for (name, value) in map {
        let known_flag = known
            .get_arguments()
            .any(|a| a.get_long() == Some(name.as_str()) && !HIDDEN.contains(&name.as_str()));
        if !known_flag {
            return Err(format!("settings: unknown setting \"{name}\""));
        }
        let flag = format!("--{name}");
        match value {
            Value::Null | Value::Bool(false) => {}
            Value::Bool(true) => flags.push(flag),
            Value::String(s) => flags.extend([flag, s.clone()]),
            Value::Number(n) => flags.extend([flag, n.to_string()]),
            Value::Array(items) => {
                for item in items {
                    let Value::String(s) = item else {
                        return Err(format!("--{name}: expected words, found {item}"));
                    };
                    flags.extend([flag.clone(), s.clone()]);
                }
            }
            Value::Object(_) => return Err(format!("--{name}: expected a value, found an object")),
        }
    }
    // Refused before the parser: a curve table is a file, and no request names a file.
    if let Some(i) = flags.iter().position(|f| f == "--curve")
        && flags.get(i + 1).is_some_and(|v| v.starts_with("table:"))
    {
        return Err(
            "--curve: a table file cannot be named from the preview; use paper, sin2 or \
                    smoothstep (or --curve table:FILE on the command line)"
                .into(),
        );
    }
    let args = SettingsArgs::try_parse_from(&flags).map_err(|e| clap_message(&e))?;
    let look = args.look.check().map_err(|e| format!("{e:#}"))?;
    let (w, h) = (look.settings.width, look.settings.height);
    if w > MAX_SIDE || h > MAX_SIDE {
        return Err(format!(
            "--size: the preview draws at most {MAX_SIDE}x{MAX_SIDE} pixels, found {w}x{h}"
        ));
    }
    Ok(Settings { flags, look })
}

/// clap's message without its `error: ` and usage lines: the line the terminal shows first.
fn clap_message(e: &clap::Error) -> String {
    let text = e.render().to_string();
    let first = text
        .lines()
        .find(|l| !l.trim().is_empty())
        .unwrap_or("bad settings");
    first.strip_prefix("error: ").unwrap_or(first).trim().to_string()
}

/// The rig file's `bend` fields for these settings: `(field, value)` for each setting the
/// file can hold, and the flags it cannot (they stay command-line flags).
pub fn rig_fields(s: &Settings) -> (Map<String, Value>, Vec<String>) {
    let t = &s.look.options.tuning;
    let mut fields = Map::new();
    if let Some(b) = t.b_max {
        fields.insert("b_max_deg".into(), json!(round(b.to_degrees())));
    }
    if let Some(v) = t.v_max {
        fields.insert("v_max".into(), json!(round(v)));
    }
    if let Some(m) = t.motion_space {
        fields.insert("motion_space".into(), json!(m.to_string()));
    }
    let mut cli_only = Vec::new();
    if let Some(sm) = s.look.options.smoothing {
        // The file names a smoothing by its bare word, with its default parameter.
        let word = sm.to_string();
        if word.contains(':') {
            cli_only.push(format!("--smoothing {word}"));
        } else {
            fields.insert("smoothing".into(), json!(word));
        }
    }
    let in_file = ["--b-max", "--v-max", "--motion-space", "--smoothing"];
    let mut i = 0;
    while i < s.flags.len() {
        let flag = &s.flags[i];
        let takes_value = takes_value(&s.flags, i);
        let shown = if takes_value {
            format!("{flag} {}", shell_quoted(&s.flags[i + 1]))
        } else {
            flag.clone()
        };
        if !in_file.contains(&flag.as_str()) {
            cli_only.push(shown);
        }
        i += if takes_value { 2 } else { 1 };
    }
    (fields, cli_only)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn of(v: Value) -> Result<Settings, String> {
        parse(Some(&v))
    }

    #[test]
    fn settings_become_the_flags_and_the_look_they_say() {
        let s =
            of(json!({"b-max": "30", "sbend": true, "overlay": ["line-of-action"], "motion-space": "root"}))
                .unwrap();
        assert_eq!(
            s.command_line(),
            "--b-max 30 --motion-space root --overlay line-of-action --sbend"
        );
        assert_eq!(s.look.options.tuning.b_max, Some(30f32.to_radians()));
        assert!(s.look.options.sbend);
        assert!(s.look.settings.overlays.line_of_action);
        let n = of(json!({"b-max": 30})).unwrap();
        assert_eq!(n.flags, ["--b-max", "30"]);
        assert_eq!(of(json!({})).unwrap().key(), parse(None).unwrap().key());
        // The straight half does not change with the bends, and does with the drawing.
        let bent = of(json!({"b-max": "30", "smoothing": "paper", "causal": true, "sbend": true})).unwrap();
        assert_eq!(bent.straight_key(), of(json!({"sbend": true})).unwrap().key());
        assert_ne!(bent.straight_key(), parse(None).unwrap().key());
    }

    #[test]
    fn bad_values_get_the_command_lines_messages() {
        let e = of(json!({"b-max": "200"})).unwrap_err();
        assert_eq!(e, "--b-max: expected degrees from 0 to 180, found 200");
        let e = of(json!({"v-max": "0"})).unwrap_err();
        assert!(e.starts_with("--v-max: expected a speed above 0"), "{e}");
        let e = of(json!({"b-max": "lots"})).unwrap_err();
        assert!(e.contains("invalid value 'lots' for '--b-max <DEG>'"), "{e}");
        let e = of(json!({"smoothing": "wobbly"})).unwrap_err();
        assert!(
            e.contains("'--smoothing <SMOOTHING>'") && e.contains("wobbly"),
            "{e}"
        );
        let e = of(json!({"size": "0x10"})).unwrap_err();
        assert!(e.contains("width must be at least 1 pixel"), "{e}");
        let e = of(json!({"size": "4096x4096"})).unwrap_err();
        assert!(e.contains("at most 2048x2048"), "{e}");
        assert_eq!(
            of(json!({"fly": true})).unwrap_err(),
            "settings: unknown setting \"fly\""
        );
        assert!(
            of(json!({"straight": true})).is_err(),
            "the straight half is not a setting"
        );
        assert!(of(json!([1])).is_err());
        assert!(of(json!({"overlay": [1]})).is_err());
    }

    #[test]
    fn no_curve_table_file_is_read_from_a_request() {
        let e = of(json!({"curve": "table:/etc/passwd"})).unwrap_err();
        assert!(e.starts_with("--curve: a table file cannot be named"), "{e}");
        assert!(of(json!({"curve": "sin2"})).is_ok());
    }

    #[test]
    fn the_rig_file_holds_four_of_the_settings() {
        let s = of(json!({"b-max": "30", "v-max": "250", "smoothing": "paper", "sbend": true})).unwrap();
        let (fields, cli_only) = rig_fields(&s);
        assert_eq!(
            Value::Object(fields),
            json!({"b_max_deg": 30.0, "v_max": 250.0, "smoothing": "paper"})
        );
        assert_eq!(cli_only, ["--sbend"]);
        let p = of(json!({"smoothing": "gaussian:2"})).unwrap();
        let (fields, cli_only) = rig_fields(&p);
        assert!(fields.is_empty());
        assert_eq!(cli_only, ["--smoothing gaussian:2"]);
    }
}
