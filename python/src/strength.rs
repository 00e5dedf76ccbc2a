//! `Model.strength` and `Model.strength_batch`: the 1991 model's neck
//! strength as a dynamometer measures it (docs/validation.md §Strength) —
//! one posture as the JSON of `neckload strength --json`, or many at once
//! as arrays of the six principal strengths, on every core with the GIL
//! released.

use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

use neckload::core::kinematics::Pose;
use neckload::core::model::Model;
use neckload::core::models::{snijders_loads, snijders_options, NeckModel, Request, Snijders1991};
use neckload::core::options::{SolveOptions, Stress};
use neckload::core::report::strength::to_json;
use neckload::core::strength::{sphere, Principal, Push, StrengthSetup, Study, MAX_DIRECTIONS};

/// `Model.strength`'s own keywords (the wrapper passes every key).
#[derive(FromPyObject)]
#[pyo3(from_item_all)]
pub struct StrengthArg {
    pub directions: usize,
    /// A pad on the head (mm, head coordinates), or a pure moment.
    pub pad: Option<[f64; 3]>,
    pub stress: u32,
}

/// The 1991 model behind `model`, or what to use instead.
fn lumped(model: &dyn NeckModel) -> Result<&Model, String> {
    model
        .as_any()
        .downcast_ref::<Snijders1991>()
        .map(|s| &s.model)
        .ok_or_else(|| format!("strength in Python takes the 1991 model (Model.builtin(\"snijders1991\")); {}'s strength is `neckload --model-name {} strength` (text), for now", model.name(), model.name()))
}

/// The solve options and push of a request and the strength's keywords.
fn setup_parts(
    model: &Model,
    request: &Request,
    arg: &StrengthArg,
) -> Result<(SolveOptions, Push), String> {
    let stress = Stress::from_n_per_cm2(arg.stress).ok_or_else(|| {
        format!(
            "stress {}: give 50 (0.5 MPa, 003 Table B2) or 46 (002 §4.2) N/cm²",
            arg.stress
        )
    })?;
    if arg.directions > MAX_DIRECTIONS {
        return Err(format!(
            "directions {}: give at most {MAX_DIRECTIONS}",
            arg.directions
        ));
    }
    let options = SolveOptions {
        stress,
        ..snijders_options(model, &request.options)?
    };
    let push = match arg.pad {
        None => Push::Moment,
        Some(p) => Push::Pad {
            head_mm: glam::DVec3::from_array(p),
        },
    };
    Ok((options, push))
}

fn pose_of(request: &Request) -> Pose {
    let [b, a, g] = request.head_deg;
    Pose::from_deg(b, a, g)
}

/// One posture's strength: the JSON of `neckload strength --json`.
pub fn strength_json(
    model: &dyn NeckModel,
    request: &Request,
    arg: &StrengthArg,
) -> Result<String, String> {
    let m = lumped(model)?;
    let (options, push) = setup_parts(m, request, arg)?;
    let loads = snijders_loads(m, &request.loads)?;
    let setup = StrengthSetup::new(m, pose_of(request), loads, &options, push)
        .map_err(|e| e.to_string())?;
    let study = Study::run(&setup, &sphere(arg.directions));
    serde_json::to_string_pretty(&to_json(&study)).map_err(|e| e.to_string())
}

/// One row's six principal strengths (NaN where there is none) and the
/// step index of the joint that limits each (−1: none, the chain).
type PrincipalRow = (Vec<f64>, Vec<i32>);

/// Every row's [`PrincipalRow`].
fn principal_rows(
    m: &Model,
    rows: &[Request],
    arg: &StrengthArg,
) -> Result<Vec<PrincipalRow>, String> {
    rows.par_iter()
        .enumerate()
        .map(|(i, r)| {
            let at = |e: String| format!("row {i}: {e}");
            let (options, push) = setup_parts(m, r, arg).map_err(at)?;
            let loads = snijders_loads(m, &r.loads).map_err(at)?;
            let setup = StrengthSetup::new(m, pose_of(r), loads, &options, push)
                .map_err(|e| at(e.to_string()))?;
            let study = Study::run(&setup, &[]);
            Ok(study
                .principal
                .iter()
                .map(|d| {
                    let s = d.chain.as_ref().map_or(f64::NAN, |h| h.push);
                    let j = d.limiting_joint.map_or(-1, |j| j.0 as i32);
                    (s, j)
                })
                .unzip())
        })
        .collect()
}

/// `Model._strength_batch`: a dict of arrays.
pub fn strength_batch<'py>(
    py: Python<'py>,
    model: &dyn NeckModel,
    rows: Vec<Request>,
    arg: StrengthArg,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyDict>> {
    let to_py = |e: String| pyo3::exceptions::PyValueError::new_err(e);
    let m = lumped(model).map_err(to_py)?;
    let n = rows.len();
    let run = || principal_rows(m, &rows, &arg);
    let out = py
        .detach(|| crate::batch::on_threads(threads, run).and_then(|r| r))
        .map_err(to_py)?;
    let (strength, limited): (Vec<Vec<f64>>, Vec<Vec<i32>>) = out.into_iter().unzip();
    let d = PyDict::new(py);
    let names: Vec<&str> = Principal::ALL.iter().map(|p| p.label()).collect();
    d.set_item("directions", names)?;
    d.set_item("unit", if arg.pad.is_some() { "N" } else { "N·m" })?;
    let flat: Vec<f64> = strength.into_iter().flatten().collect();
    d.set_item("strength", PyArray1::from_vec(py, flat).reshape([n, 6])?)?;
    let flat: Vec<i32> = limited.into_iter().flatten().collect();
    d.set_item(
        "limited_at_step",
        PyArray1::from_vec(py, flat).reshape([n, 6])?,
    )?;
    let steps: Vec<&str> = m.steps.iter().map(|s| s.reaction.name.as_str()).collect();
    d.set_item("steps", steps)?;
    Ok(d)
}
