//! A chain model's dampers in motion (seed 001's muscles, §4: pistons on
//! steel cables, F = c·v): each pulls along its path with its damping
//! times its lengthening speed, and not at all while it shortens.
//!
//! Layer: analyses (tests/layers.rs reads this line).

use super::kinematics::ChainKinematics;
use super::model::ChainModel;
use super::paths::{damper_paths, ChainPaths};
use super::statics::muscle_generalised_nm;

/// Each damper's tension (N) at the rates `qdot_rad_s`, its path `paths`.
///
/// Behavior: the lengthening speed is `−Σ r·q̇` (the moment arms are
/// `−dL/dq`); a cable cannot push, so a shortening damper pulls nothing.
///
/// Example: a damper of 350 N·s/m lengthening at 0.4 m/s pulls 140 N
/// (seed 001's splenius).
pub fn damper_tensions_n(model: &ChainModel, paths: &ChainPaths, qdot_rad_s: &[f64]) -> Vec<f64> {
    model
        .dampers
        .iter()
        .zip(&paths.moment_arm_mm)
        .map(|(d, arms)| {
            let lengthening_mm_s: f64 =
                -arms.iter().zip(qdot_rad_s).map(|(r, v)| r * v).sum::<f64>();
            d.damping_n_s_per_m * lengthening_mm_s.max(0.0) / 1000.0
        })
        .collect()
}

/// The dampers' generalised forces (N·m) at `kin` and `qdot_rad_s`.
pub fn damper_generalised_nm(
    model: &ChainModel,
    kin: &ChainKinematics,
    qdot_rad_s: &[f64],
) -> Vec<f64> {
    let k = model.coordinates.len();
    if model.dampers.is_empty() {
        return vec![0.0; k];
    }
    let paths = damper_paths(model, kin);
    let tensions = damper_tensions_n(model, &paths, qdot_rad_s);
    muscle_generalised_nm(&paths, &tensions, k)
}
