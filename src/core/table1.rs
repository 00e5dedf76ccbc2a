//! The paper's Table 1 (FK and FR in nine poses) and our comparison with it.

use super::error::InputError;
use super::kinematics::Pose;
use super::model::Model;
use super::options::SolveOptions;
use super::statics::{Loads, Solution};
use super::wrap::path::PathCache;

/// One row of Table 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Table1Case {
    pub label: &'static str,
    pub beta_deg: f64,
    pub alpha_deg: f64,
    pub gamma_deg: f64,
    /// FK printed in Table 1 (N).
    pub fk_paper_n: f64,
    /// FR printed in Table 1 (N).
    pub fr_paper_n: f64,
}

/// Table 1 of the paper, as printed.
pub const TABLE1: [Table1Case; 9] = [
    Table1Case {
        label: "neutral",
        beta_deg: 0.0,
        alpha_deg: 0.0,
        gamma_deg: 0.0,
        fk_paper_n: 68.0,
        fr_paper_n: 130.0,
    },
    Table1Case {
        label: "α = 25°",
        beta_deg: 0.0,
        alpha_deg: 25.0,
        gamma_deg: 0.0,
        fk_paper_n: 178.0,
        fr_paper_n: 274.0,
    },
    Table1Case {
        label: "α = 50°",
        beta_deg: 0.0,
        alpha_deg: 50.0,
        gamma_deg: 0.0,
        fk_paper_n: 262.0,
        fr_paper_n: 402.0,
    },
    Table1Case {
        label: "β = 40°",
        beta_deg: 40.0,
        alpha_deg: 0.0,
        gamma_deg: 0.0,
        fk_paper_n: 80.0,
        fr_paper_n: 287.0,
    },
    Table1Case {
        label: "β = −40°",
        beta_deg: -40.0,
        alpha_deg: 0.0,
        gamma_deg: 0.0,
        fk_paper_n: 38.0,
        fr_paper_n: 98.0,
    },
    Table1Case {
        label: "β = −80°",
        beta_deg: -80.0,
        alpha_deg: 0.0,
        gamma_deg: 0.0,
        fk_paper_n: 54.0,
        fr_paper_n: 315.0,
    },
    Table1Case {
        label: "γ = 25°",
        beta_deg: 0.0,
        alpha_deg: 0.0,
        gamma_deg: 25.0,
        fk_paper_n: 80.0,
        fr_paper_n: 136.0,
    },
    Table1Case {
        label: "γ = 50°",
        beta_deg: 0.0,
        alpha_deg: 0.0,
        gamma_deg: 50.0,
        fk_paper_n: 136.0,
        fr_paper_n: 231.0,
    },
    Table1Case {
        label: "γ = 75°",
        beta_deg: 0.0,
        alpha_deg: 0.0,
        gamma_deg: 75.0,
        fk_paper_n: 260.0,
        fr_paper_n: 260.0,
    },
];

/// Our result for one row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Table1Row {
    pub case: Table1Case,
    /// `None` where the pose has no tension-only solution.
    pub fk_n: Option<f64>,
    pub fr_n: Option<f64>,
}

impl Table1Row {
    /// (ours − paper) / paper for FK, as a fraction.
    pub fn fk_rel_diff(&self) -> Option<f64> {
        self.fk_n
            .map(|v| (v - self.case.fk_paper_n) / self.case.fk_paper_n)
    }
    /// (ours − paper) / paper for FR, as a fraction.
    pub fn fr_rel_diff(&self) -> Option<f64> {
        self.fr_n
            .map(|v| (v - self.case.fr_paper_n) / self.case.fr_paper_n)
    }
}

/// Solves every Table 1 pose with the model's default loads and `options`.
pub fn compare(model: &Model, options: &SolveOptions) -> Result<Vec<Table1Row>, InputError> {
    let loads = Loads::default_for(model);
    TABLE1
        .iter()
        .map(|c| {
            let s = Solution::solve_with(
                model,
                Pose::from_deg(c.beta_deg, c.alpha_deg, c.gamma_deg),
                loads,
                options,
                &mut PathCache::default(),
            )?;
            Ok(Table1Row {
                case: *c,
                fk_n: s.reaction_n(model, "FK").map(|v| v.length()),
                fr_n: s.reaction_n(model, "FR").map(|v| v.length()),
            })
        })
        .collect()
}

/// Mean of |relative difference| over the rows that solved.
pub fn mean_abs(rows: &[Table1Row], f: impl Fn(&Table1Row) -> Option<f64>) -> f64 {
    let v: Vec<f64> = rows.iter().filter_map(&f).map(f64::abs).collect();
    if v.is_empty() {
        0.0
    } else {
        v.iter().sum::<f64>() / v.len() as f64
    }
}

/// Mean of FR/FK over the rows.
pub fn mean_ratio(rows: &[Table1Row], f: impl Fn(&Table1Row) -> Option<(f64, f64)>) -> f64 {
    let v: Vec<f64> = rows
        .iter()
        .filter_map(f)
        .filter(|(k, _)| *k > 0.0)
        .map(|(k, r)| r / k)
        .collect();
    if v.is_empty() {
        0.0
    } else {
        v.iter().sum::<f64>() / v.len() as f64
    }
}
