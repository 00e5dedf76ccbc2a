//! A chain model's neck strength, as a dynamometer measures it and as the
//! lumped model's strength is computed (docs/validation.md §Strength): the
//! largest pure moment the muscles can exert on the skull along a
//! direction with every independent coordinate in balance — gravity and
//! the bushings acting, every activation between its minimum and 1 —
//! a linear programme solved exactly ([`crate::core::strength::lp`]).
//! The push is a pure moment, or a force at a pad on the skull
//! ([`ChainPush`]), as for the lumped model.
//!
//! Beside the programme, what bounds it one coordinate at a time
//! ([`ChainStrength::ceilings`]): each coordinate's own balance with
//! every muscle that helps at full activation and the others at their
//! minimum, and the muscles' capacity about that coordinate alone
//! (Σ moment arm × force, no other muscle, no gravity) — the one-level
//! sum a paper may report (docs/validation.md §HYOID 1.2).
//!
//! Layer: analyses (tests/layers.rs reads this line).

use glam::DVec3;

use super::kinematics::{ChainKinematics, Twist};
use super::model::ChainModel;
use super::paths::chain_paths;
use super::statics::{
    bushing_generalised_nm, full_activation_forces_n, gravity_generalised_nm,
    muscle_generalised_nm, passive_forces_n, ChainLoads, ChainOptions,
};
use crate::core::strength::lp::{Lp, LpError};

/// What pushes against the skull.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ChainPush {
    /// A pure moment (strength in N·m).
    Moment,
    /// A force at a pad fixed on the skull at `skull_mm` (the model frame
    /// at neutral), perpendicular to its lever from the model's origin
    /// (the T1–C7 joint centre) so that its moment about it is along the
    /// direction (strength in N).
    Pad { skull_mm: DVec3 },
}

/// One coordinate's bounds on the push along a direction.
#[derive(Debug, Clone, PartialEq)]
pub struct Ceiling {
    /// The coordinate's index.
    pub coordinate: usize,
    /// The largest push (N·m or N) this coordinate's own balance allows:
    /// the muscles that help at full activation, the others at their
    /// minimum, gravity, the bushings and any passive force acting.
    pub balance: f64,
    /// The muscles' generalised moment about the coordinate alone (N·m):
    /// Σ moment arm × force at full activation of the muscles that help.
    pub muscles_nm: f64,
    /// The same with each muscle's maximum isometric force.
    pub muscles_max_nm: f64,
}

/// The strength programme of one pose: the balance rows, built once, for
/// any direction.
#[derive(Debug, Clone)]
pub struct ChainStrength {
    /// Each row's muscle coefficients (N·m per unit activation).
    rows: Vec<Vec<f64>>,
    /// The same with each muscle's maximum isometric force (N·m).
    rows_max: Vec<Vec<f64>>,
    /// The skull's angular rate per independent coordinate.
    skull_rate: Vec<DVec3>,
    /// The skull's twist per independent coordinate, and where its
    /// neutral points are now.
    skull_twists: Vec<Twist>,
    skull_from_neutral: glam::DAffine3,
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
        options: &ChainOptions,
    ) -> Option<ChainStrength> {
        let skull = model.head()?;
        let paths = chain_paths(model, kin);
        let full = full_activation_forces_n(model, &paths, options.fibre_force);
        let g = gravity_generalised_nm(model, kin, loads);
        let b = bushing_generalised_nm(model, kin);
        let passive = passive_forces_n(model, &paths, options);
        let p = muscle_generalised_nm(&paths, &passive, model.coordinates.len());
        // Rounding noise (a sagittal muscle's 1e-18 arm about a roll axis)
        // is dropped: the simplex wants coefficients within a few orders of
        // magnitude of each other.
        let row_of = |k: usize, force: &[f64]| -> Vec<f64> {
            let row: Vec<f64> = paths
                .moment_arm_mm
                .iter()
                .zip(force)
                .map(|(arms, f)| arms[k] / 1000.0 * f)
                .collect();
            let big = row.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            row.into_iter()
                .map(|v| if v.abs() < 1e-9 * big { 0.0 } else { v })
                .collect()
        };
        let max_n: Vec<f64> = model
            .muscles
            .iter()
            .map(|m| m.max_isometric_force_n)
            .collect();
        let rows = (0..model.coordinates.len())
            .map(|k| row_of(k, &full))
            .collect();
        let rows_max = (0..model.coordinates.len())
            .map(|k| row_of(k, &max_n))
            .collect();
        let clean = |v: DVec3| {
            let big = v.abs().max_element();
            DVec3::select(v.abs().cmplt(DVec3::splat(1e-9 * big)), DVec3::ZERO, v)
        };
        Some(ChainStrength {
            rows,
            rows_max,
            skull_rate: kin.twists[skull].iter().map(|t| clean(t.angular)).collect(),
            skull_twists: kin.twists[skull].clone(),
            skull_from_neutral: kin.world_from_body[skull],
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
        !matches!(
            self.lp(vec![0.0; self.rows.len()]).solve(),
            Err(LpError::Infeasible)
        )
    }

    /// The largest moment (N·m) the muscles can exert on the skull along
    /// the unit vector `u` (model frame), and the activations that give it.
    ///
    /// Behavior: a pad pushes on the skull with the moment `−t u`; its
    /// generalised force about coordinate k is `−t u · ω_k`, ω_k the
    /// skull's angular rate per unit of that coordinate.
    pub fn along(&self, u: DVec3) -> Result<(f64, Vec<f64>), LpError> {
        self.push_along(ChainPush::Moment, u)
            .ok_or(LpError::Infeasible)
            .and_then(|column| self.solve(column))
    }

    /// The largest push along `u` of `push`: N·m for a moment, N for a
    /// pad; `None` where a pad cannot push along u (its lever along u).
    pub fn along_push(
        &self,
        push: ChainPush,
        u: DVec3,
    ) -> Option<Result<(f64, Vec<f64>), LpError>> {
        let column = self.push_along(push, u)?;
        Some(self.solve(column))
    }

    /// The pad force's unit direction for moment direction `u`, and its
    /// lever's moment about the origin per newton (N·m/N): `None` for a
    /// pure moment or a pad whose lever is within 25° of u (as the lumped
    /// model's `PAD_OFF_AXIS_DEG`).
    pub fn pad_force(&self, push: ChainPush, u: DVec3) -> Option<(DVec3, f64)> {
        let ChainPush::Pad { skull_mm } = push else {
            return None;
        };
        let lever = self.skull_from_neutral.transform_point3(skull_mm);
        let limit = crate::core::strength::PAD_OFF_AXIS_DEG.to_radians().sin();
        let d = u.cross(lever).try_normalize()?;
        (lever.normalize_or_zero().dot(u).abs() <= limit)
            .then(|| (d, lever.cross(d).dot(u) / 1000.0))
    }

    /// The push's generalised force per unit push about each coordinate.
    fn push_along(&self, push: ChainPush, u: DVec3) -> Option<Vec<f64>> {
        match push {
            ChainPush::Moment => Some(self.skull_rate.iter().map(|w| -u.dot(*w)).collect()),
            ChainPush::Pad { skull_mm } => {
                let (d, _) = self.pad_force(push, u)?;
                let p = self.skull_from_neutral.transform_point3(skull_mm);
                Some(
                    self.skull_twists
                        .iter()
                        .map(|t| {
                            let v = -d.dot(t.velocity_of(p)) / 1000.0;
                            if v.abs() < 1e-12 {
                                0.0
                            } else {
                                v
                            }
                        })
                        .collect(),
                )
            }
        }
    }

    /// The programme with the push's column `b`.
    fn lp(&self, b: Vec<f64>) -> Lp {
        Lp {
            a: self.rows.clone(),
            b,
            c: self.rhs.clone(),
            lower: self.lower.clone(),
            upper: vec![1.0; self.lower.len()],
        }
    }

    fn solve(&self, column: Vec<f64>) -> Result<(f64, Vec<f64>), LpError> {
        let s = self.lp(column).solve()?;
        Ok((s.t, s.x))
    }

    /// Each coordinate's bound on the push along `u`, for the coordinates
    /// the push acts about (|generalised force per unit push| > 1 % of the
    /// largest); `None` where a pad cannot push along u.
    ///
    /// Behavior: coordinate k balances when Σ a_i A_ki + w_k t = c_k (A the
    /// row, w the push's column, c minus the loads): the largest t with the
    /// a_i free within their bounds is (c_k − Σ best a_i A_ki) / w_k, each a_i
    /// at 1 or at its minimum, whichever makes t larger. The programme's
    /// answer is at most the smallest of these.
    pub fn ceilings(&self, push: ChainPush, u: DVec3) -> Option<Vec<Ceiling>> {
        let w = self.push_along(push, u)?;
        let big = w.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let out = (0..w.len())
            .filter(|&k| w[k].abs() > 0.01 * big)
            .map(|k| {
                // t grows with −Σ a A / w: each muscle at the bound that helps.
                let sign = -w[k].signum();
                let row = &self.rows[k];
                let best: f64 = row
                    .iter()
                    .zip(&self.lower)
                    .map(|(a, lo)| if sign * a > 0.0 { *a } else { lo * a })
                    .sum();
                let helps = |r: &[f64]| -> f64 { r.iter().map(|a| (sign * a).max(0.0)).sum() };
                Ceiling {
                    coordinate: k,
                    balance: (self.rhs[k] - best) / w[k],
                    muscles_nm: helps(row),
                    muscles_max_nm: helps(&self.rows_max[k]),
                }
            })
            .collect();
        Some(out)
    }
}
