//! The Python package's native module, `neckload._neckload`: a model of
//! the registry (built-in or from a file's text), its solve, batch solve,
//! sweep and simulation, through the core's one model interface
//! (`neckload::core::models::NeckModel`). The Python side
//! (`python/neckload/__init__.py`) wraps the JSON documents in result
//! objects; every number is the core's.
//!
//! Errors: bad input is a `ValueError` with the core's message (the same
//! words as the CLI's); a posture beyond the muscles is a result whose
//! `status` says so, not an error.

mod batch;
mod request;
mod simulate;
mod strength;

use pyo3::exceptions::{PyOSError, PyValueError};
use pyo3::prelude::*;

use neckload::core::models::{NeckModel, Registry};

/// Where a model came from: what a pickle carries to rebuild it.
#[derive(Clone)]
enum Source {
    Builtin(String),
    Text { text: String, origin: String },
}

/// A neck model: built in (`Model.builtin("hyoid12")`) or read from a
/// model file (`Model.from_file(path)`).
#[pyclass(module = "neckload._neckload", frozen)]
pub struct Model {
    model: Box<dyn NeckModel>,
    source: Source,
}

fn value_error(e: String) -> PyErr {
    PyValueError::new_err(e)
}

impl Model {
    fn build(source: Source) -> PyResult<Model> {
        let registry = Registry::builtin();
        let model = match &source {
            Source::Builtin(name) => registry.build(name),
            Source::Text { text, origin } => registry.load(text, origin),
        }
        .map_err(value_error)?;
        Ok(Model { model, source })
    }
}

#[pymethods]
impl Model {
    /// A built-in model by name: "snijders1991", "hyoid12" or "ninebody".
    #[staticmethod]
    fn builtin(name: &str) -> PyResult<Model> {
        Model::build(Source::Builtin(name.to_string()))
    }

    /// A model read from a model file's text; `origin` names it in errors
    /// (FILE:LINE:COL).
    #[staticmethod]
    #[pyo3(signature = (text, origin = "<text>"))]
    fn from_text(text: String, origin: &str) -> PyResult<Model> {
        Model::build(Source::Text {
            text,
            origin: origin.to_string(),
        })
    }

    /// A model read from a model file (`.toml`, of kind lumped or chain).
    #[staticmethod]
    fn from_file(path: std::path::PathBuf) -> PyResult<Model> {
        let text = std::fs::read_to_string(&path).map_err(|e| {
            PyOSError::new_err(format!(
                "cannot read the model file {}: {e}",
                path.display()
            ))
        })?;
        Model::from_text(text, &path.display().to_string())
    }

    /// The names of the built-in models.
    #[staticmethod]
    fn builtin_names() -> Vec<String> {
        Registry::builtin()
            .names()
            .into_iter()
            .map(String::from)
            .collect()
    }

    /// The name in `--model-name` ("file:PATH" for a file).
    #[getter]
    fn name(&self) -> String {
        self.model.name().to_string()
    }

    /// A label for people.
    #[getter]
    fn label(&self) -> String {
        self.model.label()
    }

    /// The model's coordinates: (name, label, min_deg, max_deg) each (the
    /// head angles β, α, γ for the 1991 model).
    #[getter]
    fn coordinates(&self) -> Vec<(String, String, f64, f64)> {
        self.model
            .coordinates()
            .into_iter()
            .map(|c| (c.name, c.label, c.min_deg, c.max_deg))
            .collect()
    }

    /// The head angles' ranges, degrees: {"beta": (min, max), …}.
    #[getter]
    fn head_ranges_deg(&self) -> Vec<(String, (f64, f64))> {
        neckload::core::ids::Angle::ALL
            .iter()
            .map(|&a| (a.name().to_string(), self.model.head_range_deg(a)))
            .collect()
    }

    /// The muscles, in the order of a batch's `muscle_force_n` columns.
    #[getter]
    fn muscles(&self) -> Vec<String> {
        self.model.force_names().muscles
    }

    /// The framed joints, in the order of a batch's `joint_load_n` rows.
    #[getter]
    fn joints(&self) -> Vec<String> {
        self.model.force_names().joints
    }

    /// Pickling: the model's source (a built-in name or the file's text).
    fn __reduce__(&self, py: Python<'_>) -> PyResult<(Py<PyAny>, Py<PyAny>)> {
        let module = py.import("neckload._neckload")?;
        let class = module.getattr("Model")?;
        Ok(match &self.source {
            Source::Builtin(name) => (
                class.getattr("builtin")?.unbind(),
                (name.clone(),).into_pyobject(py)?.into_any().unbind(),
            ),
            Source::Text { text, origin } => (
                class.getattr("from_text")?.unbind(),
                (text.clone(), origin.clone())
                    .into_pyobject(py)?
                    .into_any()
                    .unbind(),
            ),
        })
    }

    /// One posture: the JSON document of `neckload solve --json`
    /// (docs/json.md). Angles and coordinates in degrees.
    #[pyo3(signature = (head_deg, coordinates_deg, loads, options))]
    fn _solve(
        &self,
        py: Python<'_>,
        head_deg: [f64; 3],
        coordinates_deg: Vec<(String, f64)>,
        loads: request::LoadsArg,
        options: request::OptionsArg,
    ) -> PyResult<String> {
        let o = options.request_options().map_err(value_error)?;
        let r = request::request(head_deg, coordinates_deg, &loads, o);
        py.detach(|| self.model.solve_keeping(&r).and_then(|s| s.json()))
            .map_err(value_error)
    }

    /// Many postures: a dict of arrays (see `neckload.Model.solve_batch`).
    #[pyo3(signature = (angles, coordinates, loads, options, run))]
    fn _solve_batch<'py>(
        &self,
        py: Python<'py>,
        angles: Option<numpy::PyReadonlyArray2<'py, f64>>,
        coordinates: Option<numpy::PyReadonlyArray2<'py, f64>>,
        loads: batch::BatchLoads<'py>,
        options: request::OptionsArg,
        run: batch::BatchRun,
    ) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
        let o = options.request_options().map_err(value_error)?;
        let postures =
            batch::postures(self.model.as_ref(), angles, coordinates).map_err(value_error)?;
        batch::solve_batch(py, self.model.as_ref(), postures, loads, o, run)
    }

    /// One head angle stepped over its range: (the sweep CSV, poses,
    /// failed poses).
    #[pyo3(signature = (angle, start, stop, step, head_deg, loads, options))]
    #[allow(clippy::too_many_arguments)] // One per keyword of `Model.sweep`.
    fn _sweep(
        &self,
        py: Python<'_>,
        angle: &str,
        start: Option<f64>,
        stop: Option<f64>,
        step: f64,
        head_deg: [f64; 3],
        loads: request::LoadsArg,
        options: request::OptionsArg,
    ) -> PyResult<(String, usize, usize)> {
        let a = neckload::core::ids::Angle::parse(angle)
            .ok_or_else(|| value_error(format!("angle {angle:?}: choose beta, alpha or gamma")))?;
        let o = options.request_options().map_err(value_error)?;
        let r = request::request(head_deg, Vec::new(), &loads, o);
        let t = py
            .detach(|| self.model.sweep(&r, a, (start, stop), step))
            .map_err(value_error)?;
        Ok((t.csv, t.poses, t.failed))
    }

    /// The 1991 model's strength at one posture: the JSON of `neckload
    /// strength --json`.
    #[pyo3(signature = (head_deg, loads, options, arg))]
    fn _strength(
        &self,
        py: Python<'_>,
        head_deg: [f64; 3],
        loads: request::LoadsArg,
        options: request::OptionsArg,
        arg: strength::StrengthArg,
    ) -> PyResult<String> {
        let o = options.request_options().map_err(value_error)?;
        let r = request::request(head_deg, Vec::new(), &loads, o);
        py.detach(|| strength::strength_json(self.model.as_ref(), &r, &arg))
            .map_err(value_error)
    }

    /// The 1991 model's six principal strengths at many postures.
    #[pyo3(signature = (angles, loads, options, arg, threads))]
    fn _strength_batch<'py>(
        &self,
        py: Python<'py>,
        angles: numpy::PyReadonlyArray2<'py, f64>,
        loads: batch::BatchLoads<'py>,
        options: request::OptionsArg,
        arg: strength::StrengthArg,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
        let o = options.request_options().map_err(value_error)?;
        let model = self.model.as_ref();
        let postures = batch::postures(model, Some(angles), None).map_err(value_error)?;
        let rows = batch::requests(model, &postures, &loads, o).map_err(value_error)?;
        strength::strength_batch(py, model, rows, arg, threads)
    }

    /// A chain model's simulation: the JSON of `neckload simulate --json`.
    fn _simulate(&self, py: Python<'_>, arg: simulate::SimulateArg<'_>) -> PyResult<String> {
        simulate::simulate(py, self.model.as_ref(), arg).map_err(value_error)
    }

    fn __repr__(&self) -> String {
        format!("Model({:?}: {})", self.model.name(), self.model.label())
    }
}

#[pymodule]
fn _neckload(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Model>()?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
