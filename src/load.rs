//! Reading a `toonbend/1` file into a validated [`Rig`]: bytes, JSON syntax, shape, then
//! meaning. Every check happens here, once; the errors name the place in the file.
//!
//! The order protects memory and time: the file's size and nesting are checked before it
//! is parsed, the counts of bones, strokes, clips, keys and frames before anything is built
//! from them, and the work of a solve (frames x bones of a clip) before a [`Rig`] exists, so
//! that [`ClipBends::solve`](crate::ClipBends::solve) on any loaded rig stays within it.
//!
//! Numbers are bounded so that a loaded rig cannot overflow 32-bit floats anywhere down the
//! line (see [`ranges`](crate::rig2d::ranges)).

mod clips;
mod error;
mod hose;
mod issues;
mod json;
mod keys;
mod limits;
mod nearest;
mod path;
mod skeleton;
mod stage;
mod strokes;

pub use error::{Issue, LimitExceeded, MAX_LISTED_ISSUES, Problem, RigError};
pub use limits::Limits;
pub use nearest::nearest;
pub use path::PathError;

use crate::rig2d::Rig;

impl Rig {
    /// Reads a rig from `toonbend/1` JSON text with the default [`Limits`].
    ///
    /// # Errors
    /// A [`RigError`] naming the place of the first syntax or shape fault, or the semantic
    /// problems found.
    pub fn from_json(text: &str) -> Result<Rig, RigError> {
        Rig::from_json_with_limits(text, &Limits::default())
    }

    /// Reads a rig from bytes (which must be UTF-8), with the given limits.
    ///
    /// # Errors
    /// As [`Rig::from_json`], plus a syntax error at the first byte that is not UTF-8.
    pub fn from_slice(bytes: &[u8], limits: &Limits) -> Result<Rig, RigError> {
        check_size(bytes.len(), limits)?;
        if bytes.starts_with(&[0xFF, 0xFE]) || bytes.starts_with(&[0xFE, 0xFF]) {
            return Err(RigError::Syntax {
                line: 1,
                column: 1,
                message: "the file is UTF-16 text; save it as UTF-8".into(),
            });
        }
        match std::str::from_utf8(bytes) {
            Ok(text) => Rig::from_json_with_limits(text, limits),
            Err(e) => {
                let offset = e.valid_up_to();
                let (line, column) = line_column(bytes, offset);
                let byte = bytes.get(offset).copied().unwrap_or(0);
                Err(RigError::Syntax {
                    line,
                    column,
                    message: format!(
                        "the file is not UTF-8 text: byte 0x{byte:02X} at offset {offset} \
                         does not begin a UTF-8 character"
                    ),
                })
            }
        }
    }

    /// Reads a rig from JSON text with the given limits.
    ///
    /// # Errors
    /// As [`Rig::from_json`].
    pub fn from_json_with_limits(text: &str, limits: &Limits) -> Result<Rig, RigError> {
        check_size(text.len(), limits)?;
        if text.starts_with('\u{feff}') {
            return Err(RigError::Syntax {
                line: 1,
                column: 1,
                message: "the file starts with a byte-order mark; save it as UTF-8 without BOM".into(),
            });
        }
        let Some(start) = text.find(|c: char| !c.is_ascii_whitespace()) else {
            return Err(RigError::Syntax {
                line: 1,
                column: 1,
                message: "the file is empty; expected a toonbend/1 JSON object".into(),
            });
        };
        if !text[start..].starts_with('{') {
            let (line, column) = line_column(text.as_bytes(), start);
            return Err(RigError::Syntax {
                line,
                column,
                message: "expected a JSON object `{` (a toonbend/1 rig) at the top level".into(),
            });
        }
        check_json_depth(text, limits.max_json_depth)?;
        let file = json::parse_file(text)?;
        let limits = limits::effective(file.limits.as_ref(), limits)?;
        limits::check_counts(&file, &limits)?;
        build(file, &limits)
    }
}

fn build(file: crate::format::RigFile, limits: &Limits) -> Result<Rig, RigError> {
    let mut issues = issues::Issues::default();
    let bend = skeleton::global_bend(&file, &mut issues);
    let bones = skeleton::convert_bones(&file, &bend, limits, &mut issues)?;
    let index = skeleton::BoneIndex::new(&bones);
    let strokes = strokes::convert_strokes(&file, &bones, &index, limits, &mut issues);
    let clips = clips::convert_clips(&file, &index, &mut issues);
    let stage = stage::convert_stage(&file, &index, &mut issues);
    issues.into_result()?;
    Ok(Rig {
        name: file.name,
        fps: file.fps,
        y_axis: match file.y {
            crate::format::YAxisFile::Up => crate::rig2d::YAxis::Up,
            crate::format::YAxisFile::Down => crate::rig2d::YAxis::Down,
        },
        bend,
        bones,
        strokes,
        clips,
        stage,
    })
}

fn check_size(len: usize, limits: &Limits) -> Result<(), RigError> {
    if len as u64 > limits.max_file_bytes {
        return Err(RigError::Limit(LimitExceeded {
            limit: "max_file_bytes",
            max: limits.max_file_bytes,
            found: len as u64,
            path: String::new(),
            file_may_raise: false,
            ceiling: false,
        }));
    }
    Ok(())
}

/// The 1-based line and column (in bytes) of a byte offset.
fn line_column(bytes: &[u8], offset: usize) -> (usize, usize) {
    let before = &bytes[..offset.min(bytes.len())];
    let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
    let column = before.iter().rev().take_while(|&&b| b != b'\n').count() + 1;
    (line, column)
}

/// Refuses nesting deeper than `max` before serde recurses into it.
fn check_json_depth(text: &str, max: usize) -> Result<(), RigError> {
    let (mut depth, mut in_string, mut escaped) = (0usize, false, false);
    for (i, b) in text.bytes().enumerate() {
        if in_string {
            match b {
                _ if escaped => escaped = false,
                b'\\' => escaped = true,
                b'"' => in_string = false,
                _ => {}
            }
            continue;
        }
        match b {
            b'"' => in_string = true,
            b'[' | b'{' => {
                depth += 1;
                if depth > max {
                    let (line, column) = line_column(text.as_bytes(), i);
                    return Err(RigError::Limit(LimitExceeded {
                        limit: "max_json_depth",
                        max: max as u64,
                        found: depth as u64,
                        path: format!("line {line}, column {column}"),
                        file_may_raise: false,
                        ceiling: false,
                    }));
                }
            }
            b']' | b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests;
