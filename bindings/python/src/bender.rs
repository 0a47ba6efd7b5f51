//! `toonbend.RealtimeBender`: the bends tick by tick, fed a `Pose` or raw joints and `dt`.

use glam::Vec2;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use toonbend_embed::Bender;

use crate::convert::{floats_in, list_out, points_in, points_out};
use crate::options::Options;
use crate::raise;
use crate::rig::{PyPose, PyRig, bone_arg};

/// The bends of one character tick by tick, as a game loop needs them: each `update` takes
/// the tick's pose and the seconds since the last tick, and measures motion from the previous
/// tick. Used by one thread at a time.
#[pyclass(module = "toonbend", name = "RealtimeBender")]
pub(crate) struct PyRealtimeBender {
    bender: Bender,
    joints: Vec<[Vec2; 2]>,
    numbers: Vec<f32>,
    bends: Vec<f32>,
}

#[pymethods]
impl PyRealtimeBender {
    /// A bender for `rig`. Options: `smoothing` (`"spring"` by default, `"spring:HALF_LIFE_S"`,
    /// `"paper"` one tick late, `"none"`; `"gaussian"` looks ahead and is refused), `b_max`,
    /// `v_max`, `hyper_blend`, `curve`, `motion_space`, as for `Rig.solve`.
    #[new]
    #[pyo3(signature = (rig, **options))]
    fn new(rig: &PyRig, options: Option<&Bound<'_, PyDict>>) -> PyResult<PyRealtimeBender> {
        let options = Options::read(options)?
            .words()
            .realtime_options()
            .map_err(raise)?;
        let bender = Bender::new(rig.rig.clone(), options).map_err(raise)?;
        let bones = rig.rig.bones().len();
        Ok(PyRealtimeBender {
            bends: vec![0.0; bender.bones().len()],
            bender,
            joints: Vec::with_capacity(bones),
            numbers: Vec::with_capacity(4 * bones),
        })
    }

    /// The bendable bones' names: the order of the bends `update` returns.
    #[getter]
    fn bones(&self) -> Vec<String> {
        let rig = self.bender.rig();
        self.bender
            .bones()
            .iter()
            .map(|&b| rig.bone(b).name().to_string())
            .collect()
    }

    /// Ticks between a pose and its bends: 1 with `"paper"` smoothing, else 0.
    #[getter]
    fn latency(&self) -> u32 {
        self.bender.inner().latency()
    }

    /// A tick, `dt` seconds after the last (`dt <= 0` measures no motion): `pose` is a `Pose`
    /// (`Rig.sample`), or every bone's start and end joint (`(bones, 2, 2)`, as an array or
    /// nested sequences). Returns the bends, radians, one per bendable bone, as a list of
    /// floats (a list, not a numpy array: making an array would cost more than the tick).
    fn update(&mut self, py: Python<'_>, pose: &Bound<'_, PyAny>, dt: f32) -> PyResult<Py<PyAny>> {
        if let Ok(pose) = pose.extract::<PyRef<'_, PyPose>>() {
            self.bender
                .update_pose(&pose.pose.bones, dt, &mut self.bends)
                .map_err(raise)?;
        } else {
            self.numbers.clear();
            floats_in(pose, &mut self.numbers)?;
            if !self.numbers.len().is_multiple_of(4) {
                return Err(PyValueError::new_err(format!(
                    "joints: expected 4 numbers per bone (start x, y, end x, y), found {}",
                    self.numbers.len()
                )));
            }
            self.joints.clear();
            self.joints.extend(
                self.numbers
                    .chunks_exact(4)
                    .map(|j| [Vec2::new(j[0], j[1]), Vec2::new(j[2], j[3])]),
            );
            self.bender
                .update_joints(&self.joints, dt, &mut self.bends)
                .map_err(raise)?;
        }
        list_out(py, &self.bends)
    }

    /// Forgets the past: the next tick is a first one. For a cut or a teleport.
    fn reset(&mut self) {
        self.bender.reset();
    }

    /// Bone-local points of `bone` (name or index) to world through its arc as of the last
    /// bends: an `(n, 2)` float32 array, or a list of `[x, y]`. `ValueError` before the first
    /// tick.
    fn deform(
        &mut self,
        py: Python<'_>,
        bone: &Bound<'_, PyAny>,
        points: &Bound<'_, PyAny>,
    ) -> PyResult<Py<PyAny>> {
        let bone = bone_arg(self.bender.rig(), bone)?;
        let local = points_in(points, &mut self.numbers)?;
        let mut world = vec![Vec2::ZERO; local.len()];
        self.bender.deform(bone, &local, &mut world).map_err(raise)?;
        points_out(py, &world)
    }
}
