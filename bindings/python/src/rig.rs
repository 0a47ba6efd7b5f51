//! `toonbend.Rig` (a loaded rig: its bones, clips and strokes, a clip's solve and a rendered
//! frame) and `toonbend.Pose` (every bone in world space on one frame).

use std::path::PathBuf;
use std::sync::Arc;

use glam::Vec2;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use toonbend::{BoneId, BonePose, ClipId, Limits, Pose, Rig, rig2d::YAxis};
use toonbend_embed::{SolvedClip, render, rig};

use crate::clip::PyClipBends;
use crate::convert::{floats_out, pixels_out, points_in, points_out};
use crate::options::Options;
use crate::raise;

/// A toonbend/1 rig, loaded and validated. Immutable, and safe to share between threads.
#[pyclass(module = "toonbend", name = "Rig", frozen)]
pub(crate) struct PyRig {
    pub(crate) rig: Arc<Rig>,
}

impl PyRig {
    /// The clip named, or the rig's first for `None`.
    pub(crate) fn clip(&self, name: Option<&str>) -> PyResult<ClipId> {
        rig::clip_named(&self.rig, name).map_err(raise)
    }
}

/// A bone given by name or by index in `Rig.bones`.
pub(crate) fn bone_arg(rig: &Rig, bone: &Bound<'_, PyAny>) -> PyResult<BoneId> {
    match bone.extract::<usize>() {
        Ok(index) => rig::bone_at(rig, index),
        Err(_) => rig::bone_named(rig, &bone.extract::<String>()?),
    }
    .map_err(raise)
}

#[pymethods]
impl PyRig {
    /// Loads the rig at `path`. Raises `RigError` for a file that is not a valid rig (the
    /// message names the file and the place, as the command line prints it), `OSError` for one
    /// that cannot be read.
    #[staticmethod]
    fn load(py: Python<'_>, path: PathBuf) -> PyResult<PyRig> {
        let loaded = py.detach(|| rig::load_path(&path, &Limits::default()));
        Ok(PyRig {
            rig: Arc::new(loaded.map_err(raise)?),
        })
    }

    /// Reads a rig from UTF-8 JSON `data` (bytes or str); `name` stands for the file in
    /// error messages.
    #[staticmethod]
    #[pyo3(signature = (data, name = "<bytes>"))]
    fn from_bytes(data: &Bound<'_, PyAny>, name: &str) -> PyResult<PyRig> {
        let bytes: Vec<u8> = match data.extract::<String>() {
            Ok(text) => text.into_bytes(),
            Err(_) => data.extract::<Vec<u8>>()?,
        };
        let loaded = rig::load_bytes(&bytes, name, &Limits::default()).map_err(raise)?;
        Ok(PyRig {
            rig: Arc::new(loaded),
        })
    }

    /// The rig's name, if it has one.
    #[getter]
    fn name(&self) -> Option<String> {
        self.rig.name().map(str::to_string)
    }

    /// Frames per second.
    #[getter]
    fn fps(&self) -> f32 {
        self.rig.fps()
    }

    /// Whether the rig's y axis points up (else down, as on a screen).
    #[getter]
    fn y_up(&self) -> bool {
        self.rig.y_axis() == YAxis::Up
    }

    /// Every bone's name, parents first: the index of a bone everywhere.
    #[getter]
    fn bones(&self) -> Vec<String> {
        self.rig.bones().iter().map(|b| b.name().to_string()).collect()
    }

    /// Each bone's parent's index in `bones`, or None for a root.
    #[getter]
    fn parents(&self) -> Vec<Option<usize>> {
        self.rig
            .bones()
            .iter()
            .map(|b| b.parent().map(BoneId::index))
            .collect()
    }

    /// The bones that bend, parents first: the columns of `solve` and of a bender's bends.
    #[getter]
    fn bendable_bones(&self) -> Vec<String> {
        self.rig
            .bendable_bones()
            .map(|b| self.rig.bone(b).name().to_string())
            .collect()
    }

    /// The clips' names.
    #[getter]
    fn clips(&self) -> Vec<String> {
        self.rig.clips().iter().map(|c| c.name().to_string()).collect()
    }

    /// The frames of `clip` (the first clip for None).
    #[pyo3(signature = (clip = None))]
    fn clip_frames(&self, clip: Option<&str>) -> PyResult<u32> {
        Ok(self.rig.clip(self.clip(clip)?).frames())
    }

    /// Whether `clip` (the first clip for None) loops.
    #[pyo3(signature = (clip = None))]
    fn clip_loops(&self, clip: Option<&str>) -> PyResult<bool> {
        Ok(self.rig.clip(self.clip(clip)?).looping())
    }

    /// Solves `clip` (the first clip for None) and returns every drawn bend, radians: a
    /// float32 array `(frames, len(bendable_bones))`, or a list of rows without numpy.
    /// Options: `b_max`, `v_max`, `hyper_blend` (radians; rig units per second), `smoothing`,
    /// `curve`, `motion_space` (the rig file's words, as `"spring:0.04"`), `causal`,
    /// `straight`, `sbend`, `bend_torso`. The GIL is released while it solves.
    #[pyo3(signature = (clip = None, **options))]
    fn solve(
        &self,
        py: Python<'_>,
        clip: Option<&str>,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Py<PyAny>> {
        self.clip_bends(py, clip, options)?.table(py)
    }

    /// As `solve`, keeping the solved clip: its bends, and bone-local points carried through
    /// any frame's arcs (`ClipBends.deform`).
    #[pyo3(signature = (clip = None, **options))]
    fn clip_bends(
        &self,
        py: Python<'_>,
        clip: Option<&str>,
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<PyClipBends> {
        let options = Options::read(options)?.words().solve_options().map_err(raise)?;
        let clip = self.clip(clip)?;
        let rig = self.rig.clone();
        let solved = py
            .detach(|| SolvedClip::new(rig, clip, &options))
            .map_err(raise)?;
        Ok(PyClipBends { solved })
    }

    /// Frame `frame` of `clip` drawn at `size` = (width, height), with the options of `solve`:
    /// RGBA8 pixels, rows from the top (premultiplied, which is straight RGBA where a pixel is
    /// opaque, as every pixel is over the default background), as a uint8 array
    /// `(height, width, 4)`, or `bytes` without numpy. The GIL is released while it draws.
    #[pyo3(signature = (clip, frame, size, **options))]
    fn render(
        &self,
        py: Python<'_>,
        clip: Option<&str>,
        frame: usize,
        size: (u32, u32),
        options: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Py<PyAny>> {
        let options = Options::read(options)?.words().solve_options().map_err(raise)?;
        let clip = self.clip(clip)?;
        let (width, height) = size;
        let len = (width as usize) * (height as usize) * 4;
        let mut rgba = Vec::new();
        rgba.try_reserve_exact(len)
            .map_err(|_| pyo3::exceptions::PyMemoryError::new_err(format!("{len} bytes of pixels")))?;
        rgba.resize(len, 0);
        let rig = &*self.rig;
        py.detach(|| render::render_frame(rig, clip, &options, frame, size, &mut rgba))
            .map_err(raise)?;
        pixels_out(py, &rgba, size)
    }

    /// The pose of `clip` at `frame` (fractional; a looping clip's later cycles keep
    /// travelling): what `RealtimeBender.update` takes.
    fn sample(&self, clip: Option<&str>, frame: f32) -> PyResult<PyPose> {
        let clip = self.clip(clip)?;
        Ok(PyPose {
            rig: self.rig.clone(),
            pose: toonbend::sample(&self.rig, Some(clip), frame),
        })
    }

    /// The pose the rig is drawn in, with no clip.
    fn setup_pose(&self) -> PyPose {
        PyPose {
            rig: self.rig.clone(),
            pose: toonbend::sample(&self.rig, None, 0.0),
        }
    }

    /// Every stroke, in file order: `{"name", "kind" ("limb", "shape" or "line"), "bones"}`.
    #[getter]
    fn strokes<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let strokes = PyList::empty(py);
        for s in self.rig.strokes() {
            let d = PyDict::new(py);
            d.set_item("name", s.name())?;
            d.set_item("kind", format!("{:?}", s.kind()).to_lowercase())?;
            let bones: Vec<&str> = s.bones().iter().map(|&b| self.rig.bone(b).name()).collect();
            d.set_item("bones", bones)?;
            strokes.append(d)?;
        }
        Ok(strokes)
    }

    /// The path of a stroke (by name or index), flattened to `tolerance` rig units in its
    /// bones' frames: a list of runs `{"closed": bool, "bones": [bone name per point],
    /// "points": [(x, y) per point]}`, each point in its bone's frame (x along the bone, y
    /// across), as `ClipBends.deform` and `RealtimeBender.deform` take them. With `spacing`,
    /// every line is cut into pieces at most that long, so that a straight limb has points to
    /// bend.
    #[pyo3(signature = (stroke, tolerance = 0.25, spacing = None))]
    fn stroke_runs<'py>(
        &self,
        py: Python<'py>,
        stroke: &Bound<'_, PyAny>,
        tolerance: f32,
        spacing: Option<f32>,
    ) -> PyResult<Bound<'py, PyList>> {
        let index = match stroke.extract::<usize>() {
            Ok(i) => i,
            Err(_) => {
                let name: String = stroke.extract()?;
                self.rig
                    .strokes()
                    .iter()
                    .position(|s| s.name() == name)
                    .ok_or_else(|| {
                        pyo3::exceptions::PyValueError::new_err(format!("unknown stroke \"{name}\""))
                    })?
            }
        };
        let runs = PyList::empty(py);
        for run in render::stroke_runs(&self.rig, index, tolerance, spacing).map_err(raise)? {
            let d = PyDict::new(py);
            d.set_item("closed", run.closed)?;
            let bones: Vec<&str> = run.points.iter().map(|(b, _)| self.rig.bone(*b).name()).collect();
            let points: Vec<(f32, f32)> = run.points.iter().map(|(_, p)| (p.x, p.y)).collect();
            d.set_item("bones", bones)?;
            d.set_item("points", points)?;
            runs.append(d)?;
        }
        Ok(runs)
    }

    fn __repr__(&self) -> String {
        format!(
            "<toonbend.Rig {:?}: {} bones, clips {:?}>",
            self.rig.name().unwrap_or(""),
            self.rig.bones().len(),
            self.clips()
        )
    }
}

/// Every bone of a rig in world space on one frame, from `Rig.sample` or `Rig.setup_pose`.
#[pyclass(module = "toonbend", name = "Pose", frozen)]
pub(crate) struct PyPose {
    pub(crate) rig: Arc<Rig>,
    pub(crate) pose: Pose,
}

#[pymethods]
impl PyPose {
    /// Each bone's start and end joint: a float32 array `(bones, 2, 2)`, or nested lists.
    fn joints(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let flat: Vec<f32> = self
            .pose
            .bones
            .iter()
            .flat_map(|b| [b.start.x, b.start.y, b.end.x, b.end.y])
            .collect();
        floats_out(py, &flat, &[self.pose.bones.len(), 2, 2])
    }

    /// Each bone's world angle (radians) and stretch: a float32 array `(bones, 2)`.
    fn angles(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let flat: Vec<f32> = self
            .pose
            .bones
            .iter()
            .flat_map(|b| [b.angle, b.stretch])
            .collect();
        floats_out(py, &flat, &[self.pose.bones.len(), 2])
    }

    /// Bone-local points of `bone` (name or index) to world, rigidly (unbent): an `(n, 2)`
    /// array or a list of `[x, y]`.
    fn to_world(
        &self,
        py: Python<'_>,
        bone: &Bound<'_, PyAny>,
        points: &Bound<'_, PyAny>,
    ) -> PyResult<Py<PyAny>> {
        self.map(py, bone, points, |pose, p| pose.to_world(p))
    }

    /// World points to the bone-local frame of `bone` (name or index), rigidly: the inverse
    /// of `to_world`.
    fn to_local(
        &self,
        py: Python<'_>,
        bone: &Bound<'_, PyAny>,
        points: &Bound<'_, PyAny>,
    ) -> PyResult<Py<PyAny>> {
        self.map(py, bone, points, |pose, p| {
            let axis = pose.axis();
            let d = Vec2::new(axis.x, -axis.y).rotate(p - pose.start);
            let stretch = if pose.stretch != 0.0 { pose.stretch } else { 1.0 };
            Vec2::new(d.x / stretch, d.y)
        })
    }
}

impl PyPose {
    /// `points` through `map` with the pose of `bone`.
    fn map(
        &self,
        py: Python<'_>,
        bone: &Bound<'_, PyAny>,
        points: &Bound<'_, PyAny>,
        map: impl Fn(&BonePose, Vec2) -> Vec2,
    ) -> PyResult<Py<PyAny>> {
        let pose = self.pose.bone(bone_arg(&self.rig, bone)?);
        let mapped: Vec<Vec2> = points_in(points, &mut Vec::new())?
            .into_iter()
            .map(|p| map(pose, p))
            .collect();
        points_out(py, &mapped)
    }
}
