//! `Model.simulate`: a chain model's forward dynamics under a scenario or
//! a pulse on T1 — the core's `MotionSpec`, as `neckload simulate`'s flags
//! make it — returned as the JSON of `simulate --json`.

use numpy::{PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::prelude::*;

use neckload::core::chain::motion_spec::MotionSpec;
use neckload::core::chain::pulse::parse_pulse_csv;
use neckload::core::chain::run::run_motion;
use neckload::core::models::{Chain, NeckModel};
use neckload::core::report::motion::motion_json;

/// `Model.simulate`'s keywords (the wrapper passes every key).
#[derive(FromPyObject)]
#[pyo3(from_item_all)]
pub struct SimulateArg<'py> {
    pub scenario: Option<String>,
    pub half_sine: Option<(f64, f64)>,
    /// Rows of (t_s, forward_g[, up_g[, t1_extension_rad_s2]]).
    pub pulse: Option<PyReadonlyArray2<'py, f64>>,
    /// A pulse file's path (read by the CLI's reader: FILE:LINE errors).
    pub pulse_file: Option<std::path::PathBuf>,
    pub start: Option<String>,
    pub excitation: Option<f64>,
    pub helmet: Option<f64>,
    pub duration: Option<f64>,
    pub dt_out: f64,
    pub damping: bool,
    pub limits: bool,
    pub limit_stiffness: Option<f64>,
    pub restraint: Option<(f64, f64)>,
}

/// A pulse array as the pulse file it stands for, read by the file's
/// reader (the same checks; "pulse row I" in its errors).
fn pulse_samples(
    a: &PyReadonlyArray2<'_, f64>,
) -> Result<Vec<neckload::core::chain::pulse::PulseSample>, String> {
    const HEADERS: [&str; 3] = [
        "t_s,forward_g",
        "t_s,forward_g,up_g",
        "t_s,forward_g,up_g,t1_extension_rad_s2",
    ];
    let cols = a.shape()[1];
    let header = cols.checked_sub(2).and_then(|i| HEADERS.get(i)).ok_or_else(|| {
        format!("the pulse has {cols} columns: give N × 2, 3 or 4 (t_s, forward_g, up_g, t1_extension_rad_s2)")
    })?;
    let mut text = format!("{header}\n");
    for row in a.as_array().rows() {
        let cells: Vec<String> = row.iter().map(|v| format!("{v:?}")).collect();
        text += &cells.join(",");
        text.push('\n');
    }
    // Line 1 is the header: line L is row L − 2.
    parse_pulse_csv(&text, "pulse (line 2 is row 0)")
}

/// Runs the simulation; the error is the core's message.
pub fn simulate(
    py: Python<'_>,
    model: &dyn NeckModel,
    arg: SimulateArg<'_>,
) -> Result<String, String> {
    let chain = model
        .as_any()
        .downcast_ref::<Chain>()
        .ok_or("simulate takes a chain model: Model.builtin(\"hyoid12\") or \"ninebody\"")?;
    let pulse = match (&arg.pulse, &arg.pulse_file) {
        (Some(a), _) => Some(pulse_samples(a)?),
        (None, Some(p)) => {
            let text = std::fs::read_to_string(p)
                .map_err(|e| format!("cannot read the pulse file {}: {e}", p.display()))?;
            Some(parse_pulse_csv(&text, &p.display().to_string())?)
        }
        (None, None) => None,
    };
    let spec = MotionSpec {
        scenario: arg.scenario,
        half_sine: arg.half_sine,
        pulse,
        start: arg.start,
        excitation: arg.excitation,
        helmet_kg: arg.helmet,
        duration_s: arg.duration,
        dt_out_s: arg.dt_out,
        damping: arg.damping,
        limits: arg.limits,
        limit_stiffness_nm_per_deg: arg.limit_stiffness,
        restraint_mm: arg.restraint,
    };
    let request = spec.request()?;
    py.detach(|| run_motion(&chain.model, request).map(|run| motion_json(&chain.model, &run)))
}
