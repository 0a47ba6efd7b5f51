//! Every entry's guard: a panic caught before it can cross into C, an error turned into its
//! status code, and the message kept per thread for `toonbend_last_error`.

use std::cell::RefCell;
use std::ffi::{CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};

use toonbend_embed::{Error, ErrorKind};

use crate::{
    TOONBEND_ERROR_ARGUMENT, TOONBEND_ERROR_BUFFER, TOONBEND_ERROR_IO, TOONBEND_ERROR_NULL,
    TOONBEND_ERROR_PANIC, TOONBEND_ERROR_RENDER, TOONBEND_ERROR_RIG, TOONBEND_ERROR_UNSUPPORTED, TOONBEND_OK,
    ToonbendStatus,
};

/// Why a call failed, with the code it returns.
#[derive(Debug)]
pub(crate) struct Failure {
    pub code: ToonbendStatus,
    pub message: String,
}

impl Failure {
    /// A NULL where `what` must be given.
    pub fn null(what: &str) -> Failure {
        Failure {
            code: TOONBEND_ERROR_NULL,
            message: format!("{what} is NULL"),
        }
    }

    /// An argument out of its range.
    pub fn argument(message: impl Into<String>) -> Failure {
        Failure::from(Error::argument(message))
    }
}

impl From<Error> for Failure {
    fn from(e: Error) -> Failure {
        let code = match e.kind {
            ErrorKind::Io => TOONBEND_ERROR_IO,
            ErrorKind::Rig => TOONBEND_ERROR_RIG,
            ErrorKind::Argument => TOONBEND_ERROR_ARGUMENT,
            ErrorKind::Buffer => TOONBEND_ERROR_BUFFER,
            ErrorKind::Render => TOONBEND_ERROR_RENDER,
            ErrorKind::Unsupported => TOONBEND_ERROR_UNSUPPORTED,
        };
        Failure {
            code,
            message: e.message,
        }
    }
}

thread_local! {
    static LAST_ERROR: RefCell<CString> = RefCell::new(CString::default());
}

/// Runs `call`, returning [`TOONBEND_OK`] or its failure's code (a panic's too), and keeping
/// the failure's message for [`last_error`]. A success leaves the last message as it was, and
/// allocates nothing.
pub(crate) fn status(call: impl FnOnce() -> Result<(), Failure>) -> ToonbendStatus {
    let failure = match catch_unwind(AssertUnwindSafe(call)) {
        Ok(Ok(())) => return TOONBEND_OK,
        Ok(Err(failure)) => failure,
        Err(panic) => Failure {
            code: TOONBEND_ERROR_PANIC,
            message: format!(
                "internal error, caught at the C boundary: {}",
                panic_text(&*panic)
            ),
        },
    };
    remember(&failure.message);
    failure.code
}

/// Runs a call that cannot fail but for a panic, returning `fallback` if it panics.
pub(crate) fn value<T>(fallback: T, call: impl FnOnce() -> T) -> T {
    catch_unwind(AssertUnwindSafe(call)).unwrap_or_else(|panic| {
        remember(&format!(
            "internal error, caught at the C boundary: {}",
            panic_text(&*panic)
        ));
        fallback
    })
}

/// The message of the last failure on this thread, valid until the next one.
pub(crate) fn last_error() -> *const c_char {
    LAST_ERROR
        .try_with(|m| m.borrow().as_ptr())
        .unwrap_or(c"".as_ptr())
}

fn remember(message: &str) {
    // A message never has a NUL inside; should one come, C would see it cut there.
    let text = CString::new(message.replace('\0', " ")).unwrap_or_default();
    let _ = LAST_ERROR.try_with(|m| *m.borrow_mut() = text);
}

fn panic_text(panic: &(dyn std::any::Any + Send)) -> &str {
    panic
        .downcast_ref::<&str>()
        .copied()
        .or_else(|| panic.downcast_ref::<String>().map(String::as_str))
        .unwrap_or("a panic")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_becomes_a_code_and_a_message() {
        let code = status(|| panic!("the bend broke"));
        assert_eq!(code, TOONBEND_ERROR_PANIC);
        // SAFETY: last_error gives a NUL-terminated string owned by this thread.
        let message = unsafe { std::ffi::CStr::from_ptr(last_error()) };
        assert!(message.to_str().unwrap().ends_with("the bend broke"));
        assert_eq!(value(7, || panic!("again")), 7);
    }

    #[test]
    fn a_failure_keeps_its_message_and_a_success_leaves_it() {
        assert_eq!(status(|| Err(Failure::null("rig"))), TOONBEND_ERROR_NULL);
        assert_eq!(status(|| Ok(())), TOONBEND_OK);
        // SAFETY: as above.
        let message = unsafe { std::ffi::CStr::from_ptr(last_error()) };
        assert_eq!(message.to_str().unwrap(), "rig is NULL");
    }
}
