//! The extension module `toonbend._toonbend`, which the Python package `toonbend` re-exports:
//! [`Rig`](rig::PyRig), [`Pose`](rig::PyPose), [`ClipBends`](clip::PyClipBends) and
//! [`RealtimeBender`](bender::PyRealtimeBender), built on `toonbend-embed` like the C ABI, so
//! that both give the same bends, pixels and messages.
//!
//! Conventions: angles are radians, as in the Rust API; arrays come back as numpy arrays when
//! numpy can be imported, as lists (and bytes for pixels) otherwise; the long calls (a clip's
//! solve, a render) release the GIL.

mod bender;
mod clip;
mod convert;
mod options;
mod rig;

use pyo3::create_exception;
use pyo3::exceptions::{PyException, PyNotImplementedError, PyOSError, PyValueError};
use pyo3::prelude::*;
use toonbend_embed::{Error, ErrorKind};

create_exception!(
    toonbend,
    ToonbendError,
    PyException,
    "The base of toonbend's own exceptions."
);
create_exception!(
    toonbend,
    RigError,
    ToonbendError,
    "The rig is not a valid toonbend/1 file: the message names the file and the place, as the command line prints it."
);
create_exception!(
    toonbend,
    RenderError,
    ToonbendError,
    "A frame could not be rendered."
);

/// The Python exception of a failed call: `RigError` for a bad rig, `OSError` for a file that
/// cannot be read, `ValueError` for an argument or buffer out of range.
pub(crate) fn raise(e: Error) -> PyErr {
    match e.kind {
        ErrorKind::Io => PyOSError::new_err(e.message),
        ErrorKind::Rig => RigError::new_err(e.message),
        ErrorKind::Argument | ErrorKind::Buffer => PyValueError::new_err(e.message),
        ErrorKind::Render => RenderError::new_err(e.message),
        ErrorKind::Unsupported => PyNotImplementedError::new_err(e.message),
    }
}

/// Whether arrays come back as numpy arrays (when numpy imports) or as lists. For tests of
/// the list form where numpy is installed.
#[pyfunction]
fn _use_numpy(enabled: bool) {
    convert::use_numpy(enabled);
}

#[pymodule]
fn _toonbend(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("ToonbendError", py.get_type::<ToonbendError>())?;
    m.add("RigError", py.get_type::<RigError>())?;
    m.add("RenderError", py.get_type::<RenderError>())?;
    m.add_class::<rig::PyRig>()?;
    m.add_class::<rig::PyPose>()?;
    m.add_class::<clip::PyClipBends>()?;
    m.add_class::<bender::PyRealtimeBender>()?;
    m.add_function(wrap_pyfunction!(_use_numpy, m)?)?;
    Ok(())
}
