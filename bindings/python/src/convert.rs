//! Arrays between Python and Rust: numbers in from numpy arrays or nested sequences, and out
//! as numpy arrays (over a bytearray the module fills) or lists when numpy is absent.

use std::sync::atomic::{AtomicBool, Ordering};

use glam::Vec2;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyByteArray, PyBytes, PyList};

static NUMPY: PyOnceLock<Option<Py<PyModule>>> = PyOnceLock::new();
static NUMPY_ENABLED: AtomicBool = AtomicBool::new(true);

pub(crate) fn use_numpy(enabled: bool) {
    NUMPY_ENABLED.store(enabled, Ordering::Relaxed);
}

/// numpy, if it imports (looked for once) and is not switched off.
fn numpy(py: Python<'_>) -> Option<&Bound<'_, PyModule>> {
    if !NUMPY_ENABLED.load(Ordering::Relaxed) {
        return None;
    }
    NUMPY
        .get_or_init(py, || py.import("numpy").ok().map(Bound::unbind))
        .as_ref()
        .map(|m| m.bind(py))
}

/// `values` as a float32 array of `shape` (numpy), or nested lists of floats.
pub(crate) fn floats_out(py: Python<'_>, values: &[f32], shape: &[usize]) -> PyResult<Py<PyAny>> {
    if let Some(np) = numpy(py) {
        let bytes = PyByteArray::new_with(py, values.len() * 4, |buf| {
            for (chunk, v) in buf.chunks_exact_mut(4).zip(values) {
                chunk.copy_from_slice(&v.to_ne_bytes());
            }
            Ok(())
        })?;
        let array = np.call_method1("frombuffer", (bytes, np.getattr("float32")?))?;
        return Ok(array.call_method1("reshape", (shape.to_vec(),))?.unbind());
    }
    nested(py, values, shape)
}

fn nested(py: Python<'_>, values: &[f32], shape: &[usize]) -> PyResult<Py<PyAny>> {
    match shape {
        [] | [_] => Ok(PyList::new(py, values)?.into_any().unbind()),
        [_, rest @ ..] => {
            let step: usize = rest.iter().product();
            let rows = values
                .chunks(step.max(1))
                .map(|row| nested(py, row, rest))
                .collect::<PyResult<Vec<_>>>()?;
            Ok(PyList::new(py, rows)?.into_any().unbind())
        }
    }
}

/// RGBA bytes of `height x width` pixels as a numpy `uint8` array `(height, width, 4)`, or
/// `bytes`.
pub(crate) fn pixels_out(py: Python<'_>, rgba: &[u8], (width, height): (u32, u32)) -> PyResult<Py<PyAny>> {
    if let Some(np) = numpy(py) {
        let bytes = PyByteArray::new(py, rgba);
        let array = np.call_method1("frombuffer", (bytes, np.getattr("uint8")?))?;
        let shape = (height as usize, width as usize, 4usize);
        return Ok(array.call_method1("reshape", (shape,))?.unbind());
    }
    Ok(PyBytes::new(py, rgba).into_any().unbind())
}

/// Every number of `values`, flattened, as f32, appended to `out`: a numpy array (any shape,
/// any real dtype) or nested sequences of numbers.
pub(crate) fn floats_in(values: &Bound<'_, PyAny>, out: &mut Vec<f32>) -> PyResult<()> {
    if values.hasattr("dtype")? && values.hasattr("tobytes")? {
        let py = values.py();
        let np = py.import("numpy")?;
        let contiguous = np.call_method1("ascontiguousarray", (values, "<f4"))?;
        let bytes = contiguous.call_method0("tobytes")?;
        let bytes = bytes.cast::<PyBytes>()?.as_bytes();
        out.extend(
            bytes
                .chunks_exact(4)
                .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]])),
        );
        return Ok(());
    }
    if let Ok(v) = values.extract::<f64>() {
        out.push(v as f32);
        return Ok(());
    }
    for item in values.try_iter()? {
        floats_in(&item?, out)?;
    }
    Ok(())
}

/// Points `(x, y)`: an `(n, 2)` array or a sequence of pairs.
pub(crate) fn points_in(values: &Bound<'_, PyAny>, scratch: &mut Vec<f32>) -> PyResult<Vec<Vec2>> {
    scratch.clear();
    floats_in(values, scratch)?;
    if scratch.len() % 2 != 0 {
        return Err(PyValueError::new_err(format!(
            "points: expected pairs (x, y), found {} numbers",
            scratch.len()
        )));
    }
    Ok(scratch.chunks_exact(2).map(|p| Vec2::new(p[0], p[1])).collect())
}

/// Points out: an `(n, 2)` float32 array, or a list of `[x, y]`.
pub(crate) fn points_out(py: Python<'_>, points: &[Vec2]) -> PyResult<Py<PyAny>> {
    let flat: Vec<f32> = points.iter().flat_map(|p| [p.x, p.y]).collect();
    floats_out(py, &flat, &[points.len(), 2])
}
