//! Arrays between Python and Rust: numbers in from numpy arrays or nested sequences, and out
//! as numpy arrays (over a bytearray the module fills) or lists when numpy is absent.

use std::sync::atomic::{AtomicBool, Ordering};

use glam::Vec2;
use pyo3::exceptions::PyValueError;
use pyo3::intern;
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyByteArray, PyBytes, PyFloat, PyInt, PyList, PyTuple};

static NUMPY: PyOnceLock<Option<Numpy>> = PyOnceLock::new();
static NUMPY_ENABLED: AtomicBool = AtomicBool::new(true);

pub(crate) fn use_numpy(enabled: bool) {
    NUMPY_ENABLED.store(enabled, Ordering::Relaxed);
}

/// What the module calls of numpy, looked up once.
struct Numpy {
    frombuffer: Py<PyAny>,
    float32: Py<PyAny>,
    uint8: Py<PyAny>,
}

/// numpy, if it imports (looked for once) and is not switched off.
fn numpy(py: Python<'_>) -> Option<&Numpy> {
    if !NUMPY_ENABLED.load(Ordering::Relaxed) {
        return None;
    }
    NUMPY
        .get_or_init(py, || {
            let np = py.import("numpy").ok()?;
            let get = |name: &str| np.getattr(name).ok().map(Bound::unbind);
            Some(Numpy {
                frombuffer: get("frombuffer")?,
                float32: get("float32")?,
                uint8: get("uint8")?,
            })
        })
        .as_ref()
}

/// `values` as a list of floats: cheaper than a numpy array for a handful of values (a
/// tick's bends), where making the array would cost more than the tick.
pub(crate) fn list_out(py: Python<'_>, values: &[f32]) -> PyResult<Py<PyAny>> {
    Ok(PyList::new(py, values)?.into_any().unbind())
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
        let array = np.frombuffer.bind(py).call1((bytes, np.float32.bind(py)))?;
        if shape.len() == 1 {
            return Ok(array.unbind());
        }
        return Ok(array
            .call_method1(intern!(py, "reshape"), (shape.to_vec(),))?
            .unbind());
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
        let array = np.frombuffer.bind(py).call1((bytes, np.uint8.bind(py)))?;
        let shape = (height as usize, width as usize, 4usize);
        return Ok(array.call_method1("reshape", (shape,))?.unbind());
    }
    Ok(PyBytes::new(py, rgba).into_any().unbind())
}

/// Every number of `values`, flattened, as f32, appended to `out`: a numpy array (any shape,
/// any real dtype) or nested lists and tuples of numbers. Lists and floats are tried first,
/// and a float32 or float64 array is read from its bytes, since a tick reads this every call.
pub(crate) fn floats_in(values: &Bound<'_, PyAny>, out: &mut Vec<f32>) -> PyResult<()> {
    if let Ok(list) = values.cast::<PyList>() {
        return list.iter().try_for_each(|item| floats_in(&item, out));
    }
    if let Ok(tuple) = values.cast::<PyTuple>() {
        return tuple.iter().try_for_each(|item| floats_in(&item, out));
    }
    if let Ok(number) = values.cast::<PyFloat>() {
        out.push(number.value() as f32);
        return Ok(());
    }
    if let Ok(number) = values.cast::<PyInt>() {
        out.push(number.extract::<f64>()? as f32);
        return Ok(());
    }
    let py = values.py();
    if let Ok(dtype) = values.getattr(intern!(py, "dtype")) {
        // The dtype's name with its byte order, as "<f4": native float32 and float64 are read
        // from their bytes, anything else converted to float32 first.
        let (f32_name, f64_name) = if cfg!(target_endian = "little") {
            (intern!(py, "<f4"), intern!(py, "<f8"))
        } else {
            (intern!(py, ">f4"), intern!(py, ">f8"))
        };
        let name = dtype.getattr(intern!(py, "str"))?;
        let (array, wide) = if name.eq(f32_name)? {
            (values.clone(), false)
        } else if name.eq(f64_name)? {
            (values.clone(), true)
        } else {
            let np = py.import("numpy")?;
            (np.call_method1("ascontiguousarray", (values, f32_name))?, false)
        };
        // `tobytes` writes the elements in C order whatever the array's strides.
        let bytes = array.call_method0(intern!(py, "tobytes"))?;
        let bytes = bytes.cast::<PyBytes>()?.as_bytes();
        if wide {
            out.extend(
                bytes
                    .chunks_exact(8)
                    .map(|c| f64::from_ne_bytes([c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]]) as f32),
            );
        } else {
            out.extend(
                bytes
                    .chunks_exact(4)
                    .map(|c| f32::from_ne_bytes([c[0], c[1], c[2], c[3]])),
            );
        }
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
    if !scratch.len().is_multiple_of(2) {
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
