//! A small dense convex quadratic program, solved by a primal active-set
//! method (Nocedal and Wright, *Numerical Optimization*, Algorithm 16.3).
//!
//! ```text
//! minimise   ½ xᵀ H x + cᵀ x
//! subject to A x = b,   x_i ≥ 0 for every i with bounded[i]
//! ```
//!
//! Behavior: `H` must be symmetric positive definite (the callers add a
//! small ridge, docs/model.md §Criteria); the method starts from a feasible
//! point the caller gives (in the statics, the paper's 3-subset solution, a
//! vertex of the feasible set), keeps the bounds at zero in a working set,
//! solves the equality-constrained step on the rest, moves to the first
//! bound that blocks, and drops the bound with the most negative multiplier
//! when the step is zero.
//!
//! Returns: the minimiser with its Lagrange multipliers, so that a caller or
//! a test can check the KKT conditions ([`kkt_residual`]).
//!
//! # Example
//! ```
//! use neckload::core::qp::{solve, Qp};
//! // min (x0 − 1)² + (x1 + 1)²  s.t. x0 + x1 = 1, x ≥ 0  →  x = (1, 0)
//! let qp = Qp {
//!     n: 2,
//!     h: vec![2.0, 0.0, 0.0, 2.0],
//!     c: vec![-2.0, 2.0],
//!     a: vec![1.0, 1.0],
//!     b: vec![1.0],
//!     bounded: vec![true, true],
//! };
//! let s = solve(&qp, &[0.5, 0.5]).expect("solvable");
//! assert!((s.x[0] - 1.0).abs() < 1e-12 && s.x[1].abs() < 1e-12);
//! ```

// Dense linear algebra reads best with index loops.
#![allow(clippy::needless_range_loop)]

use std::fmt;

use super::linalg::solve_dense;

/// A KKT system's pivot is singular below this share of its largest
/// entry.
const LU_TINY_REL: f64 = 1e-15;

/// Step and multiplier tolerance, relative to the problem's scale.
const TOL: f64 = 1e-11;
/// A step shorter than this fraction of the start's size is zero.
const STEP_TOL: f64 = 1e-9;
/// Ridge on the constraint block of the step's KKT matrix: keeps it regular
/// when the free columns of `A` lose rank (degenerate vertices).
const DUAL_RIDGE: f64 = 1e-13;

/// The problem, with dense row-major matrices.
#[derive(Debug, Clone, PartialEq)]
pub struct Qp {
    /// Number of variables.
    pub n: usize,
    /// n × n, symmetric positive definite.
    pub h: Vec<f64>,
    pub c: Vec<f64>,
    /// m × n (m = `b.len()`).
    pub a: Vec<f64>,
    pub b: Vec<f64>,
    /// Which variables must be ≥ 0.
    pub bounded: Vec<bool>,
}

/// The minimiser and its multipliers: H x + c − Aᵀ ν − μ = 0, μ ≥ 0 on the
/// bounded variables (0 on free ones), μ_i x_i = 0.
#[derive(Debug, Clone, PartialEq)]
pub struct QpSolution {
    pub x: Vec<f64>,
    /// One per equality row.
    pub nu: Vec<f64>,
    /// One per variable.
    pub mu: Vec<f64>,
    pub iterations: usize,
}

/// Why no minimiser was found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum QpError {
    /// The sizes of `h`, `c`, `a`, `b`, `bounded` or the start disagree.
    Shape,
    /// The start breaks a bound or an equality.
    InfeasibleStart,
    /// A step's linear system is singular (H not positive definite).
    Singular,
    /// No convergence within the iteration limit (cycling).
    IterationLimit,
    /// The result does not meet the equalities (checked by the caller).
    Unbalanced,
}

impl fmt::Display for QpError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            QpError::Shape => "the matrices' sizes disagree",
            QpError::InfeasibleStart => "the starting point is not feasible",
            QpError::Singular => "a step's linear system is singular",
            QpError::IterationLimit => "no convergence within the iteration limit",
            QpError::Unbalanced => "the result does not meet the equalities",
        })
    }
}

impl std::error::Error for QpError {}

impl Qp {
    fn m(&self) -> usize {
        self.b.len()
    }

    fn check_shape(&self, x0: &[f64]) -> Result<(), QpError> {
        let (n, m) = (self.n, self.m());
        if self.h.len() != n * n
            || self.c.len() != n
            || self.a.len() != m * n
            || self.bounded.len() != n
            || x0.len() != n
        {
            return Err(QpError::Shape);
        }
        Ok(())
    }

    /// H x + c.
    fn gradient(&self, x: &[f64]) -> Vec<f64> {
        (0..self.n)
            .map(|i| {
                self.c[i]
                    + (0..self.n)
                        .map(|j| self.h[i * self.n + j] * x[j])
                        .sum::<f64>()
            })
            .collect()
    }

    /// ½ xᵀ H x + cᵀ x.
    pub fn objective(&self, x: &[f64]) -> f64 {
        let g = self.gradient(x);
        (0..self.n).map(|i| 0.5 * (g[i] + self.c[i]) * x[i]).sum()
    }

    /// A x − b.
    pub fn equality_residual(&self, x: &[f64]) -> Vec<f64> {
        (0..self.m())
            .map(|r| {
                (0..self.n)
                    .map(|j| self.a[r * self.n + j] * x[j])
                    .sum::<f64>()
                    - self.b[r]
            })
            .collect()
    }

    fn scale(&self) -> f64 {
        let big = |v: &[f64]| v.iter().fold(0.0f64, |s, x| s.max(x.abs()));
        1.0f64
            .max(big(&self.h))
            .max(big(&self.c))
            .max(big(&self.a))
            .max(big(&self.b))
    }
}

/// The largest violation of the KKT conditions of `qp` at `s`:
/// stationarity, primal feasibility (equalities and bounds), dual
/// feasibility (μ ≥ 0) and complementarity (μ_i x_i).
pub fn kkt_residual(qp: &Qp, s: &QpSolution) -> f64 {
    let (n, m) = (qp.n, qp.m());
    let g = qp.gradient(&s.x);
    let mut worst = 0.0f64;
    for i in 0..n {
        let at_nu: f64 = (0..m).map(|r| qp.a[r * n + i] * s.nu[r]).sum();
        worst = worst.max((g[i] - at_nu - s.mu[i]).abs());
        if qp.bounded[i] {
            worst = worst.max((-s.x[i]).max(0.0));
            worst = worst.max((-s.mu[i]).max(0.0));
            worst = worst.max((s.mu[i] * s.x[i]).abs());
        } else {
            worst = worst.max(s.mu[i].abs());
        }
    }
    for r in qp.equality_residual(&s.x) {
        worst = worst.max(r.abs());
    }
    worst
}

/// The KKT residual of `qp` at a point `x` alone, without the solver's
/// multipliers: the bounds with x_i ≤ `active_tol` are taken as active, the
/// multipliers (ν, μ_active) are fitted to the stationarity condition by
/// least squares, and the result is the largest violation as in
/// [`kkt_residual`] (a negative fitted μ counts). An independent check of
/// optimality for a point found by any method.
pub fn kkt_residual_at(qp: &Qp, x: &[f64], active_tol: f64) -> f64 {
    let (n, m) = (qp.n, qp.m());
    if x.len() != n {
        return f64::INFINITY;
    }
    let g = qp.gradient(x);
    let active: Vec<usize> = (0..n)
        .filter(|&i| qp.bounded[i] && x[i] <= active_tol)
        .collect();
    // Columns: Aᵀ's m columns, then e_i for each active bound.
    let k = m + active.len();
    let col = |c: usize, i: usize| -> f64 {
        if c < m {
            qp.a[c * n + i]
        } else if active[c - m] == i {
            1.0
        } else {
            0.0
        }
    };
    let mut normal = vec![0.0; k * k];
    let mut rhs = vec![0.0; k];
    for a in 0..k {
        for b in 0..k {
            normal[a * k + b] = (0..n).map(|i| col(a, i) * col(b, i)).sum();
        }
        normal[a * k + a] += 1e-14;
        rhs[a] = (0..n).map(|i| col(a, i) * g[i]).sum();
    }
    let Some(y) = solve_dense(&mut normal, &mut rhs, k, LU_TINY_REL) else {
        return f64::INFINITY;
    };
    let mut mu = vec![0.0; n];
    for (j, &i) in active.iter().enumerate() {
        mu[i] = y[m + j];
    }
    kkt_residual(
        qp,
        &QpSolution {
            x: x.to_vec(),
            nu: y[..m].to_vec(),
            mu,
            iterations: 0,
        },
    )
}

/// Solves `qp` from the feasible start `x0`.
///
/// Returns: the minimiser and multipliers, or why not (see [`QpError`]).
pub fn solve(qp: &Qp, x0: &[f64]) -> Result<QpSolution, QpError> {
    qp.check_shape(x0)?;
    let (n, m) = (qp.n, qp.m());
    let scale = qp.scale();
    let tol = TOL * scale;
    let mut x = x0.to_vec();
    let x_scale = 1.0f64.max(x.iter().fold(0.0f64, |s, v| s.max(v.abs())));
    if !feasible_start(qp, &x, scale, x_scale) {
        return Err(QpError::InfeasibleStart);
    }
    // Working set: the bounds held at zero.
    let mut working: Vec<bool> = (0..n).map(|i| qp.bounded[i] && x[i] <= 0.0).collect();
    for i in 0..n {
        if working[i] {
            x[i] = 0.0;
        }
    }
    let limit = 20 * (n + m) + 50;
    // After a full step the point minimises the model on the working set;
    // a second step there would only be rounding (near-singular free
    // columns), so the multipliers are checked instead.
    let mut at_subspace_min = false;
    for iteration in 1..=limit {
        let g = qp.gradient(&x);
        let free: Vec<usize> = (0..n).filter(|&i| !working[i]).collect();
        let (p_free, nu) = equality_step(qp, &free, &g)?;
        let step_norm = p_free.iter().fold(0.0f64, |s, v| s.max(v.abs()));
        if at_subspace_min || step_norm <= STEP_TOL * x_scale {
            let (mu, most_negative) = bound_multipliers(qp, &working, &g, &nu, tol);
            match most_negative {
                None => {
                    return Ok(QpSolution {
                        x,
                        nu,
                        mu,
                        iterations: iteration,
                    })
                }
                Some((i, _)) => {
                    working[i] = false;
                    at_subspace_min = false;
                }
            }
            continue;
        }
        let (alpha, blocking) = longest_step(qp, &free, &p_free, &x);
        for (k, &i) in free.iter().enumerate() {
            x[i] += alpha * p_free[k];
        }
        match blocking {
            Some(i) => {
                x[i] = 0.0;
                working[i] = true;
            }
            None => at_subspace_min = true,
        }
    }
    Err(QpError::IterationLimit)
}

/// Whether `x` is a feasible start: finite, bounded variables ≥ 0 and the
/// equalities held (to rounding).
fn feasible_start(qp: &Qp, x: &[f64], scale: f64, x_scale: f64) -> bool {
    !(x.iter()
        .zip(&qp.bounded)
        .any(|(v, &b)| b && *v < -1e-9 * x_scale)
        || !x.iter().all(|v| v.is_finite())
        || qp
            .equality_residual(x)
            .iter()
            .any(|r| r.abs() > 1e-7 * scale * x_scale))
}

/// The multipliers of the working bounds, μ = g − Aᵀν, and the most
/// negative one below −`tol` (the bound to release), if any.
fn bound_multipliers(
    qp: &Qp,
    working: &[bool],
    g: &[f64],
    nu: &[f64],
    tol: f64,
) -> (Vec<f64>, Option<(usize, f64)>) {
    let (n, m) = (qp.n, qp.m());
    let mut mu = vec![0.0; n];
    let mut most_negative: Option<(usize, f64)> = None;
    for i in 0..n {
        if !working[i] {
            continue;
        }
        let at_nu: f64 = (0..m).map(|r| qp.a[r * n + i] * nu[r]).sum();
        mu[i] = g[i] - at_nu;
        if mu[i] < -tol && most_negative.is_none_or(|(_, v)| mu[i] < v) {
            most_negative = Some((i, mu[i]));
        }
    }
    (mu, most_negative)
}

/// The longest feasible step along `p_free` (at most 1) from `x`, and the
/// bound that blocks it.
fn longest_step(qp: &Qp, free: &[usize], p_free: &[f64], x: &[f64]) -> (f64, Option<usize>) {
    let mut alpha = 1.0;
    let mut blocking = None;
    for (k, &i) in free.iter().enumerate() {
        let p = p_free[k];
        if qp.bounded[i] && p < 0.0 {
            let a = -x[i] / p;
            if a < alpha {
                alpha = a;
                blocking = Some(i);
            }
        }
    }
    (alpha, blocking)
}

/// The step p on the free variables that minimises the model with A p = 0,
/// and the equality multipliers ν: solves
/// `[H_FF  A_Fᵀ; A_F  −δI] [p; −ν] = [−g_F; 0]`.
fn equality_step(qp: &Qp, free: &[usize], g: &[f64]) -> Result<(Vec<f64>, Vec<f64>), QpError> {
    let (n, m) = (qp.n, qp.m());
    let k = free.len();
    let size = k + m;
    let mut mat = vec![0.0; size * size];
    let mut rhs = vec![0.0; size];
    for (r, &i) in free.iter().enumerate() {
        for (c, &j) in free.iter().enumerate() {
            mat[r * size + c] = qp.h[i * n + j];
        }
        for e in 0..m {
            let a = qp.a[e * n + i];
            mat[r * size + k + e] = a;
            mat[(k + e) * size + r] = a;
        }
        rhs[r] = -g[i];
    }
    // Exact first; with the ridge only if the free columns lose rank.
    let sol = match solve_dense(&mut mat.clone(), &mut rhs.clone(), size, LU_TINY_REL) {
        Some(s) => s,
        None => {
            let ridge = DUAL_RIDGE * qp.scale();
            for e in 0..m {
                mat[(k + e) * size + k + e] = -ridge;
            }
            solve_dense(&mut mat, &mut rhs, size, LU_TINY_REL).ok_or(QpError::Singular)?
        }
    };
    let p = sol[..k].to_vec();
    let nu = sol[k..].iter().map(|v| -v).collect();
    Ok((p, nu))
}
