//! Where the model stops being credible (docs/model.md §Validity): a label
//! for every pose, shown wherever forces are.
//!
//! Behavior: the capacity factor k is the smallest multiple of their
//! capacities with which the muscles could hold the pose at all — every
//! free body in equilibrium at once, each muscle between 0 and k × its
//! capacity, the ligament FT of either sign — a linear programme
//! ([`StrengthSetup::holding_lp`]). It does not depend on the criterion:
//! no way of sharing the load does better. The label is, first that
//! applies:
//! - no equilibrium: no combination of the muscles balances the pose;
//! - beyond the muscles: k > 1 (the capacity is defined as the most a muscle
//!   gives, docs/model.md §Muscle capacity, so k > 1 asks the impossible);
//! - no equilibrium, too: k ≤ 1 but the statics in use (the bodies one
//!   after another) found none;
//! - combined: two or three angles non-zero — the paper gives only
//!   single-plane laws and Table 1 only single-plane poses; the composition
//!   is neckload's choice (docs/model.md §Composition);
//! - within the paper's poses: a single-plane pose.
//!
//! # Example
//! ```
//! use neckload::core::{validity, Loads, Model, Pose, Solution};
//! let model = Model::builtin().expect("built-in model");
//! let sol = Solution::solve(&model, Pose::NEUTRAL, Loads::default_for(&model)).expect("valid");
//! let a = validity::assess(&model, &sol).expect("valid");
//! assert_eq!(a.validity, validity::Validity::PaperPose);
//! assert!(a.capacity_factor.expect("holds") < 0.2);
//! ```

use super::error::InputError;
use super::ids::Angle;
use super::model::Model;
use super::statics::Solution;
use super::strength::lp::LpError;
use super::strength::{Push, StrengthSetup};
use crate::core::ids::MuscleId;

/// Above this capacity factor the pose is beyond the model's muscles: the
/// capacity is the most a muscle can give.
pub const CAPACITY_LIMIT: f64 = 1.0;
/// An angle smaller than this (degrees) counts as zero for "single-plane".
const ZERO_ANGLE_DEG: f64 = 1e-9;
/// A muscle within this fraction of k × its capacity is at the limit.
const AT_LIMIT_REL: f64 = 1e-6;

/// What a pose's forces can be trusted as.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Validity {
    /// A single-plane pose, of the kind of the paper's Table 1, within the
    /// muscles' capacity.
    PaperPose,
    /// Two or three angles at once, within the muscles' capacity: the
    /// forces rest on neckload's composition of the laws.
    Combined,
    /// The muscles would need more than their capacity.
    BeyondMuscles,
    /// No combination of the muscles balances the pose.
    NoEquilibrium,
}

/// One pose's label and the numbers behind it.
#[derive(Debug, Clone, PartialEq)]
pub struct Assessment {
    pub validity: Validity,
    /// k: the smallest multiple of their capacities the muscles need;
    /// `None` if no multiple is enough.
    pub capacity_factor: Option<f64>,
    /// The muscles at k × their capacity in that best sharing.
    pub limiting: Vec<MuscleId>,
}

impl Validity {
    /// A short label.
    pub fn label(self) -> &'static str {
        match self {
            Validity::PaperPose => "within the paper's poses",
            Validity::Combined => "combined pose",
            Validity::BeyondMuscles => "beyond the model's muscles",
            Validity::NoEquilibrium => "beyond the model: no equilibrium",
        }
    }

    /// Whether the forces of such a pose may be read as a result.
    pub fn credible(self) -> bool {
        matches!(self, Validity::PaperPose | Validity::Combined)
    }
}

impl Assessment {
    /// One sentence for the user.
    pub fn message(&self, model: &Model) -> String {
        let names: Vec<&str> = self
            .limiting
            .iter()
            .map(|m| model.muscles[*m].name.as_str())
            .collect();
        let k = self.capacity_factor.unwrap_or(f64::INFINITY);
        match self.validity {
            Validity::PaperPose => format!(
                "within the paper's poses (one angle, as Table 1): the muscles could hold it at {:.0} % of their capacity",
                k * 100.0
            ),
            Validity::Combined => format!(
                "combined pose: composed by neckload's choice of order (docs/model.md §Composition); the muscles could hold it at {:.0} % of their capacity",
                k * 100.0
            ),
            Validity::BeyondMuscles => format!(
                "beyond the model: its 14 lines would need {k:.1} × their capacity ({} at the limit) — people hold such poses; the model has too few muscles for them",
                names.join(", ")
            ),
            Validity::NoEquilibrium => match self.capacity_factor {
                Some(k) => format!(
                    "beyond the model: the bodies solved one after another, as the paper does, have no balance here (all at once the muscles could hold it at {:.0} % of their capacity)",
                    k * 100.0
                ),
                None => "beyond the model: no combination of its muscles balances this pose".to_string(),
            },
        }
    }
}

/// Labels the solution's pose (its loads, lines of action and muscle
/// stress; not its criterion's forces).
pub fn assess(model: &Model, sol: &Solution) -> Result<Assessment, InputError> {
    let setup = StrengthSetup::from_solution(model, sol.clone(), Push::Moment)?;
    let lp = setup.holding_lp();
    let (capacity_factor, limiting) = match lp.solve() {
        Ok(s) if s.t > 0.0 => {
            let k = 1.0 / s.t;
            let at: Vec<MuscleId> = (0..setup.capacity_n.len())
                .filter(|&mi| {
                    let cap = setup.capacity_n[mi];
                    cap > 0.0 && s.x[mi] >= cap * (1.0 - AT_LIMIT_REL)
                })
                .map(MuscleId)
                .collect();
            (Some(k), at)
        }
        // No load at all: nothing to hold.
        Err(LpError::Unbounded) => (Some(0.0), Vec::new()),
        _ => (None, Vec::new()),
    };
    let pose = sol.kin.pose;
    let planes = Angle::ALL
        .iter()
        .filter(|a| pose.deg(**a).abs() > ZERO_ANGLE_DEG)
        .count();
    let validity = match capacity_factor {
        None => Validity::NoEquilibrium,
        Some(k) if k > CAPACITY_LIMIT => Validity::BeyondMuscles,
        // The statics in use found none (the bodies one after another), even
        // though all at once the muscles could hold it: not a result either.
        Some(_) if !sol.is_ok() => Validity::NoEquilibrium,
        Some(_) if planes > 1 => Validity::Combined,
        Some(_) => Validity::PaperPose,
    };
    Ok(Assessment {
        validity,
        capacity_factor,
        limiting,
    })
}

/// The label alone, as [`assess`] gives it, but without the programme
/// where the solution itself settles it: a solved pose whose own forces are
/// all within capacity has k ≤ 1 (those forces are a way of holding it),
/// so only its number of angles decides. For sweeps (the plots' bands):
/// most poses need no programme.
pub fn label(model: &Model, sol: &Solution) -> Result<Validity, InputError> {
    if sol.is_ok() {
        let neutral = super::capacity::neutral_lengths_mm(model, sol.options.paths);
        let caps = super::capacity::capacities(model, sol, neutral, sol.options.stress);
        let within = caps
            .iter()
            .zip(&sol.muscle_n)
            .all(|(c, f)| c.is_some_and(|c| c.used(*f) <= CAPACITY_LIMIT));
        if within {
            return Ok(if angles_set(sol) > 1 {
                Validity::Combined
            } else {
                Validity::PaperPose
            });
        }
    }
    assess(model, sol).map(|a| a.validity)
}

/// How many of β, α, γ are not zero.
fn angles_set(sol: &Solution) -> usize {
    let pose = sol.kin.pose;
    Angle::ALL
        .iter()
        .filter(|a| pose.deg(**a).abs() > ZERO_ANGLE_DEG)
        .count()
}

/// The everyday poses of docs/model.md §Validity: |β| ≤ 40°, |α| ≤ 20°,
/// |γ| ≤ 50°, five values each (125 poses).
pub fn everyday_grid() -> Vec<super::kinematics::Pose> {
    let five = |m: f64| [-m, -m / 2.0, 0.0, m / 2.0, m];
    let mut out = Vec::with_capacity(125);
    for b in five(40.0) {
        for a in five(20.0) {
            for g in five(50.0) {
                out.push(super::kinematics::Pose::from_deg(b, a, g));
            }
        }
    }
    out
}

/// How the poses of a grid fare with one set of options.
#[derive(Debug, Clone, PartialEq)]
pub struct GridSummary {
    pub options: super::options::SolveOptions,
    pub poses: usize,
    /// Poses per label, in the order of [`Validity`]'s variants.
    pub by_label: [usize; 4],
    /// Poses where the criterion's FR (the last reaction) exceeds ten head
    /// weights.
    pub fr_over_10w: usize,
    /// Poses where the criterion asks some muscle more than its capacity.
    pub over_capacity: usize,
    /// Poses the criterion cannot solve (no tension-only equilibrium).
    pub unsolved: usize,
}

/// Solves and labels every pose of `poses` with `options` at `loads`.
pub fn grid_summary(
    model: &Model,
    options: &super::options::SolveOptions,
    loads: super::statics::Loads,
    poses: &[super::kinematics::Pose],
) -> Result<GridSummary, InputError> {
    let mut g = GridSummary {
        options: *options,
        poses: poses.len(),
        by_label: [0; 4],
        fr_over_10w: 0,
        over_capacity: 0,
        unsolved: 0,
    };
    let mut cache = super::wrap::path::PathCache::default();
    let neutral = super::capacity::neutral_lengths_mm(model, options.paths);
    for pose in poses {
        let sol = Solution::solve_with(model, *pose, loads, options, &mut cache)?;
        let a = assess(model, &sol)?;
        g.by_label[a.validity as usize] += 1;
        if !sol.is_ok() {
            g.unsolved += 1;
            continue;
        }
        let fr = sol
            .steps
            .last()
            .copied()
            .flatten()
            .map_or(0.0, |s| s.reaction_n.length());
        if fr > 10.0 * loads.head_weight_n {
            g.fr_over_10w += 1;
        }
        let caps = super::capacity::capacities(model, &sol, neutral, options.stress);
        if !super::capacity::over_capacity(model, &sol, &caps).is_empty() {
            g.over_capacity += 1;
        }
    }
    Ok(g)
}
