//! Why a call failed: a kind for the foreign side to branch on, and a message for a person.

use std::fmt;

/// What kind of failure an [`Error`] is. The C ABI returns each as a status code, Python
/// raises each as an exception class.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ErrorKind {
    /// A file could not be read (missing, a directory, unreadable, too large).
    Io,
    /// The rig is not a valid `toonbend/1` file; the message names the file and the place.
    Rig,
    /// An argument is out of its range: an unknown word, bone or clip, a number or index out
    /// of range, text that is not UTF-8.
    Argument,
    /// A buffer of the wrong length.
    Buffer,
    /// A frame could not be rendered.
    Render,
    /// The build leaves the feature out (rendering without `render`).
    Unsupported,
}

/// A failed call: its kind and its message.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Error {
    /// What kind of failure.
    pub kind: ErrorKind,
    /// What went wrong and where, for a person.
    pub message: String,
}

/// A result with an [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    /// An error of `kind` with `message`.
    #[must_use]
    pub fn new(kind: ErrorKind, message: impl Into<String>) -> Error {
        Error {
            kind,
            message: message.into(),
        }
    }

    /// An argument out of its range.
    #[must_use]
    pub fn argument(message: impl Into<String>) -> Error {
        Error::new(ErrorKind::Argument, message)
    }

    /// `Ok` when the buffer `what` holds `expected` items, else a [`ErrorKind::Buffer`] error
    /// naming both lengths.
    ///
    /// # Errors
    /// When `found != expected`.
    pub fn check_len(what: &str, expected: usize, found: usize, items: &str) -> Result<()> {
        if found == expected {
            Ok(())
        } else {
            Err(Error::new(
                ErrorKind::Buffer,
                format!("{what}: expected {expected} {items}, found {found}"),
            ))
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Error {}
