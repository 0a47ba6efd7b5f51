//! Collecting semantic problems while a file is converted, so that one run reports many.

use super::{Issue, MAX_LISTED_ISSUES, Problem, RigError};

/// The problems found so far: the first [`MAX_LISTED_ISSUES`] in full, then only a count
/// (so that a file with a million bad keys costs neither a million messages nor a million
/// "did you mean" searches).
#[derive(Default)]
pub(super) struct Issues {
    list: Vec<Issue>,
    omitted: usize,
    /// What the issues pushed now belong to, by name: `bone "shin_l"`.
    pub subject: Option<String>,
}

impl Issues {
    /// Whether further issues are only counted.
    pub fn full(&self) -> bool {
        self.list.len() >= MAX_LISTED_ISSUES
    }

    pub fn push(&mut self, path: impl Into<String>, problem: Problem) {
        if self.full() {
            self.omitted += 1;
            return;
        }
        self.list.push(Issue {
            path: path.into(),
            subject: self.subject.clone(),
            problem,
        });
    }

    /// Checks that `value` is finite; pushes an issue and returns `false` if not.
    pub fn finite(&mut self, path: impl Into<String>, what: &'static str, value: f32) -> bool {
        if value.is_finite() {
            true
        } else {
            self.push(path, Problem::NotFinite { what, value });
            false
        }
    }

    /// Checks that `value` is finite and `ok`; `expected` says the range in words.
    pub fn range(&mut self, path: &str, what: &'static str, value: f32, ok: bool, expected: &'static str) {
        if !self.finite(path, what, value) {
            return;
        }
        if !ok {
            self.push(
                path,
                Problem::OutOfRange {
                    what,
                    expected,
                    value: f64::from(value),
                },
            );
        }
    }

    /// Checks a coordinate, an offset or an angle in degrees: finite, at most
    /// [`MAX_COORD`](crate::rig2d::ranges::MAX_COORD) in magnitude.
    pub fn coordinate(&mut self, path: &str, what: &'static str, value: f32) {
        self.range(
            path,
            what,
            value,
            value.abs() <= crate::rig2d::ranges::MAX_COORD,
            "from -1000000 to 1000000",
        );
    }

    /// Checks a size: above 0 and at most [`MAX_COORD`](crate::rig2d::ranges::MAX_COORD).
    pub fn size(&mut self, path: &str, what: &'static str, value: f32) {
        self.range(
            path,
            what,
            value,
            value > 0.0 && value <= crate::rig2d::ranges::MAX_COORD,
            "greater than 0 and at most 1000000",
        );
    }

    /// `Ok` when nothing was found, else every issue listed (and a count of the rest).
    pub fn into_result(mut self) -> Result<(), RigError> {
        if self.list.is_empty() {
            return Ok(());
        }
        if self.omitted > 0 {
            self.list.push(Issue {
                path: String::new(),
                subject: None,
                problem: Problem::More { count: self.omitted },
            });
        }
        Err(RigError::Invalid(self.list))
    }
}
