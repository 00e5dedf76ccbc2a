//! The physics core: model data, kinematics, statics, analyses and reports.
//!
//! Imports nothing of wgpu, egui or winit; builds and tests with
//! `--no-default-features`. Its modules form layers that import one way,
//! bottom to top (ARCHITECTURE.md §Layers, checked by `tests/layers.rs`):
//! ids, options, rng and linalg → wrap geometry → errors → model and couplings →
//! kinematics → muscle paths → statics (criteria, QP) → analyses
//! (capacity, strength, validity, sweep, sensitivity, Table 1) → report →
//! the model interface (`models`).

pub mod capacity;
pub mod chain;
pub mod coupling;
pub mod criterion;
pub mod error;
pub mod ids;
pub mod kinematics;
pub mod linalg;
pub mod model;
pub mod models;
pub mod muscle;
pub mod options;
pub mod qp;
pub mod report;
pub mod rng;
pub mod sensitivity;
pub mod statics;
pub mod strength;
pub mod sweep;
pub mod table1;
pub mod validity;
pub mod wrap;

pub use error::{InputError, ModelError};
pub use ids::{Angle, AngleRange};
pub use kinematics::{Kinematics, Pose};
pub use model::Model;
pub use options::{Criterion, SolveOptions};
pub use statics::{Helmet, Loads, Solution, Status};
