//! How the redundant muscle forces of one free body are found.
//!
//! Behavior: the paper's rule (§2.2, Appendix B) tries every subset of three
//! unknowns and keeps the tension-only one with the smallest joint reaction.
//! The other criteria are optimisation problems over **all** unknowns of the
//! step at once, with the same equilibrium (the moment balance about the
//! reaction point; the force balance then gives the reaction) and muscles
//! that only pull:
//!
//! - `min-joint-force`: the smallest |reaction|²;
//! - `min-stress²`: the smallest Σ (F/PCSA)², OpenSim's static optimisation;
//! - `min-max-activation`: the smallest largest F/capacity, AnyBody's
//!   min/max, with capacity from [`super::capacity`].
//!
//! Each is posed as a strictly convex QP (a small ridge makes the optimum
//! unique; docs/model.md §Criteria) and solved by [`super::qp`] from the
//! paper's solution, which is a feasible vertex.
//!
//! Returns: see [`StepProblem::solve`].

use glam::{DMat3, DVec3};

pub use super::options::Criterion;
use super::qp::{self, Qp, QpError};

/// Relative ridge added to every criterion's quadratic term: picks one
/// optimum where the criterion has many, and moves the criterion's value by
/// about this fraction (docs/model.md §Criteria).
pub const RIDGE: f64 = 1e-7;
/// A force below this fraction of the largest is rounding, not an active
/// unknown (the polish does not move it).
const ACTIVE_REL: f64 = 1e-12;
/// Regularisation of the polish's normal matrix, relative to its trace.
const POLISH_REG: f64 = 1e-12;
/// The moment balance a solution must meet: residual ≤ this × the sum of
/// the moments' sizes (about 1e-9 N·mm on a 45 N head), else it is refused.
const BALANCE_REL: f64 = 1e-12;

/// One unknown of a step, at unit magnitude.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnitUnknown {
    /// Force on the step's bodies (N per N).
    pub force: DVec3,
    /// Moment about the reaction point (N·mm per N).
    pub moment: DVec3,
    /// A muscle (≥ 0) or a contact (free sign).
    pub muscle: bool,
    /// For a muscle: its weight in the criterion — the cross-section (cm²)
    /// for `min-stress²`, the capacity (N) for `min-max-activation`.
    pub size: f64,
    /// The largest magnitude allowed (N): the muscle's capacity with the
    /// capacity-bounded option, else infinite.
    pub upper_n: f64,
}

/// One step's optimisation problem.
#[derive(Debug, Clone, PartialEq)]
pub struct StepProblem {
    pub criterion: Criterion,
    pub unknowns: Vec<UnitUnknown>,
    /// Known force on the bodies (N) and its moment about the reaction point (N·mm).
    pub known_force_n: DVec3,
    pub known_moment_nmm: DVec3,
    /// Force scale: magnitudes are divided by it inside the QP.
    pub scale_n: f64,
    /// Length that turns moments into forces inside the QP (mm).
    pub moment_scale_mm: f64,
}

impl StepProblem {
    fn n(&self) -> usize {
        self.unknowns.len()
    }

    fn muscles(&self) -> impl Iterator<Item = (usize, &UnitUnknown)> {
        self.unknowns.iter().enumerate().filter(|(_, u)| u.muscle)
    }

    /// The QP in scaled variables: x = magnitude / scale for every unknown,
    /// then for `min-max-activation` the largest activation t and one slack
    /// per muscle.
    pub fn qp(&self) -> Qp {
        let n = self.n();
        let muscles: Vec<usize> = self.muscles().map(|(j, _)| j).collect();
        let extra = match self.criterion {
            Criterion::MinMaxActivation => 1 + muscles.len(),
            _ => 0,
        };
        let nv = n + extra;
        let h = vec![0.0; nv * nv];
        let c = vec![0.0; nv];
        let m_rows = 3 + if extra > 0 { muscles.len() } else { 0 };
        let mut a = vec![0.0; m_rows * nv];
        let mut b = vec![0.0; m_rows];
        let mut bounded = vec![false; nv];
        let k = self.moment_scale_mm * self.scale_n;
        for (j, u) in self.unknowns.iter().enumerate() {
            bounded[j] = u.muscle;
            for (r, v) in u.moment.to_array().into_iter().enumerate() {
                a[r * nv + j] = v / self.moment_scale_mm;
            }
        }
        for (r, v) in self.known_moment_nmm.to_array().into_iter().enumerate() {
            b[r] = -v / k;
        }
        let mut qp = Qp {
            n: nv,
            h,
            c,
            a,
            b,
            bounded,
        };
        match self.criterion {
            Criterion::Paper | Criterion::MinJointForce => self.joint_force_objective(&mut qp),
            Criterion::MinStress2 => self.stress2_objective(&mut qp),
            Criterion::MinMaxActivation => self.min_max_objective(&mut qp, &muscles),
        }
        self.upper_bounds(qp)
    }

    /// The unknowns with a finite upper bound.
    fn bounded_above(&self) -> impl Iterator<Item = (usize, &UnitUnknown)> {
        self.unknowns
            .iter()
            .enumerate()
            .filter(|(_, u)| u.upper_n.is_finite())
    }

    /// `qp` with x_j ≤ upper_j for every unknown bounded above: one slack
    /// s_j ≥ 0 per bound, appended after the other variables, and the row
    /// x_j + s_j = upper_j / scale (the slack's ridge keeps H definite).
    fn upper_bounds(&self, qp: Qp) -> Qp {
        let ups: Vec<(usize, f64)> = self
            .bounded_above()
            .map(|(j, u)| (j, u.upper_n / self.scale_n))
            .collect();
        if ups.is_empty() {
            return qp;
        }
        let (nv, nv2) = (qp.n, qp.n + ups.len());
        let rows = qp.b.len();
        let mut h = vec![0.0; nv2 * nv2];
        for i in 0..nv {
            h[i * nv2..i * nv2 + nv].copy_from_slice(&qp.h[i * nv..(i + 1) * nv]);
        }
        let mut a = vec![0.0; (rows + ups.len()) * nv2];
        for r in 0..rows {
            a[r * nv2..r * nv2 + nv].copy_from_slice(&qp.a[r * nv..(r + 1) * nv]);
        }
        let (mut b, mut c, mut bounded) = (qp.b, qp.c, qp.bounded);
        for (k, &(j, up)) in ups.iter().enumerate() {
            let (s, r) = (nv + k, rows + k);
            h[s * nv2 + s] = 2.0 * RIDGE;
            a[r * nv2 + j] = 1.0;
            a[r * nv2 + s] = 1.0;
            b.push(up);
            c.push(0.0);
            bounded.push(true);
        }
        Qp {
            n: nv2,
            h,
            c,
            a,
            b,
            bounded,
        }
    }

    /// |f̂ + D x|² + ridge |x|², f̂ = known force / scale.
    fn joint_force_objective(&self, qp: &mut Qp) {
        let (n, nv, ridge) = (self.n(), qp.n, 2.0 * RIDGE);
        let f = self.known_force_n / self.scale_n;
        for i in 0..n {
            for j in 0..n {
                qp.h[i * nv + j] = 2.0 * self.unknowns[i].force.dot(self.unknowns[j].force);
            }
            qp.h[i * nv + i] += ridge;
            qp.c[i] = 2.0 * self.unknowns[i].force.dot(f);
        }
    }

    /// Σ (x A_ref / A)², A_ref the largest cross-section (plus the ridge).
    fn stress2_objective(&self, qp: &mut Qp) {
        let (nv, ridge) = (qp.n, 2.0 * RIDGE);
        let a_ref = self.muscles().fold(0.0f64, |s, (_, u)| s.max(u.size));
        for (j, u) in self.unknowns.iter().enumerate() {
            let w = if u.muscle {
                (a_ref / u.size).powi(2)
            } else {
                0.0
            };
            qp.h[j * nv + j] = 2.0 * w + ridge;
        }
    }

    /// t + ridge/2 (Σ ã² + contacts² + t² + slack²), with ã = x C_ref / C
    /// and ã + slack − t = 0, slack ≥ 0, t ≥ 0.
    fn min_max_objective(&self, qp: &mut Qp, muscles: &[usize]) {
        let (n, nv, ridge) = (self.n(), qp.n, 2.0 * RIDGE);
        let c_ref = self.muscles().fold(0.0f64, |s, (_, u)| s.max(u.size));
        let t = n;
        qp.c[t] = 1.0;
        qp.bounded[t] = true;
        qp.h[t * nv + t] = ridge;
        for (row, &j) in muscles.iter().enumerate() {
            let kj = c_ref / self.unknowns[j].size;
            let s = n + 1 + row;
            qp.bounded[s] = true;
            qp.h[j * nv + j] = ridge * kj * kj;
            qp.h[s * nv + s] = ridge;
            let r = 3 + row;
            qp.a[r * nv + j] = kj;
            qp.a[r * nv + s] = 1.0;
            qp.a[r * nv + t] = -1.0;
        }
        for (j, u) in self.unknowns.iter().enumerate() {
            if !u.muscle {
                qp.h[j * nv + j] = ridge;
            }
        }
    }

    /// The QP's variables for the magnitudes `forces_n` (N, one per unknown).
    pub fn variables(&self, forces_n: &[f64]) -> Vec<f64> {
        let mut x: Vec<f64> = forces_n.iter().map(|f| f / self.scale_n).collect();
        if self.criterion == Criterion::MinMaxActivation {
            let c_ref = self.muscles().fold(0.0f64, |s, (_, u)| s.max(u.size));
            let act: Vec<f64> = self
                .muscles()
                .map(|(j, u)| x[j].max(0.0) * c_ref / u.size)
                .collect();
            let t = act.iter().fold(0.0f64, |s, v| s.max(*v));
            x.push(t);
            x.extend(act.iter().map(|a| t - a));
        }
        let slacks: Vec<f64> = self
            .bounded_above()
            .map(|(j, u)| u.upper_n / self.scale_n - forces_n[j] / self.scale_n)
            .collect();
        x.extend(slacks);
        x
    }

    /// Solves the step from the feasible magnitudes `start_n` (the paper's
    /// solution).
    ///
    /// Returns: the magnitude of every unknown (N; muscles ≥ 0).
    pub fn solve(&self, start_n: &[f64]) -> Result<Vec<f64>, QpError> {
        if self.criterion.needs_pcsa()
            && self
                .muscles()
                .any(|(_, u)| !(u.size.is_finite() && u.size > 0.0))
        {
            return Err(QpError::Shape);
        }
        let problem = self.qp();
        let start: Vec<f64> = self
            .variables(start_n)
            .into_iter()
            .zip(&problem.bounded)
            .map(|(v, &b)| if b { v.max(0.0) } else { v })
            .collect();
        let s = qp::solve(&problem, &start)?;
        let mut forces: Vec<f64> = s.x[..self.n()]
            .iter()
            .zip(&self.unknowns)
            .map(|(x, u)| {
                let f = x * self.scale_n;
                if u.muscle {
                    f.max(0.0)
                } else {
                    f
                }
            })
            .collect();
        let before = forces.clone();
        self.polish(&mut forces);
        // The polish may not push a force past its bound.
        if self
            .bounded_above()
            .any(|(j, u)| forces[j] > u.upper_n * (1.0 + 1e-9))
        {
            forces = before;
        }
        // The moment balance must hold, whatever the QP and the polish did.
        let size = self.known_moment_nmm.length()
            + self
                .unknowns
                .iter()
                .zip(&forces)
                .map(|(u, f)| u.moment.length() * f.abs())
                .sum::<f64>();
        let left = self.moment_residual(&forces).length();
        if left.is_nan() || left > BALANCE_REL * size {
            return Err(QpError::Unbalanced);
        }
        Ok(forces)
    }

    /// The moment left over about the reaction point (N·mm): known + Σ unknowns.
    fn moment_residual(&self, forces: &[f64]) -> DVec3 {
        let mut r = self.known_moment_nmm;
        for (u, f) in self.unknowns.iter().zip(forces) {
            r += u.moment * *f;
        }
        r
    }

    /// Removes the rounding left in the moment balance: a least-norm
    /// correction on the active unknowns, repeated (the QP's scaled system
    /// can be near-singular at extreme loads, where its residual, small in
    /// scaled units, is large in N·mm).
    ///
    /// The active moments often span less than three directions (one
    /// muscle, or a sagittal pose where every moment is about y): the
    /// normal matrix then has a null space, and is regularised so that the
    /// correction stays in the span of the active moments. A correction is
    /// kept only if it shrinks the residual.
    fn polish(&self, forces: &mut [f64]) {
        let big = forces.iter().fold(0.0f64, |s, f| s.max(f.abs()));
        for _ in 0..3 {
            let r = self.moment_residual(forces);
            if !r.is_finite() || r == DVec3::ZERO {
                return;
            }
            // Forces at rounding level (a QP variable of 1e-16) are not active.
            let active: Vec<usize> = (0..self.n())
                .filter(|&j| !self.unknowns[j].muscle || forces[j] > ACTIVE_REL * big)
                .collect();
            let mut m = DMat3::ZERO;
            for &j in &active {
                let v = self.unknowns[j].moment;
                m += DMat3::from_cols(v * v.x, v * v.y, v * v.z);
            }
            let trace = m.x_axis.x + m.y_axis.y + m.z_axis.z;
            if trace.is_nan() || trace <= 0.0 || trace.is_infinite() {
                return;
            }
            let y = (m + DMat3::from_diagonal(DVec3::splat(POLISH_REG * trace))).inverse() * r;
            if !y.is_finite() {
                return;
            }
            let mut next = forces.to_vec();
            for &j in &active {
                let f = forces[j] - self.unknowns[j].moment.dot(y);
                next[j] = if self.unknowns[j].muscle {
                    f.max(0.0)
                } else {
                    f
                };
            }
            if self.moment_residual(&next).length() >= r.length() {
                return;
            }
            forces.copy_from_slice(&next);
        }
    }
}
