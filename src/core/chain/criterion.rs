//! How a chain model's load is shared among its muscles: the static
//! optimisation's objective (docs/model.md §HYOID statics).
//!
//! - **Σ activation²** — OpenSim's StaticOptimization (activation exponent
//!   2), the default, verified against OpenSim.
//! - **Σ stress²** — Σ (F/PCSA)² of the active forces (Crowninshield and
//!   Brand's criterion, as the paper's model's `min-stress2`): with HYOID's
//!   PCSA ∝ maximum isometric force, each activation weighted by its
//!   active force–length factor squared.
//! - **min max activation** — the least largest activation (AnyBody's
//!   min/max, Rasmussen et al. 2001), then, among the activations that
//!   reach it, Σ activation² (its solution is otherwise not unique).
//!
//! Layer: statics (tests/layers.rs reads this line).

use microlp::{ComparisonOp, OptimizationDirection, Problem};

/// A chain model's load-sharing criterion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ChainCriterion {
    #[default]
    Activation2,
    Stress2,
    MinMaxActivation,
}

impl ChainCriterion {
    pub const ALL: [ChainCriterion; 3] = [
        ChainCriterion::Activation2,
        ChainCriterion::Stress2,
        ChainCriterion::MinMaxActivation,
    ];

    /// The name in links, JSON and on the command line (`--criterion`).
    pub fn name(self) -> &'static str {
        match self {
            ChainCriterion::Activation2 => "min-activation2",
            ChainCriterion::Stress2 => "min-stress2",
            ChainCriterion::MinMaxActivation => "min-max-activation",
        }
    }

    pub fn label(self) -> &'static str {
        match self {
            ChainCriterion::Activation2 => "Σ activation² (OpenSim)",
            ChainCriterion::Stress2 => "Σ stress²",
            ChainCriterion::MinMaxActivation => "min max activation",
        }
    }

    pub fn description(self) -> &'static str {
        match self {
            ChainCriterion::Activation2 => "minimise the sum of squared activations: OpenSim's static optimisation, checked against it",
            ChainCriterion::Stress2 => "minimise the sum of squared muscle stresses F/PCSA (Crowninshield and Brand 1981): a muscle far from its optimal length is spared",
            ChainCriterion::MinMaxActivation => "minimise the largest activation (AnyBody's min/max), then the sum of squared activations among those that reach it",
        }
    }

    pub fn parse(s: &str) -> Option<ChainCriterion> {
        ChainCriterion::ALL.into_iter().find(|c| c.name() == s)
    }

    /// The weights of Σ w a² for muscles whose force at full activation is
    /// `full_n` of `max_n`.
    pub fn weights(self, full_n: &[f64], max_n: &[f64]) -> Vec<f64> {
        match self {
            ChainCriterion::Stress2 => full_n
                .iter()
                .zip(max_n)
                // A muscle slack at full activation would cost nothing:
                // a floor keeps the objective strictly convex.
                .map(|(f, m)| (f / m).powi(2).max(1e-6))
                .collect(),
            _ => vec![1.0; full_n.len()],
        }
    }
}

/// The least t with `A a = b`, `lo_i ≤ a_i ≤ t ≤ 1` (A row-major, `rows ×
/// n`): the min/max criterion's first stage, an LP (microlp's simplex).
///
/// Returns: `None` if no activations of at most 1 meet the rows.
pub fn least_max_activation(a: &[f64], rows: usize, b: &[f64], lo: &[f64]) -> Option<f64> {
    let n = lo.len();
    let mut p = Problem::new(OptimizationDirection::Minimize);
    let vars: Vec<_> = lo.iter().map(|l| p.add_var(0.0, (*l, 1.0))).collect();
    let floor = lo.iter().copied().fold(0.0, f64::max);
    let t = p.add_var(1.0, (floor, 1.0));
    for r in 0..rows {
        let expr: Vec<_> = (0..n)
            .filter(|&i| a[r * n + i] != 0.0)
            .map(|i| (vars[i], a[r * n + i]))
            .collect();
        p.add_constraint(&expr[..], ComparisonOp::Eq, b[r]);
    }
    for v in &vars {
        p.add_constraint([(*v, 1.0), (t, -1.0)], ComparisonOp::Le, 0.0);
    }
    let s = p.solve().ok()?.into_solution().ok()?;
    Some(s.var_value(t))
}
