//! Typed errors of the rig loader: where in the file, and what was expected.

use std::fmt;

/// Why a rig could not be loaded. Each variant names the place in the file.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RigError {
    /// The bytes are not JSON (or not UTF-8): the line and column of the first fault.
    #[error("line {line}, column {column}: {message}")]
    Syntax {
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// What the JSON reader expected.
        message: String,
    },
    /// The JSON does not have the shape of a `toonbend/1` file.
    #[error("{}{message}", at(path))]
    Shape {
        /// The JSON path of the faulty value, as `bones[3].length`.
        path: String,
        /// What was expected there.
        message: String,
    },
    /// The file is well formed but says something impossible; every problem found is listed.
    #[error("{}", list(.0))]
    Invalid(Vec<Issue>),
    /// A limit against runaway input was exceeded.
    #[error("{0}")]
    Limit(LimitExceeded),
}

fn at(path: &str) -> String {
    if path.is_empty() || path == "." {
        String::new()
    } else {
        format!("{path}: ")
    }
}

fn list(issues: &[Issue]) -> String {
    let mut s = String::new();
    for (i, issue) in issues.iter().enumerate() {
        if i > 0 {
            s.push('\n');
        }
        s.push_str(&issue.to_string());
    }
    s
}

/// One semantic problem: the JSON path, and the problem.
#[derive(Debug, Clone, PartialEq)]
pub struct Issue {
    /// The JSON path of the faulty value, as `bones[3].parent`.
    pub path: String,
    /// What is wrong.
    pub problem: Problem,
}

impl fmt::Display for Issue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}{}", at(&self.path), self.problem)
    }
}

/// The semantic problems a loader finds.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Problem {
    /// `format` is not a known version.
    #[error("unknown format \"{found}\" (this version reads {known})")]
    UnknownFormat {
        /// What the file says.
        found: String,
        /// The known versions.
        known: String,
    },
    /// A number is NaN or infinite (or too large for 32 bits).
    #[error("{what} must be a finite number, found {value}")]
    NotFinite {
        /// The field.
        what: &'static str,
        /// The value as read.
        value: f32,
    },
    /// A number is outside its range.
    #[error("{what} must be {expected}, found {value}")]
    OutOfRange {
        /// The field.
        what: &'static str,
        /// The allowed range, in words.
        expected: &'static str,
        /// The value as read.
        value: f64,
    },
    /// Two bones (or strokes, clips) share a name.
    #[error("duplicate {what} name \"{name}\" (first at {first})")]
    DuplicateName {
        /// `bone`, `stroke` or `clip`.
        what: &'static str,
        /// The name.
        name: String,
        /// The path of the first one.
        first: String,
    },
    /// A name does not refer to a bone.
    #[error("unknown bone \"{name}\"{}", hint(.nearest))]
    UnknownBone {
        /// The name.
        name: String,
        /// The closest known name, if one is close.
        nearest: Option<String>,
    },
    /// A parent comes after its child (bones must be in parents-first order), or is itself.
    #[error("parent \"{parent}\" must come before bone \"{bone}\" in `bones` (parents first, no cycles)")]
    ParentNotBefore {
        /// The bone.
        bone: String,
        /// Its parent.
        parent: String,
    },
    /// `bend.child` names a bone that is not a child of this one.
    #[error("bend.child \"{child}\" is not a child of bone \"{bone}\"")]
    NotAChild {
        /// The bone.
        bone: String,
        /// The named child.
        child: String,
    },
    /// `bend.front` or `bend.child_bias` is not +1 or -1.
    #[error("{what} must be 1 or -1, found {value}")]
    NotASign {
        /// The field.
        what: &'static str,
        /// The value.
        value: i32,
    },
    /// A hinge limit on a bone whose parent does not bend.
    #[error("hinge_limit_deg on \"{bone}\" needs a bendable parent (the pair bends as one at the limit)")]
    HingeWithoutBendableParent {
        /// The bone.
        bone: String,
    },
    /// A stroke's chain is broken.
    #[error("stroke bones must form a chain: \"{child}\" is not a child of \"{parent}\"")]
    BrokenChain {
        /// The earlier bone.
        parent: String,
        /// The bone that should be its child.
        child: String,
    },
    /// A stroke names no bone.
    #[error("a stroke needs at least one bone")]
    NoBones,
    /// A colour is not `#rrggbb` or `#rrggbbaa`.
    #[error("colour \"{0}\" is not #rrggbb or #rrggbbaa")]
    BadColour(String),
    /// SVG path data does not parse.
    #[error("path data does not parse at byte {offset}: {message}")]
    BadPath {
        /// Byte offset in the path string.
        offset: usize,
        /// What the parser found.
        message: String,
    },
    /// A limb stroke without widths.
    #[error("a limb stroke needs width [start, end]")]
    MissingWidth,
    /// A key outside its clip.
    #[error("key at frame {frame} is outside the clip (frames 0 to {frames})")]
    KeyOutsideClip {
        /// The key's frame.
        frame: f32,
        /// The clip's length.
        frames: u32,
    },
    /// Keys not in increasing frame order, or two keys at one frame.
    #[error(
        "key at frame {frame} must come after the key at frame {previous} (keys in increasing frame order, one per frame)"
    )]
    KeysOutOfOrder {
        /// The key's frame.
        frame: f32,
        /// The previous key's frame.
        previous: f32,
    },
    /// A clip with no frames.
    #[error("a clip needs at least 1 frame")]
    EmptyClip,
    /// The file has no bones.
    #[error("a rig needs at least one bone")]
    NoBonesInRig,
}

fn hint(nearest: &Option<String>) -> String {
    match nearest {
        Some(n) => format!(" (did you mean \"{n}\"?)"),
        None => String::new(),
    }
}

/// A limit was exceeded: which, its value, and how to raise it.
#[derive(Debug, Clone, PartialEq)]
pub struct LimitExceeded {
    /// The limit's name, as in `limits` of the file and `docs/format.md`.
    pub limit: &'static str,
    /// The limit in force.
    pub max: u64,
    /// What the input has (at least).
    pub found: u64,
    /// Where, as a JSON path (may be empty).
    pub path: String,
}

impl fmt::Display for LimitExceeded {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}{} is {} but the limit {} is {} (raise it with \"limits\": {{\"{}\": N}} in the file)",
            at(&self.path),
            self.limit.trim_start_matches("max_"),
            self.found,
            self.limit,
            self.max,
            self.limit
        )
    }
}

/// The closest of `known` to `name` by edit distance, if it is close enough to be a typo.
#[must_use]
pub fn nearest<'a, I: IntoIterator<Item = &'a str>>(name: &str, known: I) -> Option<String> {
    let mut best: Option<(usize, &str)> = None;
    for k in known {
        let d = edit_distance(name, k);
        if best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, k));
        }
    }
    best.filter(|(d, k)| *d <= (k.len().max(name.len()) / 3).max(1))
        .map(|(_, k)| k.to_string())
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = if ca == *cb {
                prev
            } else {
                1 + prev.min(cur).min(row[j])
            };
            prev = cur;
        }
    }
    row[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_finds_a_typo_and_not_a_stranger() {
        assert_eq!(nearest("shinl", ["shin_l", "thigh_l"]), Some("shin_l".into()));
        assert_eq!(nearest("zzzzzz", ["shin_l", "thigh_l"]), None);
    }
}
