//! Muscle capacity: the largest force each muscle line can give in a pose.
//!
//! Behavior: a line's maximum isometric force is its physiological
//! cross-section (model data, from 003 Table B3; docs/model.md §Muscle
//! capacity) times a maximum stress — 0.5 MPa = 50 N/cm² (003 Table B2) or
//! the specific tension 46 N/cm² (002 §4.2) — scaled by Thelen's active
//! force–length curve f(L̃) = exp(−(L̃ − 1)²/γ), γ = 0.45 (002 §3.2,
//! eq. 3.1), with L̃ the path length over its length in the neutral pose —
//! or, with [`crate::core::options::ForceLength::Table003`], 003 Table B2's
//! muscle: that curve optimal at L̃ = 1.05 plus the passive element.
//!
//! # Example
//! ```
//! use neckload::core::capacity::{active_force_length, Stress};
//! assert_eq!(active_force_length(1.0), 1.0);
//! assert!((Stress::Table003.n_per_cm2() - 50.0).abs() < 1e-12);
//! ```

use glam::DVec3;

use super::kinematics::Pose;
use super::model::{BodyId, Model};
pub use super::muscle::{active_force_length, THELEN_SHAPE};
pub use super::options::Stress;
use super::statics::Solution;
pub use super::wrap::path::neutral_lengths_mm;
use crate::core::ids::MuscleId;

/// One muscle's capacity in one pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MuscleCapacity {
    /// Cross-section × stress, N.
    pub isometric_n: f64,
    /// Path length over neutral path length.
    pub length_norm: f64,
    /// The active force–length factor at that length (the options' curve).
    pub force_length: f64,
    /// The passive factor (0 with Thelen's curve).
    pub passive: f64,
    /// isometric_n × (force_length + passive), N.
    pub capacity_n: f64,
}

impl MuscleCapacity {
    /// The fraction of capacity a force of `force_n` uses (1 = 100 %).
    pub fn used(&self, force_n: f64) -> f64 {
        if self.capacity_n > 0.0 {
            force_n / self.capacity_n
        } else {
            f64::INFINITY
        }
    }
}

/// Every muscle's capacity in the solution's pose; `None` for a muscle
/// without a cross-section in the model file.
pub fn capacities(
    model: &Model,
    sol: &Solution,
    neutral_mm: &[f64],
    stress: Stress,
) -> Vec<Option<MuscleCapacity>> {
    model
        .muscles
        .iter()
        .enumerate()
        .map(|(mi, m)| {
            let pcsa = m.pcsa_cm2?;
            let l0 = neutral_mm.get(mi).copied().filter(|l| *l > 0.0)?;
            let length_norm = sol.paths[mi].length_mm / l0;
            let isometric_n = pcsa * stress.n_per_cm2();
            let (force_length, passive) =
                super::muscle::capacity_factors(sol.options.force_length, length_norm);
            Some(MuscleCapacity {
                isometric_n,
                length_norm,
                force_length,
                passive,
                capacity_n: isometric_n * (force_length + passive),
            })
        })
        .collect()
}

/// The muscles whose force exceeds their capacity, with the fraction used
/// (> 1), in model order. Muscles of unsolved steps are left out.
pub fn over_capacity(
    model: &Model,
    sol: &Solution,
    caps: &[Option<MuscleCapacity>],
) -> Vec<(usize, f64)> {
    caps.iter()
        .enumerate()
        .filter(|(mi, _)| sol.solved(model, super::model::Unknown::Muscle(MuscleId(*mi))))
        .filter_map(|(mi, c)| c.map(|c| (mi, c.used(sol.muscle_n[mi]))))
        .filter(|(_, u)| *u > 1.0)
        .collect()
}

/// A one-line warning naming the muscles over capacity, or `None`.
pub fn over_capacity_message(model: &Model, over: &[(usize, f64)]) -> Option<String> {
    if over.is_empty() {
        return None;
    }
    let list: Vec<String> = over
        .iter()
        .map(|(mi, u)| format!("{} {:.0} %", model.muscles[*mi].name, u * 100.0))
        .collect();
    Some(format!(
        "this pose asks more than the muscles can give: {} of capacity",
        list.join(", ")
    ))
}

/// The largest extension and flexion moments (N·m) about the C7–T1 joint
/// (O, about the y-axis) that the muscles can give in the neutral pose, each
/// muscle at its full capacity if it helps and idle if not.
///
/// Behavior: a muscle's moment on everything above C7–T1 is that of its
/// pulls on the moving bodies (a muscle that does not reach the thorax pulls
/// on both ends inside that group, and its moment is zero). Flexion is a
/// positive moment about +y (face down).
pub fn max_moments_c7t1_nm(model: &Model, stress: Stress) -> Option<(f64, f64)> {
    let sol = Solution::solve(
        model,
        Pose::NEUTRAL,
        super::statics::Loads::default_for(model),
    )
    .ok()?;
    let about = model.point("O").map_or(DVec3::ZERO, |p| p.neutral_mm);
    let (mut ext, mut flex) = (0.0, 0.0);
    for (mi, m) in model.muscles.iter().enumerate() {
        let Some(pcsa) = m.pcsa_cm2 else { continue };
        let f = pcsa * stress.n_per_cm2();
        let my: f64 = sol.paths[mi]
            .pulls
            .iter()
            .filter(|p| p.body != BodyId::GROUND)
            .map(|p| (p.point_mm - about).cross(p.dir).y)
            .sum();
        let moment_nm = f * my / 1000.0;
        if moment_nm > 0.0 {
            flex += moment_nm;
        } else {
            ext -= moment_nm;
        }
    }
    Some((ext, flex))
}
