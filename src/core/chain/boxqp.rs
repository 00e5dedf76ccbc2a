//! The static optimisation of a chain model as a small convex problem:
//!
//! ```text
//! minimise   ½ Σ w_i x_i²
//! subject to A x = b  (a few rows: one per independent coordinate),
//!            lo_i ≤ x_i ≤ hi_i
//! ```
//!
//! Solved on its dual, which has one unknown per row of A: for given
//! multipliers λ the minimiser is `x_i(λ) = clip((Aᵀλ)_i / w_i, lo_i,
//! hi_i)`, the dual is concave and piecewise quadratic, and a Newton step
//! on the free variables (semi-smooth Newton, with a backtracking line
//! search) reaches its maximum in a few iterations. With six rows that is
//! a 6 × 6 solve per iteration, whatever the number of muscles.
//!
//! Returns: the minimiser, or [`BoxQpError::Infeasible`] with the least
//! residual reached when no x within the bounds meets `A x = b` (the
//! dual then grows without bound).
//!
//! Layer: statics (tests/layers.rs reads this line).

/// The problem; `a` is row-major, `rows × n`.
#[derive(Debug, Clone)]
pub struct BoxQp {
    pub rows: usize,
    pub n: usize,
    pub a: Vec<f64>,
    pub b: Vec<f64>,
    pub w: Vec<f64>,
    pub lo: Vec<f64>,
    pub hi: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct BoxQpSolution {
    pub x: Vec<f64>,
    pub multipliers: Vec<f64>,
    /// max |A x − b|.
    pub residual: f64,
    pub iterations: usize,
}

#[derive(Debug, Clone, PartialEq)]
pub enum BoxQpError {
    /// No x within the bounds meets the equalities; the smallest residual
    /// max |A x − b| the iterations reached (an upper bound on the
    /// least possible).
    Infeasible { residual: f64 },
}

const MAX_ITERATIONS: usize = 500;

impl BoxQp {
    fn x_of(&self, lambda: &[f64], x: &mut [f64], free: &mut [bool]) {
        for i in 0..self.n {
            let s: f64 = lambda
                .iter()
                .enumerate()
                .map(|(r, l)| self.a[r * self.n + i] * l)
                .sum();
            let v = s / self.w[i];
            x[i] = v.clamp(self.lo[i], self.hi[i]);
            free[i] = v > self.lo[i] && v < self.hi[i];
        }
    }

    fn residual(&self, x: &[f64], r: &mut [f64]) {
        for (k, rk) in r.iter_mut().enumerate() {
            let row = &self.a[k * self.n..(k + 1) * self.n];
            *rk = self.b[k] - row.iter().zip(x).map(|(a, x)| a * x).sum::<f64>();
        }
    }

    /// The dual function at λ.
    fn dual(&self, lambda: &[f64], x: &mut [f64], free: &mut [bool], r: &mut [f64]) -> f64 {
        self.x_of(lambda, x, free);
        self.residual(x, r);
        let primal: f64 = x.iter().zip(&self.w).map(|(x, w)| 0.5 * w * x * x).sum();
        primal + lambda.iter().zip(r.iter()).map(|(l, r)| l * r).sum::<f64>()
    }

    /// Solves the problem to `tol` on max |A x − b|.
    pub fn solve(&self, tol: f64) -> Result<BoxQpSolution, BoxQpError> {
        let (k, n) = (self.rows, self.n);
        let mut lambda = vec![0.0; k];
        let (mut x, mut free, mut r) = (vec![0.0; n], vec![false; n], vec![0.0; k]);
        let mut g = self.dual(&lambda, &mut x, &mut free, &mut r);
        let mut best = f64::INFINITY;
        // The ridge: a small fraction of the mean diagonal of A W⁻¹ Aᵀ.
        let diag: f64 = (0..n)
            .map(|i| (0..k).map(|r| self.a[r * n + i].powi(2)).sum::<f64>() / self.w[i])
            .sum();
        let ridge = 1e-12 * diag / k.max(1) as f64 + 1e-300;
        // At λ = 0 every variable sits on a bound; the first step treats
        // them all as free, so that it has the problem's own scale.
        free.iter_mut().for_each(|f| *f = true);
        let mut mu = ridge;
        for it in 0..MAX_ITERATIONS {
            let res = r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            best = best.min(res);
            if res <= tol {
                return Ok(BoxQpSolution {
                    x,
                    multipliers: lambda,
                    residual: res,
                    iterations: it,
                });
            }
            // Damped Newton (Levenberg–Marquardt on the dual): a step that
            // does not raise the dual enough is retried with a larger
            // damping μ, which turns it towards the gradient, so every
            // iteration makes progress; μ shrinks again after a full step.
            let (mut xt, mut ft, mut rt) = (x.clone(), free.clone(), r.clone());
            let mut accepted = false;
            for _ in 0..60 {
                let step = self.newton_step(&free, &r, mu);
                let slope: f64 = step.iter().zip(&r).map(|(s, r)| s * r).sum();
                let trial: Vec<f64> = lambda.iter().zip(&step).map(|(l, s)| l + s).collect();
                let gt = self.dual(&trial, &mut xt, &mut ft, &mut rt);
                // Near the optimum the dual's rise drowns in rounding; a
                // step that halves the residual is taken then.
                let rt_max = rt.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                if gt >= g + 1e-4 * slope || rt_max < 0.5 * res {
                    lambda = trial;
                    g = gt;
                    accepted = true;
                    mu = (mu * 0.1).max(ridge);
                    break;
                }
                mu *= 10.0;
            }
            if !accepted {
                break;
            }
            std::mem::swap(&mut x, &mut xt);
            std::mem::swap(&mut free, &mut ft);
            std::mem::swap(&mut r, &mut rt);
        }
        Err(BoxQpError::Infeasible { residual: best })
    }

    /// (A D Aᵀ + μ I)⁻¹ r, D the inverse weights of the free variables.
    fn newton_step(&self, free: &[bool], r: &[f64], mu: f64) -> Vec<f64> {
        let (k, n) = (self.rows, self.n);
        let mut h = vec![0.0; k * k];
        for i in (0..n).filter(|&i| free[i]) {
            for p in 0..k {
                let api = self.a[p * n + i] / self.w[i];
                for q in 0..k {
                    h[p * k + q] += api * self.a[q * n + i];
                }
            }
        }
        for p in 0..k {
            h[p * k + p] += mu;
        }
        solve_spd(&mut h, r.to_vec(), k)
    }
}

/// Solves H y = r for a symmetric positive definite H (Cholesky).
fn solve_spd(h: &mut [f64], mut y: Vec<f64>, k: usize) -> Vec<f64> {
    for j in 0..k {
        let mut d = h[j * k + j];
        for p in 0..j {
            d -= h[j * k + p] * h[j * k + p];
        }
        let d = d.max(1e-300).sqrt();
        h[j * k + j] = d;
        for i in j + 1..k {
            let mut s = h[i * k + j];
            for p in 0..j {
                s -= h[i * k + p] * h[j * k + p];
            }
            h[i * k + j] = s / d;
        }
    }
    for i in 0..k {
        let mut s = y[i];
        for p in 0..i {
            s -= h[i * k + p] * y[p];
        }
        y[i] = s / h[i * k + i];
    }
    for i in (0..k).rev() {
        let mut s = y[i];
        for p in i + 1..k {
            s -= h[p * k + i] * y[p];
        }
        y[i] = s / h[i * k + i];
    }
    y
}
