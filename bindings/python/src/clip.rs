//! `toonbend.ClipBends`: a clip's solved bends, as a table and through any frame's arcs.

use glam::Vec2;
use pyo3::prelude::*;
use toonbend_embed::SolvedClip;

use crate::convert::{floats_out, points_in, points_out};
use crate::raise;
use crate::rig::bone_arg;

/// A clip's solved bends, from `Rig.clip_bends`. Immutable, and safe to share between threads.
#[pyclass(module = "toonbend", name = "ClipBends", frozen)]
pub(crate) struct PyClipBends {
    pub(crate) solved: SolvedClip,
}

#[pymethods]
impl PyClipBends {
    /// Frames solved: the clip's length.
    #[getter]
    fn frames(&self) -> usize {
        self.solved.frames()
    }

    /// The bendable bones' names: the columns of `table`.
    #[getter]
    fn bones(&self) -> Vec<String> {
        let rig = self.solved.rig();
        self.solved
            .bones()
            .iter()
            .map(|&b| rig.bone(b).name().to_string())
            .collect()
    }

    /// Every drawn bend, radians: a float32 array `(frames, len(bones))`, or a list of rows.
    pub(crate) fn table(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let mut flat = vec![0.0f32; self.solved.frames() * self.solved.bones().len()];
        self.solved.copy_into(&mut flat).map_err(raise)?;
        floats_out(py, &flat, &[self.solved.frames(), self.solved.bones().len()])
    }

    /// Bone-local points of `bone` (name or index; x along the bone from its start joint, y
    /// across, setup units) to world on `frame`, bent as the renderer bends them: an `(n, 2)`
    /// float32 array, or a list of `[x, y]`.
    fn deform(
        &self,
        py: Python<'_>,
        frame: usize,
        bone: &Bound<'_, PyAny>,
        points: &Bound<'_, PyAny>,
    ) -> PyResult<Py<PyAny>> {
        let bone = bone_arg(self.solved.rig(), bone)?;
        let local = points_in(points, &mut Vec::new())?;
        let mut world = vec![Vec2::ZERO; local.len()];
        self.solved
            .deform(frame, bone, &local, &mut world)
            .map_err(raise)?;
        points_out(py, &world)
    }

    fn __repr__(&self) -> String {
        format!(
            "<toonbend.ClipBends {} frames x {} bones>",
            self.solved.frames(),
            self.solved.bones().len()
        )
    }
}
