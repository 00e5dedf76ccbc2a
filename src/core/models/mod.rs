//! One way in for every model: the [`NeckModel`] interface that the CLI,
//! the app's model switch, links and the JS API use, whatever the model,
//! and the [`Registry`] of models by name and of model files by kind.
//!
//! A model knows its name, label and postures (the head angles β, α, γ
//! and, for a chain, its own coordinates), solves a [`Request`] into a
//! [`ModelSolution`] that knows its JSON, text and CSV row, and sweeps one
//! head angle (a default built on solve). The two shipped models implement
//! it in `snijders.rs` and `chain.rs`; a third is one more `impl` and one
//! [`Registry::register`] call (ARCHITECTURE.md §Where a change goes).
//!
//! Layer: the model interface (above the report, which it prints
//! through; below scene and the shells).

mod chain;
mod registry;
mod snijders;

pub use chain::{chain_coordinates, chain_criterion, chain_loads, chain_options, Chain};
pub use registry::{file_kind, Entry, FileKind, Registry};
pub use snijders::{snijders_loads, snijders_options, Snijders1991};

use glam::DVec3;

use super::chain::statics::FibreForce;
use super::ids::Angle;
use super::options::{Criterion, ForceLength};
use super::sweep::SweepSpec;
use super::wrap::PathMode;

/// One head angle's range, or one of a chain's coordinates, in degrees.
#[derive(Debug, Clone, PartialEq)]
pub struct CoordinateInfo {
    pub name: String,
    pub label: String,
    pub min_deg: f64,
    pub max_deg: f64,
}

/// The loads of a request, as the CLI's flags give them (a model refuses
/// what it does not take, naming the flag).
#[derive(Debug, Clone, PartialEq)]
pub struct RequestLoads {
    /// The head's weight, N (`--head-weight`); none: the model's own.
    pub head_weight_n: Option<f64>,
    /// The acceleration in G (x ventral, y left, z cranial; 1 G of gravity
    /// is `(0, 0, 1)`).
    pub acceleration_g: DVec3,
    /// A helmet's mass, kg, and its centre of mass in the model's head
    /// frame, mm (none: the model's default point).
    pub helmet_mass_kg: Option<f64>,
    pub helmet_com_mm: Option<DVec3>,
    /// The 1991 model: add the vertebrae's weights (001 Table 4.1).
    pub segment_weights: bool,
}

impl Default for RequestLoads {
    fn default() -> RequestLoads {
        RequestLoads {
            head_weight_n: None,
            acceleration_g: DVec3::Z,
            helmet_mass_kg: None,
            helmet_com_mm: None,
            segment_weights: false,
        }
    }
}

/// How to solve, apart from the loads: each `None` is the model's own
/// default.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RequestOptions {
    pub criterion: Option<Criterion>,
    pub paths: Option<PathMode>,
    pub muscle_curve: Option<ForceLength>,
    pub bounded: bool,
    /// A chain's passive fibre force beside the active force.
    pub passive: bool,
    /// A chain's force at full activation (OpenSim's, or along the tendon).
    pub fibre_force: FibreForce,
}

/// A posture, its loads and the options: what every model is asked.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Request {
    /// β, α, γ in degrees (flexion +, lateral flexion + left, rotation +
    /// left).
    pub head_deg: [f64; 3],
    /// A chain's own coordinates set after the head angles are split over
    /// them: (name, degrees).
    pub coordinates_deg: Vec<(String, f64)>,
    pub loads: RequestLoads,
    pub options: RequestOptions,
}

/// A model's muscles and framed joints by name: the columns of
/// [`SolutionNumbers`] (the Python package's batch arrays).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ForceNames {
    pub muscles: Vec<String>,
    /// The joints whose load has a frame (the 1991 model's `FN`, `FK`,
    /// `FR`; a chain's `C7-T1` … `C1-C0`).
    pub joints: Vec<String>,
}

/// A solved posture's forces as numbers, in the orders of
/// [`NeckModel::force_names`]: the same values as its JSON's
/// (`forces[].value_n` or `muscles[].force_n`, and `joint_load`).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SolutionNumbers {
    /// Every muscle's force, N (NaN where its step was not solved).
    pub muscle_force_n: Vec<f64>,
    /// Every muscle's force at full activation in this pose, N: the 1991
    /// model's `capacity[].capacity_n` (NaN for a muscle without a
    /// cross-section), a chain's `full_activation_force_n`. Force over it
    /// is the share of its strength a muscle uses.
    pub muscle_capacity_n: Vec<f64>,
    /// Every framed joint's load: [compression, AP shear, lateral shear],
    /// N, as `joint_load` (NaN where its step was not solved).
    pub joint_load_n: Vec<[f64; 3]>,
}

/// A solved posture: what the reports print.
pub trait ModelSolution {
    /// Its forces as numbers (the JSON's values, without the document).
    /// Natively only, as the next three: the Python package's and the
    /// CLI's; the web build leaves them out (docs/ci.md §Web build size).
    #[cfg(not(target_arch = "wasm32"))]
    fn numbers(&self) -> SolutionNumbers;
    /// The smallest multiple of the muscles' capacities that holds the
    /// posture, whatever the criterion (the JSON's
    /// `validity.capacity_factor`; a linear programme): muscles `s` times
    /// as strong hold it when this is at most `s`. None where the model
    /// has no such measure (the chain models: their statics bounds every
    /// activation by 1 itself) or none holds it.
    #[cfg(not(target_arch = "wasm32"))]
    fn capacity_factor(&self) -> Option<f64> {
        None
    }
    /// The JSON document (docs/json.md), pretty-printed as `solve --json`
    /// prints it (the fields in the model's own order).
    fn json(&self) -> Result<String, String>;
    /// The text table `neckload solve` prints.
    fn text(&self) -> String;
    /// Its row of the sweep CSV (no newline).
    fn csv_row(&self) -> String;
    /// Whether the muscles hold the posture (false: the row says why).
    fn is_ok(&self) -> bool;
}

/// A sweep's CSV and how many of its poses failed.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepTable {
    pub csv: String,
    pub poses: usize,
    pub failed: usize,
    /// What a failed pose is, in the sentence "N poses (K …)".
    pub failed_means: &'static str,
}

/// A model of the neck, as every shell sees it.
pub trait NeckModel: Send + Sync {
    /// The name in `--model-name` and `#model=`.
    fn name(&self) -> &str;
    /// A label for people, e.g. "HYOID 1.2 (Mortensen et al. 2018)".
    fn label(&self) -> String;
    /// The range of a head angle, degrees.
    fn head_range_deg(&self, angle: Angle) -> (f64, f64);
    /// The model's own coordinates (the head angles for a model without
    /// others).
    fn coordinates(&self) -> Vec<CoordinateInfo>;
    /// Solves one request. Bad input is an error naming what to change; a
    /// posture beyond the muscles is a solution that says so, or an error
    /// where the model has no such document.
    fn solve<'m>(&'m self, request: &Request) -> Result<Box<dyn ModelSolution + 'm>, String>;
    /// Solves one request, a posture beyond the muscles kept as a solution
    /// that says so (`is_ok` false; its JSON's `status` is not `ok`): only
    /// bad input is the error. The default is `solve`.
    #[cfg(not(target_arch = "wasm32"))]
    fn solve_keeping<'m>(
        &'m self,
        request: &Request,
    ) -> Result<Box<dyn ModelSolution + 'm>, String> {
        self.solve(request)
    }
    /// The names of [`ModelSolution::numbers`]'s columns.
    #[cfg(not(target_arch = "wasm32"))]
    fn force_names(&self) -> ForceNames;
    /// The sweep CSV's header line (no newline).
    fn csv_header(&self) -> String;
    /// One pose's sweep row and whether the muscles hold it. The default
    /// is `solve`'s row; a model whose `solve` refuses a pose beyond the
    /// muscles gives that pose a row of its own here.
    fn sweep_row(&self, request: &Request) -> Result<(String, bool), String> {
        let s = self.solve(request)?;
        Ok((s.csv_row(), s.is_ok()))
    }
    /// Steps `angle` over `from_deg..=to_deg` (none: its range) by
    /// `step_deg`, the rest of `request` held: a row per pose
    /// ([`Self::sweep_row`]).
    fn sweep(
        &self,
        request: &Request,
        angle: Angle,
        from_to_deg: (Option<f64>, Option<f64>),
        step_deg: f64,
    ) -> Result<SweepTable, String> {
        let values = sweep_values(self, angle, from_to_deg, step_deg)?;
        let mut csv = self.csv_header() + "\n";
        let mut failed = 0;
        for v in &values {
            let mut r = request.clone();
            r.head_deg[angle.index()] = *v;
            let (row, ok) = self.sweep_row(&r)?;
            failed += usize::from(!ok);
            csv += &row;
            csv.push('\n');
        }
        Ok(SweepTable {
            csv,
            poses: values.len(),
            failed,
            failed_means: "beyond the model's strength",
        })
    }
    /// For the commands and views of one model: the model itself.
    fn as_any(&self) -> &dyn std::any::Any;
}

/// The values a sweep steps through, its range's ends where none is given.
pub fn sweep_values<M: NeckModel + ?Sized>(
    model: &M,
    angle: Angle,
    (from, to): (Option<f64>, Option<f64>),
    step_deg: f64,
) -> Result<Vec<f64>, String> {
    let (lo, hi) = model.head_range_deg(angle);
    SweepSpec {
        angle,
        from_deg: from.unwrap_or(lo),
        to_deg: to.unwrap_or(hi),
        step_deg,
    }
    .values_deg()
    .map_err(|e| e.to_string())
}
