//! Why a Spine file cannot be imported: the place in the file (a JSON path such as
//! `animations.walk.bones.thigh.rotate[2].curve`) and what is wrong there.

use std::fmt;

/// A Spine skeleton that cannot be read or posed, with the place in its file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SpineError {
    /// Where in the file: a JSON path (`bones[3].parent`), or a line and column for text
    /// that is not JSON; empty when the fault is the whole file's.
    pub place: String,
    /// What is wrong there.
    pub message: String,
}

impl SpineError {
    /// An error at `place`.
    pub fn at(place: impl Into<String>, message: impl Into<String>) -> SpineError {
        SpineError {
            place: place.into(),
            message: message.into(),
        }
    }
}

impl fmt::Display for SpineError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.place.is_empty() {
            f.write_str(&self.message)
        } else {
            write!(f, "{}: {}", self.place, self.message)
        }
    }
}

impl std::error::Error for SpineError {}
