//! A small dense linear programme and its exact solution by the simplex
//! method of the `microlp` crate (docs/validation.md §Strength, the
//! solver's choice).
//!
//! ```text
//! maximise   t
//! subject to A x + b t = c,   lower_j ≤ x_j ≤ upper_j,   t ≥ 0
//! ```
//!
//! Behavior: the rows are the moment balances of the neck's free bodies,
//! the columns the muscle and ligament magnitudes (`x`) and the push `t`.
//! The bounds may be infinite (a ligament force has either sign).
//!
//! Returns: the maximiser, or why there is none.
//!
//! # Example
//! ```
//! use neckload::core::strength::lp::Lp;
//! // max t  s.t.  x0 + x1 − t = 0,  0 ≤ x0 ≤ 2,  0 ≤ x1 ≤ 3  →  t = 5
//! let lp = Lp {
//!     a: vec![vec![1.0, 1.0]],
//!     b: vec![-1.0],
//!     c: vec![0.0],
//!     lower: vec![0.0, 0.0],
//!     upper: vec![2.0, 3.0],
//! };
//! let s = lp.solve().expect("feasible");
//! assert!((s.t - 5.0).abs() < 1e-6); // rows hold to microlp's 1e-7
//! ```

use microlp::{ComparisonOp, OptimizationDirection, Problem};

/// The programme, one dense row per balance equation.
#[derive(Debug, Clone, PartialEq)]
pub struct Lp {
    /// Rows × columns of `x`.
    pub a: Vec<Vec<f64>>,
    /// The push's coefficient in each row.
    pub b: Vec<f64>,
    /// Each row's right-hand side.
    pub c: Vec<f64>,
    pub lower: Vec<f64>,
    pub upper: Vec<f64>,
}

/// The maximiser.
#[derive(Debug, Clone, PartialEq)]
pub struct LpSolution {
    pub x: Vec<f64>,
    pub t: f64,
}

/// Why the programme has no maximiser.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum LpError {
    /// No x within its bounds balances the rows even with t = 0: the
    /// muscles cannot hold the pose's own loads.
    Infeasible,
    /// The push can grow without bound (a direction no row constrains).
    Unbounded,
    /// A pad at its point cannot push along the direction (its moment about
    /// O would be too far off it).
    NoPush,
    /// The solver failed (its message).
    Solver(String),
}

impl std::fmt::Display for LpError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LpError::Infeasible => write!(f, "the muscles cannot hold the pose's own loads"),
            LpError::Unbounded => write!(f, "nothing limits the push in this direction"),
            LpError::NoPush => write!(f, "a pad at this point cannot push in this direction"),
            LpError::Solver(m) => write!(f, "the LP solver failed: {m}"),
        }
    }
}

impl Lp {
    /// Number of columns of `x`.
    pub fn columns(&self) -> usize {
        self.lower.len()
    }

    /// Solves the programme exactly (simplex).
    pub fn solve(&self) -> Result<LpSolution, LpError> {
        let mut p = Problem::new(OptimizationDirection::Maximize);
        let vars: Vec<_> = (0..self.columns())
            .map(|j| p.add_var(0.0, (self.lower[j], self.upper[j])))
            .collect();
        let t = p.add_var(1.0, (0.0, f64::INFINITY));
        for (r, row) in self.a.iter().enumerate() {
            let mut expr: Vec<_> = vars
                .iter()
                .zip(row)
                .filter(|(_, a)| **a != 0.0)
                .map(|(v, a)| (*v, *a))
                .collect();
            if self.b[r] != 0.0 {
                expr.push((t, self.b[r]));
            }
            p.add_constraint(&expr[..], ComparisonOp::Eq, self.c[r]);
        }
        let outcome = p.solve().map_err(|e| match e {
            microlp::Error::Infeasible => LpError::Infeasible,
            microlp::Error::Unbounded => LpError::Unbounded,
            other => LpError::Solver(other.to_string()),
        })?;
        let s = outcome
            .into_solution()
            .map_err(|_| LpError::Solver("interrupted".to_string()))?;
        Ok(LpSolution {
            x: vars.iter().map(|v| s.var_value(*v)).collect(),
            t: s.var_value(t),
        })
    }

    /// The largest |A x + b t − c| over the rows.
    pub fn residual(&self, x: &[f64], t: f64) -> f64 {
        self.a
            .iter()
            .zip(&self.b)
            .zip(&self.c)
            .map(|((row, b), c)| {
                let lhs: f64 = row.iter().zip(x).map(|(a, x)| a * x).sum::<f64>() + b * t;
                (lhs - c).abs()
            })
            .fold(0.0, f64::max)
    }

    /// The programme with only the rows `rows` (a joint's own balance).
    pub fn rows(&self, rows: std::ops::Range<usize>) -> Lp {
        Lp {
            a: self.a[rows.clone()].to_vec(),
            b: self.b[rows.clone()].to_vec(),
            c: self.c[rows].to_vec(),
            lower: self.lower.clone(),
            upper: self.upper.clone(),
        }
    }
}
