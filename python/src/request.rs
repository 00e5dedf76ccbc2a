//! A solve's request from the Python side's keyword arguments: the loads
//! and options as dictionaries (the wrapper in `neckload/__init__.py`
//! always passes every key), checked by the core as the CLI's are.

use glam::DVec3;
use pyo3::prelude::*;

use neckload::core::chain::statics::FibreForce;
use neckload::core::models::{Request, RequestLoads, RequestOptions};
use neckload::core::options::{Criterion, ForceLength};
use neckload::core::wrap::PathMode;

/// The loads of one solve (`Model.solve`'s keywords).
#[derive(FromPyObject, Clone)]
#[pyo3(from_item_all)]
pub struct LoadsArg {
    pub gx: f64,
    pub gy: f64,
    pub gz: f64,
    pub head_weight: Option<f64>,
    pub helmet: Option<f64>,
    pub helmet_com: Option<[f64; 3]>,
    pub segment_weights: bool,
}

impl LoadsArg {
    pub fn request_loads(&self) -> RequestLoads {
        RequestLoads {
            head_weight_n: self.head_weight,
            acceleration_g: DVec3::new(self.gx, self.gy, self.gz),
            helmet_mass_kg: self.helmet,
            helmet_com_mm: self.helmet_com.map(DVec3::from_array),
            segment_weights: self.segment_weights,
        }
    }
}

/// How to solve (`Model.solve`'s option keywords; `None`: the model's own).
#[derive(FromPyObject, Clone)]
#[pyo3(from_item_all)]
pub struct OptionsArg {
    pub criterion: Option<String>,
    pub paths: Option<String>,
    pub muscle_curve: Option<String>,
    pub bounded: bool,
    pub passive: bool,
    pub fibre_force: Option<String>,
}

/// `name` read by `parse`, or an error listing what it may be.
fn named<T>(
    what: &str,
    name: &Option<String>,
    parse: fn(&str) -> Option<T>,
    choices: &str,
) -> Result<Option<T>, String> {
    match name {
        None => Ok(None),
        Some(n) => parse(n)
            .map(Some)
            .ok_or_else(|| format!("{what} {n:?}: choose one of {choices}")),
    }
}

impl OptionsArg {
    /// The core's options.
    ///
    /// Returns: them, or which name is not known, with the choices.
    pub fn request_options(&self) -> Result<RequestOptions, String> {
        let fibre_force = named(
            "fibre_force",
            &self.fibre_force,
            FibreForce::parse,
            "opensim, along-tendon",
        )?;
        Ok(RequestOptions {
            criterion: named(
                "criterion",
                &self.criterion,
                Criterion::parse,
                "paper, min-joint-force, min-stress2, min-max-activation",
            )?,
            paths: named("paths", &self.paths, PathMode::parse, "paper, wrapped")?,
            muscle_curve: named(
                "muscle_curve",
                &self.muscle_curve,
                ForceLength::parse,
                "thelen, 003",
            )?,
            bounded: self.bounded,
            passive: self.passive,
            fibre_force: fibre_force.unwrap_or_default(),
        })
    }
}

/// A whole request: head angles (degrees), a chain's coordinates by name
/// (degrees), the loads and the options.
pub fn request(
    head_deg: [f64; 3],
    coordinates_deg: Vec<(String, f64)>,
    loads: &LoadsArg,
    options: RequestOptions,
) -> Request {
    Request {
        head_deg,
        coordinates_deg,
        loads: loads.request_loads(),
        options,
    }
}
