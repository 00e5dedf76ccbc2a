//! A chain model's neck strength, as a dynamometer measures it and as the
//! lumped model's strength is computed (docs/validation.md §Strength): the
//! largest pure moment the muscles can exert on the skull along a
//! direction with every independent coordinate in balance — gravity and
//! the bushings acting, every activation between its minimum and 1 —
//! a linear programme solved exactly ([`crate::core::strength::lp`]).

use glam::DVec3;

use super::kinematics::ChainKinematics;
use super::model::ChainModel;
use super::paths::chain_paths;
use super::statics::{
    bushing_generalised_nm, full_activation_forces_n, gravity_generalised_nm,
    muscle_generalised_nm, passive_forces_n, ChainLoads,
};
use crate::core::strength::lp::{Lp, LpError};

/// The strength programme of one pose: the balance rows, built once, for
/// any direction.
#[derive(Debug, Clone)]
pub struct ChainStrength {
    /// Each row's muscle coefficients (N·m per unit activation).
    rows: Vec<Vec<f64>>,
    /// The skull's angular rate per independent coordinate.
    skull_rate: Vec<DVec3>,
    /// Each row's right-hand side: minus gravity and the bushings (N·m).
    rhs: Vec<f64>,
    lower: Vec<f64>,
}

impl ChainStrength {
    /// The programme at `kin`.
    ///
    /// Returns: `None` if the model has no body named `skull`.
    pub fn new(
        model: &ChainModel,
        kin: &ChainKinematics,
        loads: &ChainLoads,
    ) -> Option<ChainStrength> {
        let skull = model.body("skull")?;
        let paths = chain_paths(model, kin);
        let full = full_activation_forces_n(model, &paths);
        let g = gravity_generalised_nm(model, kin, loads);
        let b = bushing_generalised_nm(model, kin);
        let passive = passive_forces_n(model, &paths, loads);
        let p = muscle_generalised_nm(&paths, &passive, model.coordinates.len());
        // Rounding noise (a sagittal muscle's 1e-18 arm about a roll axis)
        // is dropped: the simplex wants coefficients within a few orders of
        // magnitude of each other.
        let rows = (0..model.coordinates.len())
            .map(|k| {
                let row: Vec<f64> = paths
                    .moment_arm_mm
                    .iter()
                    .zip(&full)
                    .map(|(arms, f)| arms[k] / 1000.0 * f)
                    .collect();
                let big = row.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                row.into_iter()
                    .map(|v| if v.abs() < 1e-9 * big { 0.0 } else { v })
                    .collect()
            })
            .collect();
        let clean = |v: DVec3| {
            let big = v.abs().max_element();
            DVec3::select(v.abs().cmplt(DVec3::splat(1e-9 * big)), DVec3::ZERO, v)
        };
        Some(ChainStrength {
            rows,
            skull_rate: kin.twists[skull].iter().map(|t| clean(t.angular)).collect(),
            rhs: (0..g.len())
                .map(|c| {
                    let v = g[c] + b[c] + p[c];
                    if v.abs() < 1e-12 {
                        0.0
                    } else {
                        -v
                    }
                })
                .collect(),
            lower: model.muscles.iter().map(|m| m.minimum_activation).collect(),
        })
    }

    /// Can the muscles hold the pose's own loads, with no push? (The
    /// programme with the push decoupled: unbounded when they can.)
    pub fn holds(&self) -> bool {
        let lp = Lp {
            a: self.rows.clone(),
            b: vec![0.0; self.rows.len()],
            c: self.rhs.clone(),
            lower: self.lower.clone(),
            upper: vec![1.0; self.lower.len()],
        };
        !matches!(lp.solve(), Err(LpError::Infeasible))
    }

    /// The largest moment (N·m) the muscles can exert on the skull along
    /// the unit vector `u` (model frame), and the activations that give it.
    ///
    /// Behavior: a pad pushes on the skull with the moment `−t u`; its
    /// generalised force about coordinate k is `−t u · ω_k`, ω_k the
    /// skull's angular rate per unit of that coordinate.
    pub fn along(&self, u: DVec3) -> Result<(f64, Vec<f64>), LpError> {
        let lp = Lp {
            a: self.rows.clone(),
            b: self.skull_rate.iter().map(|w| -u.dot(*w)).collect(),
            c: self.rhs.clone(),
            lower: self.lower.clone(),
            upper: vec![1.0; self.lower.len()],
        };
        let s = lp.solve()?;
        Ok((s.t, s.x))
    }
}
