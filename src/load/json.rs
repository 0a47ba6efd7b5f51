//! JSON text to the serde file form, with serde's messages turned into ones a person can act
//! on: the JSON path, the line and column, and what was expected in the file's own words.

use serde::Deserialize;

use super::{Issue, Problem, RigError, nearest};
use crate::format::{self, RigFile};

/// Just the format tag; everything else is skipped without being stored.
#[derive(Deserialize)]
struct Tag {
    #[serde(default)]
    format: FormatTag,
}

/// The tag if it is a string; any other value is skipped, not stored (an array of a million
/// numbers would otherwise become a JSON tree of a million nodes).
#[derive(Default)]
struct FormatTag(Option<String>);

impl<'de> Deserialize<'de> for FormatTag {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = FormatTag;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("any value")
            }
            fn visit_str<E: serde::de::Error>(self, s: &str) -> Result<FormatTag, E> {
                Ok(FormatTag(Some(s.to_string())))
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<FormatTag, A::Error> {
                while seq.next_element::<serde::de::IgnoredAny>()?.is_some() {}
                Ok(FormatTag(None))
            }
            fn visit_map<A: serde::de::MapAccess<'de>>(self, mut map: A) -> Result<FormatTag, A::Error> {
                while map
                    .next_entry::<serde::de::IgnoredAny, serde::de::IgnoredAny>()?
                    .is_some()
                {}
                Ok(FormatTag(None))
            }
            fn visit_bool<E>(self, _: bool) -> Result<FormatTag, E> {
                Ok(FormatTag(None))
            }
            fn visit_i64<E>(self, _: i64) -> Result<FormatTag, E> {
                Ok(FormatTag(None))
            }
            fn visit_u64<E>(self, _: u64) -> Result<FormatTag, E> {
                Ok(FormatTag(None))
            }
            fn visit_f64<E>(self, _: f64) -> Result<FormatTag, E> {
                Ok(FormatTag(None))
            }
            fn visit_unit<E>(self) -> Result<FormatTag, E> {
                Ok(FormatTag(None))
            }
        }
        d.deserialize_any(V)
    }
}

pub(super) fn parse_file(text: &str) -> Result<RigFile, RigError> {
    // The format tag first, so that a file of another version gets that message and not a
    // list of fields it does not know.
    if let Ok(Tag {
        format: FormatTag(Some(tag)),
    }) = serde_json::from_str::<Tag>(text)
        && !format::KNOWN_FORMATS.contains(&tag.as_str())
    {
        return Err(RigError::Invalid(vec![Issue {
            path: "format".into(),
            subject: None,
            problem: Problem::UnknownFormat {
                found: tag,
                known: format::KNOWN_FORMATS.join(", "),
            },
        }]));
    }
    let mut de = serde_json::Deserializer::from_str(text);
    let file = serde_path_to_error::deserialize::<_, RigFile>(&mut de).map_err(|e| {
        let path = e.path().to_string();
        convert_error(&path, &e.into_inner())
    })?;
    // serde_path_to_error does not look past the value; trailing text is an error.
    de.end().map_err(|e| convert_error("", &e))?;
    Ok(file)
}

fn convert_error(path: &str, e: &serde_json::Error) -> RigError {
    use serde_json::error::Category;
    let message = strip_position(&e.to_string());
    // serde_path_to_error writes `?` for a place it could not name (inside a map's key).
    let path = path.trim_end_matches(".?").trim_end_matches('?');
    let path = if path == "." { "" } else { path };
    match e.classify() {
        // A number beyond f64 is a syntax error to serde_json, but the path says where.
        Category::Syntax if message == "number out of range" && !path.is_empty() => RigError::Shape {
            path: path.to_string(),
            message: format!(
                "number out of range: expected a finite number (line {}, column {})",
                e.line(),
                e.column()
            ),
        },
        // A fixed-size array with more items than it takes: serde_json says "trailing
        // characters" there, as after the top-level object.
        Category::Syntax if message == "trailing characters" && !path.is_empty() => RigError::Shape {
            path: path.to_string(),
            message: format!(
                "too many numbers: expected {} (line {}, column {})",
                array_items(path),
                e.line(),
                e.column()
            ),
        },
        Category::Syntax | Category::Eof | Category::Io => RigError::Syntax {
            line: e.line(),
            column: e.column(),
            message: match (e.classify(), path.is_empty()) {
                (Category::Eof, _) => format!("{message}: the file ends early"),
                (_, false) => format!("{message} (inside {path})"),
                (_, true) => message,
            },
        },
        Category::Data => RigError::Shape {
            path: path.to_string(),
            message: format!("{} (line {}, column {})", explain(&message), e.line(), e.column()),
        },
    }
}

/// What a fixed-size array at `path` holds, in words.
fn array_items(path: &str) -> &'static str {
    let last = path.rsplit('.').next().unwrap_or(path);
    if path.contains(".translate[") && last == "value" {
        "2 numbers [x, y]"
    } else if last.starts_with("curve") {
        "4 numbers [cx1, cy1, cx2, cy2]"
    } else if last.starts_with("width") {
        "2 numbers [start, end]"
    } else {
        "fewer items in this array"
    }
}

/// serde_json appends " at line L column C"; the error carries those apart.
fn strip_position(message: &str) -> String {
    match message.rfind(" at line ") {
        Some(i) => message[..i].to_string(),
        None => message.to_string(),
    }
}

/// serde's words for a type, and the file's.
const TYPE_WORDS: &[(&str, &str)] = &[
    ("struct RigFile", "a toonbend/1 rig object"),
    ("struct GlobalBendFile", "an object of bend settings"),
    (
        "struct BoneFile",
        "a bone object {\"name\": ..., \"length\": ...}",
    ),
    (
        "struct BoneBendFile",
        "an object of bend settings {\"front\": 1, ...}",
    ),
    (
        "struct StrokeFile",
        "a stroke object {\"name\", \"bones\", \"kind\", \"path\"}",
    ),
    (
        "struct HoseFile",
        "a hose object {\"roundness\": ..., \"flop\": ...}",
    ),
    ("enum OvershootFile", "\"stretch\" or \"clamp\""),
    (
        "enum FlopFile",
        "\"hinge\", \"auto\" or a list of keys {\"frame\": F, \"value\": 1 or -1}",
    ),
    ("enum FlopWordFile", "\"hinge\" or \"auto\""),
    ("struct ClipFile", "a clip object {\"frames\": N, ...}"),
    (
        "struct BoneTimelinesFile",
        "an object of timelines (rotate, translate, stretch)",
    ),
    (
        "struct OverrideFile",
        "an object of overrides (add, scale, replace)",
    ),
    ("struct KeyFile", "a key object {\"frame\": F, \"value\": V}"),
    ("struct LimitsFile", "an object of limits"),
    ("enum YAxisFile", "\"up\" or \"down\""),
    (
        "enum SmoothingFile",
        "one of \"none\", \"paper\", \"gaussian\", \"spring\", \"steady\"",
    ),
    ("enum MotionSpaceFile", "\"world\" or \"root\""),
    ("enum StrokeKindFile", "one of \"limb\", \"shape\", \"line\""),
    ("f32", "a number"),
    ("u32", "a whole number from 0 to 4294967295"),
    ("usize", "a whole number, 0 or more"),
    ("u64", "a whole number, 0 or more"),
    ("i32", "a whole number"),
    ("a sequence", "an array"),
];

/// Rewrites one of serde's data messages in the file's words.
fn explain(message: &str) -> String {
    for (kind, noun) in [("field", "field"), ("variant", "value")] {
        if let Some(rest) = message.strip_prefix(&format!("unknown {kind} `")) {
            return unknown_name(rest, noun, kind == "field");
        }
    }
    if let Some(name) = message.strip_prefix("data did not match any variant of untagged enum ") {
        let words = TYPE_WORDS
            .iter()
            .find(|(serde, _)| serde.strip_prefix("enum ") == Some(name))
            .map_or("another value", |(_, words)| words);
        return format!("expected {words}");
    }
    if let Some(rest) = message.strip_prefix("duplicate field `") {
        let name = rest.trim_end_matches('`');
        return format!("the field \"{name}\" appears twice");
    }
    if let Some(rest) = message.strip_prefix("missing field `") {
        let name = rest.trim_end_matches('`');
        if name == "format" {
            return "missing field \"format\": expected \"format\": \"toonbend/1\"".into();
        }
        return format!("missing field \"{name}\"");
    }
    if let Some(i) = message.find(", expected ") {
        let (head, tail) = message.split_at(i + ", expected ".len());
        // The type ends the message, or is followed by its parameters (`KeyFile<f32>`) or,
        // for a struct written as an array, by " with 9 elements".
        let words = TYPE_WORDS.iter().find(|(serde, _)| {
            tail.strip_prefix(serde)
                .is_some_and(|rest| rest.is_empty() || rest.starts_with('<') || rest.starts_with(" with "))
        });
        if let Some((_, words)) = words {
            return format!("{head}{words}");
        }
    }
    message.to_string()
}

/// "x`, expected one of `a`, `b`" and its variants: the name, the nearest known one, the list.
fn unknown_name(rest: &str, noun: &str, is_field: bool) -> String {
    let Some(end) = rest.find('`') else {
        return format!("unknown {noun} {rest}");
    };
    let name = &rest[..end];
    // After the name: "`, expected one of `a`, `b`", "`, expected `a` or `b`", "`, expected
    // `a`", or "`, there are no fields". The known names are every other backquoted piece.
    let known: Vec<&str> = rest[end + 1..].split('`').skip(1).step_by(2).collect();
    let list = if known.is_empty() {
        "none".to_string()
    } else {
        known.join(", ")
    };
    let expected = if is_field {
        "known fields"
    } else {
        "expected one of"
    };
    match nearest(name, known.iter().copied()) {
        Some(n) => format!("unknown {noun} \"{name}\" (did you mean \"{n}\"?); {expected}: {list}"),
        None => format!("unknown {noun} \"{name}\"; {expected}: {list}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_field_lists_the_known_ones_and_the_nearest() {
        let m = explain("unknown field `lenght`, expected one of `name`, `parent`, `length`");
        assert_eq!(
            m,
            "unknown field \"lenght\" (did you mean \"length\"?); known fields: name, parent, length"
        );
        let m = explain("unknown field `zz`, expected `front` or `child`");
        assert_eq!(m, "unknown field \"zz\"; known fields: front, child");
        let m = explain("unknown field `x`, there are no fields");
        assert_eq!(m, "unknown field \"x\"; known fields: none");
    }

    #[test]
    fn unknown_variant_suggests_the_nearest() {
        let m = explain("unknown variant `lim`, expected one of `limb`, `shape`, `line`");
        assert!(m.contains("did you mean \"limb\""), "{m}");
    }

    #[test]
    fn serde_type_names_become_the_file_words() {
        assert_eq!(
            explain("invalid type: string \"x\", expected f32"),
            "invalid type: string \"x\", expected a number"
        );
        assert_eq!(
            explain("invalid type: integer `3`, expected struct KeyFile<f32>"),
            "invalid type: integer `3`, expected a key object {\"frame\": F, \"value\": V}"
        );
    }
}
