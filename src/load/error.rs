//! Typed errors of the rig loader: where in the file, and what was expected.
//!
//! Every message names a place (line and column, or a JSON path such as `bones[3].length`,
//! with the bone's or stroke's name) and what would have been accepted there, so that a
//! person can fix the file from the message alone. `docs/errors.md` lists them.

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
        /// 1-based column (in bytes).
        column: usize,
        /// What the JSON reader expected.
        message: String,
    },
    /// The JSON does not have the shape of a `toonbend/1` file.
    #[error("{}{message}", at(path))]
    Shape {
        /// The JSON path of the faulty value, as `bones[3].length`.
        path: String,
        /// What was expected there (with the line and column).
        message: String,
    },
    /// The file is well formed but says something impossible; the problems found are listed
    /// (at most [`MAX_LISTED_ISSUES`], then a count of the rest).
    #[error("{}", list(.0))]
    Invalid(Vec<Issue>),
    /// A limit against runaway input was exceeded.
    #[error("{0}")]
    Limit(LimitExceeded),
}

impl RigError {
    /// The message with the file's name before each line, as the command line prints it and
    /// the C and Python bindings report it: `walker.json: bones[3].length: ...`.
    #[must_use]
    pub fn in_file(&self, file: &str) -> String {
        let lines: Vec<String> = self.to_string().lines().map(|l| format!("{file}: {l}")).collect();
        lines.join("\n")
    }
}

/// How many semantic problems one error lists before it only counts the rest.
pub const MAX_LISTED_ISSUES: usize = 20;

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

/// One semantic problem: the JSON path, what it belongs to, and the problem.
#[derive(Debug, Clone, PartialEq)]
pub struct Issue {
    /// The JSON path of the faulty value, as `bones[3].parent`.
    pub path: String,
    /// What the path is inside, by name, when the path gives only an index: `bone "shin_l"`.
    pub subject: Option<String>,
    /// What is wrong.
    pub problem: Problem,
}

impl fmt::Display for Issue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (&self.subject, self.path.is_empty()) {
            (Some(s), false) => write!(f, "{} ({s}): {}", self.path, self.problem),
            (Some(s), true) => write!(f, "{s}: {}", self.problem),
            (None, _) => write!(f, "{}{}", at(&self.path), self.problem),
        }
    }
}

/// The semantic problems a loader finds.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Problem {
    /// `format` is not a known version.
    #[error("unknown format \"{found}\": this version reads {known}")]
    UnknownFormat {
        /// What the file says.
        found: String,
        /// The known versions.
        known: String,
    },
    /// A number is infinite (in JSON, a number too large for 32 bits, as `1e39`).
    #[error("{what} must be a finite number, found {}", show_non_finite(*.value))]
    NotFinite {
        /// The field.
        what: &'static str,
        /// The value as read.
        value: f32,
    },
    /// A number is outside its range.
    #[error("{what} must be {expected}, found {}", show(*.value))]
    OutOfRange {
        /// The field.
        what: &'static str,
        /// The allowed range, in words.
        expected: &'static str,
        /// The value as read.
        value: f64,
    },
    /// A stroke on bones that bend reaches too far from them for the bend to draw it in
    /// bounded time: the arc mapping stretches its art by the art's distance over the bones'
    /// length, and the flattening follows that stretch.
    #[error(
        "the path reaches {reach} units from its bones, {ratio:.0} times the {chain} units of the bones it \
         bends on; art on bones that bend may reach at most max_art_reach = {max} times their length \
         (draw it on a longer bone, or on one that does not bend)"
    )]
    ArtReach {
        /// The farthest coordinate of the path (and its width), in the stroke's local frame.
        reach: f64,
        /// The setup length of the stroke's bones.
        chain: f64,
        /// `reach / chain`.
        ratio: f64,
        /// The limit.
        max: u32,
    },
    /// Two bones (or strokes) share a name.
    #[error("duplicate {what} name \"{name}\" (first at {first})")]
    DuplicateName {
        /// `bone` or `stroke`.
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
    /// A hose on a bone whose chain has no second bone that bends.
    #[error("a hose on \"{bone}\" needs a two-bone chain: a bend child that bends, as \"child\" names it")]
    HoseWithoutChain {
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
    /// A bone with an empty name (nothing could name it: a parent, a stroke, a timeline).
    #[error("a bone needs a name, found \"\"")]
    EmptyName,
    /// A clip's bend override on a bone that has no `bend`: it would do nothing.
    #[error("bone \"{bone}\" cannot bend (it has no \"bend\"), so a bend override on it would do nothing")]
    OverrideNotBendable {
        /// The bone.
        bone: String,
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
    /// Keys not in increasing frame order.
    #[error(
        "key at frame {frame} comes after the key at frame {previous}: keys must be in increasing frame order"
    )]
    KeysOutOfOrder {
        /// The key's frame.
        frame: f32,
        /// The previous key's frame.
        previous: f32,
    },
    /// Two keys of one timeline at the same frame.
    #[error("two keys at frame {frame}: a timeline has at most one key per frame")]
    DuplicateKey {
        /// The frame.
        frame: f32,
    },
    /// A Bezier curve that cannot be used.
    #[error("curve [cx1, cy1, cx2, cy2] {reason}")]
    BadCurve {
        /// What is wrong with it, naming the value.
        reason: String,
    },
    /// A clip with no frames.
    #[error("a clip needs at least 1 frame, found 0")]
    EmptyClip,
    /// The file has no bones.
    #[error("a rig needs at least one bone, found none")]
    NoBonesInRig,
    /// More problems were found than one error lists.
    #[error("... and {count} more problems")]
    More {
        /// How many were not listed.
        count: usize,
    },
}

/// A number as the file wrote it: values read as 32-bit floats print in their shortest form
/// (1e12, not the 999999995904 its widening to 64 bits would print).
fn show(value: f64) -> String {
    let narrow = value as f32;
    if f64::from(narrow) == value {
        narrow.to_string()
    } else {
        value.to_string()
    }
}

fn show_non_finite(value: f32) -> String {
    if value.is_nan() {
        "NaN".into()
    } else {
        format!("{value} (a number above 3.4e38 in size does not fit in 32 bits)")
    }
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
    /// The limit's name, as a field of [`Limits`](crate::Limits) and of a file's `"limits"`.
    pub limit: &'static str,
    /// The limit in force.
    pub max: u64,
    /// What the input has (at least).
    pub found: u64,
    /// Where, as a JSON path or a line and column (may be empty).
    pub path: String,
    /// Whether the file's `"limits"` object may raise this limit.
    pub file_may_raise: bool,
    /// Whether the file's `"limits"` asks for more than the hard ceiling
    /// ([`Limits::CEILING`](crate::Limits::CEILING)) allows: `found` is what it asks for.
    pub ceiling: bool,
}

impl LimitExceeded {
    /// What the limit counts, in words.
    fn what(&self) -> &'static str {
        match self.limit {
            "max_file_bytes" => "bytes in the file",
            "max_json_depth" => "levels of JSON nesting",
            "max_bones" => "bones",
            "max_strokes" => "strokes",
            "max_clips" => "clips",
            "max_keys" => "keys over all clips",
            "max_frames" => "frames",
            "max_bone_frames" => "frames x bones (the work of one clip's solve)",
            "max_path_segments" => "path segments",
            "max_depth" => "bones deep in the hierarchy",
            _ => "items",
        }
    }

    /// How to raise the limit, in words.
    fn how_to_raise(&self) -> String {
        match self.limit {
            "max_file_bytes" => "raise it with --max-file-mb on the command line".into(),
            "max_json_depth" => "a toonbend/1 file nests at most 8 levels deep".into(),
            "max_bones" | "max_clips" if self.max >= u64::from(u16::MAX) => {
                "65535 is the most this version supports (indices are 16-bit)".into()
            }
            _ if self.file_may_raise => {
                format!("raise it with \"limits\": {{\"{}\": N}} in the file", self.limit)
            }
            _ => "this reader does not let a file raise its limits".into(),
        }
    }
}

impl fmt::Display for LimitExceeded {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.ceiling {
            return write!(
                f,
                "{}{} asks for more {} than the hard ceiling of {} that no file may raise {} past",
                at(&self.path),
                self.found,
                self.what(),
                self.max,
                self.limit
            );
        }
        write!(
            f,
            "{}{} {}, above the limit {} = {}; {}",
            at(&self.path),
            self.found,
            self.what(),
            self.limit,
            self.max,
            self.how_to_raise()
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_issue_names_its_subject() {
        let issue = Issue {
            path: "bones[2].length".into(),
            subject: Some("bone \"shin\"".into()),
            problem: Problem::NoBones,
        };
        assert_eq!(
            issue.to_string(),
            "bones[2].length (bone \"shin\"): a stroke needs at least one bone"
        );
    }

    #[test]
    fn a_limit_says_how_to_raise_it() {
        let mut e = LimitExceeded {
            limit: "max_frames",
            max: 10,
            found: 11,
            path: "clips.walk.frames".into(),
            file_may_raise: true,
            ceiling: false,
        };
        let s = e.to_string();
        assert!(
            s.starts_with("clips.walk.frames: 11 frames, above the limit max_frames = 10"),
            "{s}"
        );
        assert!(s.contains("\"limits\": {\"max_frames\": N}"), "{s}");
        e.file_may_raise = false;
        assert!(e.to_string().contains("does not let a file raise"));
        e.limit = "max_file_bytes";
        assert!(e.to_string().contains("--max-file-mb"));
        e.limit = "max_frames";
        e.ceiling = true;
        e.path = "limits.max_frames".into();
        let s = e.to_string();
        assert!(
            s.starts_with("limits.max_frames: 11 asks for more frames than the hard ceiling of 10"),
            "{s}"
        );
    }
}
