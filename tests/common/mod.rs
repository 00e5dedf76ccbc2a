//! Shared test helpers: a seeded random generator and the tolerances.
#![allow(dead_code)]

use neckload::core::{Angle, Helmet, Loads, Model, Pose};

/// Equilibrium tolerance for forces, N (the 1e-6).
pub const FORCE_TOL_N: f64 = 1e-6;
/// Equilibrium tolerance for moments, N·mm (the 1e-6).
pub const MOMENT_TOL_NMM: f64 = 1e-6;

/// Tolerances against OpenSim 4.6's reference data (tests/reference/hyoid).
pub mod tol {
    /// One pose solved twice by different routes (a sweep's warm-started
    /// path cache, one solve alone), relative: the last bits may differ.
    pub const SAME_SOLVE_REL: f64 = 1e-12;
    /// A muscle's force at full activation, relative to its maximum
    /// isometric force (OpenSim prints 17 digits; our expression is its own).
    pub const OPENSIM_FORCE_REL: f64 = 1e-9;
    /// An activation from static optimisation: OpenSim's optimiser
    /// converges to its own tolerance and prints 8 decimals.
    pub const OPENSIM_ACTIVATION: f64 = 2e-7;
    /// A curve (force–length, passive) or a generalised force against
    /// OpenSim's, where both compute the same expression (measured: 1e-14).
    pub const OPENSIM_SAME_EXPRESSION: f64 = 1e-9;
    /// The passive fibre force–length curve and force against OpenSim's
    /// (one closed form; measured: 2e-14 of F_max).
    pub const OPENSIM_PASSIVE: f64 = 1e-12;
    /// A chain's coordinates in balance after static optimisation with
    /// Σ activation² (the solver stops at 1e-9 N·m), N·m.
    pub const CHAIN_BALANCE_NM: f64 = 1e-8;
    /// The same for the other criteria (an LP first, then a QP), N·m.
    pub const CHAIN_CRITERION_BALANCE_NM: f64 = 1e-7;
    /// An activation within its bounds (the box QP keeps them exactly).
    pub const ACTIVATION_BOUND: f64 = 1e-12;
    /// The same after min–max activation's LP.
    pub const ACTIVATION_BOUND_LP: f64 = 1e-9;
    /// A kinetic energy by central differences of the placements against
    /// the mass matrix's, relative.
    pub const CENTRAL_DIFFERENCE_REL: f64 = 1e-8;
    /// The acceleration of a pose the static optimisation balances (to
    /// 1e-9 N·m), rad/s².
    pub const BALANCED_ACCELERATION_RAD_S2: f64 = 1e-4;
    /// Energy drift of the undamped passive chain over the test's RK4 run,
    /// relative to the largest kinetic energy reached.
    pub const ENERGY_DRIFT_REL: f64 = 1e-6;
    /// Two integrators of one simulation (Dormand–Prince to 1e-7, RK4 at
    /// 0.1 ms), degrees of any coordinate (OpenSim's check is 0.1°).
    pub const INTEGRATORS_AGREE_DEG: f64 = 1e-3;
    /// A coordinate of a forward simulation against OpenSim's own, degrees
    /// (issue 28 asks 0.1°; measured 8.7e-7° with the muscles off).
    pub const OPENSIM_MOTION_DEG: f64 = 1e-4;
    /// NIC from a trajectory's positions alone (second differences at a
    /// 0.5 ms output step) against NIC from its velocities, relative to
    /// its largest value.
    pub const NIC_BY_POSITIONS_REL: f64 = 1e-3;
    /// A derivative by central differences against the closed form, N·m.
    pub const CENTRAL_DIFFERENCE_NM: f64 = 1e-6;
}

/// The project's seeded generator (`neckload::core::rng`, SplitMix64),
/// with helpers for random poses and loads.
pub struct Rng(neckload::core::rng::SplitMix64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(neckload::core::rng::SplitMix64::new(seed))
    }
    pub fn next_u64(&mut self) -> u64 {
        self.0.next_u64()
    }
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        self.0.unit()
    }
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n.max(1) as u64) as usize
    }
    /// A pose anywhere in the model's ranges, ends included now and then.
    pub fn pose(&mut self, model: &Model) -> Pose {
        let mut deg = [0.0; 3];
        for a in Angle::ALL {
            let r = model.range(a);
            deg[a.index()] = match self.below(10) {
                0 => r.min_deg,
                1 => r.max_deg,
                2 => 0.0,
                _ => self.range(r.min_deg, r.max_deg),
            };
        }
        Pose::from_deg(deg[0], deg[1], deg[2])
    }
    /// Plausible loads: head weight, acceleration up to 9 G in any direction
    /// (mostly +z), sometimes a helmet.
    pub fn loads(&mut self) -> Loads {
        let gz = self.range(-1.0, 9.0);
        let acc = glam::DVec3::new(self.range(-3.0, 3.0), self.range(-3.0, 3.0), gz);
        let helmet = (self.below(2) == 0).then(|| Helmet {
            mass_kg: self.range(0.0, 2.5),
            com_head_mm: glam::DVec3::new(
                self.range(40.0, 120.0),
                self.range(-20.0, 20.0),
                self.range(150.0, 230.0),
            ),
        });
        Loads {
            head_weight_n: self.range(30.0, 60.0),
            acceleration_g: acc,
            helmet,
            segment_weights: false,
        }
    }
}

/// The built-in model as shipped (its file's defaults: wrapped paths).
pub fn shipped() -> Model {
    Model::builtin().expect("the built-in model loads")
}

/// The built-in model with straight lines of action, as in the paper.
pub fn straight() -> Model {
    Model::builtin()
        .expect("the built-in model loads")
        .with_paths(neckload::core::wrap::PathMode::Paper)
}

/// The built-in model with its muscles wrapped over its wrap surfaces.
pub fn wrapped() -> Model {
    Model::builtin()
        .expect("the built-in model loads")
        .with_paths(neckload::core::wrap::PathMode::Wrapped)
}

/// One of the OpenSim 4.6 reference files of `tests/reference/hyoid/`
/// (`make_reference.py` beside them writes them), parsed.
pub fn hyoid_reference(file: &str) -> serde_json::Value {
    reference_json(&format!("hyoid/{file}"))
}

/// A reference file of `tests/reference/` (`DIR/FILE.json`, written by
/// the script beside it), parsed.
pub fn reference_json(file: &str) -> serde_json::Value {
    let path = format!("{}/tests/reference/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The CLI's exit code, stdout and stderr for a reference's recorded
/// arguments (a JSON array of strings) followed by `more`.
pub fn neckload_with(recorded: &serde_json::Value, more: &[&str]) -> (i32, String, String) {
    let mut args: Vec<&str> = recorded
        .as_array()
        .expect("the recorded arguments")
        .iter()
        .map(|a| a.as_str().expect("an argument"))
        .collect();
    args.extend_from_slice(more);
    neckload(&args)
}

/// A JSON number.
pub fn num(v: &serde_json::Value) -> f64 {
    v.as_f64().expect("a number")
}

/// Runs the `neckload` binary with `args`: (exit code, stdout, stderr).
pub fn neckload(args: &[&str]) -> (i32, String, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_neckload"))
        .args(args)
        .output()
        .expect("the binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// The built-in HYOID 1.2 model.
pub fn hyoid() -> neckload::core::chain::model::ChainModel {
    neckload::core::chain::model::ChainModel::hyoid12().unwrap_or_else(|e| panic!("{e}"))
}

/// A reference pose's independent coordinates (tests/reference/hyoid/*.json,
/// by name) in the model's order.
pub fn hyoid_q(
    model: &neckload::core::chain::model::ChainModel,
    pose: &serde_json::Value,
) -> Vec<f64> {
    model
        .coordinates
        .iter()
        .map(|c| {
            pose["coordinates"][&c.name]
                .as_f64()
                .expect("a coordinate value")
        })
        .collect()
}

/// A chain solution's largest imbalance over its coordinates: the
/// coordinate and Σ muscles + gravity + bushings there (N·m).
pub fn worst_imbalance_nm(s: &neckload::core::chain::statics::ChainSolution) -> (usize, f64) {
    (0..s.gravity_nm.len())
        .map(|k| {
            let muscles: f64 = s
                .paths
                .moment_arm_mm
                .iter()
                .zip(&s.force_n)
                .map(|(arms, f)| arms[k] / 1000.0 * f)
                .sum();
            (k, muscles + s.gravity_nm[k] + s.bushing_nm[k])
        })
        .fold(
            (0, 0.0),
            |w, (k, t)| if t.abs() > w.1.abs() { (k, t) } else { w },
        )
}
