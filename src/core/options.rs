//! Solver options, kept apart from the model (as MuJoCo keeps `mjOption`
//! apart from `mjModel`): which lines of action, which load-sharing
//! criterion, which maximum muscle stress.
//!
//! The model file may name its defaults (`paths = …`, `criterion = …`);
//! they are read into `Model::defaults` and never changed after the model
//! is built. Everything that solves takes a [`SolveOptions`].
//!
//! # Example
//! ```
//! use neckload::core::{Criterion, SolveOptions};
//! use neckload::core::wrap::PathMode;
//! let o = SolveOptions { paths: PathMode::Paper, ..SolveOptions::default() };
//! assert_eq!(o.criterion, Criterion::Paper);
//! ```

/// How the statics run: the options a user sets, not the model's data.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct SolveOptions {
    /// Which lines of action the statics use.
    pub paths: PathMode,
    /// How each step shares its load among its unknowns.
    pub criterion: Criterion,
    /// The maximum stress of muscle for the capacities.
    pub stress: Stress,
    /// The muscle's force–length curve of the capacities.
    pub force_length: ForceLength,
    /// Capacity-bounded: every criterion keeps each muscle between 0 and
    /// its capacity; a step that cannot is without a solution ("beyond the
    /// model's muscles", docs/model.md §Validity).
    pub bounded: bool,
}

impl SolveOptions {
    /// These options with `paths`.
    pub fn with_paths(self, paths: PathMode) -> SolveOptions {
        SolveOptions { paths, ..self }
    }

    /// These options with `criterion`.
    pub fn with_criterion(self, criterion: Criterion) -> SolveOptions {
        SolveOptions { criterion, ..self }
    }
}

/// Which lines of action the statics use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PathMode {
    /// Straight lines between the two points, as in the paper.
    Paper,
    /// Shortest paths over the model's wrap surfaces.
    #[default]
    Wrapped,
}

impl PathMode {
    pub const ALL: [PathMode; 2] = [PathMode::Paper, PathMode::Wrapped];

    pub fn name(self) -> &'static str {
        match self {
            PathMode::Paper => "paper",
            PathMode::Wrapped => "wrapped",
        }
    }

    pub fn parse(s: &str) -> Option<PathMode> {
        PathMode::ALL.into_iter().find(|m| m.name() == s)
    }
}

/// The criterion that shares a body's load among its unknowns.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Criterion {
    /// Every 3-subset, tension only, smallest joint reaction (§2.2).
    #[default]
    Paper,
    /// Smallest joint reaction over all non-negative muscle combinations.
    MinJointForce,
    /// Smallest sum of squared muscle stresses.
    MinStress2,
    /// Smallest largest activation (force over capacity).
    MinMaxActivation,
}

impl Criterion {
    pub const ALL: [Criterion; 4] = [
        Criterion::Paper,
        Criterion::MinJointForce,
        Criterion::MinStress2,
        Criterion::MinMaxActivation,
    ];

    /// The name on the command line and in the JSON.
    pub fn name(self) -> &'static str {
        match self {
            Criterion::Paper => "paper",
            Criterion::MinJointForce => "min-joint-force",
            Criterion::MinStress2 => "min-stress2",
            Criterion::MinMaxActivation => "min-max-activation",
        }
    }

    /// The name as shown to a reader.
    pub fn label(self) -> &'static str {
        match self {
            Criterion::Paper => "paper (§2.2)",
            Criterion::MinJointForce => "min joint force",
            Criterion::MinStress2 => "min Σ stress²",
            Criterion::MinMaxActivation => "min max activation",
        }
    }

    /// One sentence on what it does.
    pub fn description(self) -> &'static str {
        match self {
            Criterion::Paper => "the paper's rule (§2.2): every subset of three unknowns, muscles only pull, smallest joint reaction",
            Criterion::MinJointForce => "smallest joint reaction over all combinations of all muscles that only pull",
            Criterion::MinStress2 => "smallest sum of squared muscle stresses (force / cross-section), as OpenSim's static optimisation",
            Criterion::MinMaxActivation => "smallest largest activation (force / capacity), as AnyBody's min/max",
        }
    }

    /// Parses [`Criterion::name`] (also `min-stress²`).
    pub fn parse(s: &str) -> Option<Criterion> {
        let s = s.trim();
        Criterion::ALL
            .into_iter()
            .find(|c| c.name() == s)
            .or((s == "min-stress²").then_some(Criterion::MinStress2))
    }

    /// Whether the criterion needs every muscle's cross-section.
    pub fn needs_pcsa(self) -> bool {
        matches!(self, Criterion::MinStress2 | Criterion::MinMaxActivation)
    }
}

/// The force–length curve of a muscle's capacity (docs/model.md §Muscle
/// capacity).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ForceLength {
    /// Thelen's active curve (002 eq. 3.1), optimal at the neutral length,
    /// no passive force.
    #[default]
    Thelen,
    /// 003 Table B2's Hill muscle: optimal at 1.05 × the neutral (rest)
    /// length, plus the passive element (003 eq. B6, of 002 eq. 3.2's form)
    /// beyond the rest length.
    Table003,
}

impl ForceLength {
    pub const ALL: [ForceLength; 2] = [ForceLength::Thelen, ForceLength::Table003];

    /// The name on the command line, in links and in the JSON.
    pub fn name(self) -> &'static str {
        match self {
            ForceLength::Thelen => "thelen",
            ForceLength::Table003 => "003",
        }
    }

    /// A short name for a button.
    pub fn short_label(self) -> &'static str {
        match self {
            ForceLength::Thelen => "Thelen",
            ForceLength::Table003 => "003 + passive",
        }
    }

    /// One sentence on what it is.
    pub fn description(self) -> &'static str {
        match self {
            ForceLength::Thelen => "Thelen's active force–length curve (002 eq. 3.1), optimal at the neutral length, no passive force",
            ForceLength::Table003 => "003 Table B2: optimal at 1.05 × the neutral length, plus the passive force of a stretched muscle (003 eq. B6 / 002 eq. 3.2, Ksh = 3, Lmax = 0.6)",
        }
    }

    pub fn parse(s: &str) -> Option<ForceLength> {
        ForceLength::ALL.into_iter().find(|c| c.name() == s.trim())
    }
}

/// The maximum stress of muscle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Stress {
    /// 0.5 MPa (003 Table B2, the value of its model).
    #[default]
    Table003,
    /// Specific tension 46 N/cm² (002 §4.2).
    Specific002,
}

impl Stress {
    pub const ALL: [Stress; 2] = [Stress::Table003, Stress::Specific002];

    /// The stress of `n_per_cm2` N/cm² (50 or 46), if it is one of them.
    pub fn from_n_per_cm2(n_per_cm2: u32) -> Option<Stress> {
        Stress::ALL
            .into_iter()
            .find(|s| s.n_per_cm2() == f64::from(n_per_cm2))
    }

    /// N per cm² of cross-section.
    pub fn n_per_cm2(self) -> f64 {
        match self {
            // 0.5 MPa = 0.5 N/mm² = 50 N/cm².
            Stress::Table003 => 50.0,
            Stress::Specific002 => 46.0,
        }
    }

    /// A short name for a button.
    pub fn short_label(self) -> &'static str {
        match self {
            Stress::Table003 => "0.5 MPa",
            Stress::Specific002 => "46 N/cm²",
        }
    }

    pub fn label(self) -> &'static str {
        match self {
            Stress::Table003 => "0.5 MPa (003 Table B2)",
            Stress::Specific002 => "46 N/cm² (002 §4.2)",
        }
    }
}
