//! The paper's Table 1 (FK and FR in nine poses) and our comparison with it.

use super::error::InputError;
use super::kinematics::Pose;
use super::model::Model;
use super::statics::{Loads, Solution};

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

/// Solves every Table 1 pose with the model's default loads.
pub fn compare(model: &Model) -> Result<Vec<Table1Row>, InputError> {
    let loads = Loads::default_for(model);
    TABLE1
        .iter()
        .map(|c| {
            let s = Solution::solve(
                model,
                Pose::from_deg(c.beta_deg, c.alpha_deg, c.gamma_deg),
                loads,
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

/// The comparison as a Markdown table, with the means.
pub fn format_markdown(rows: &[Table1Row]) -> String {
    let mut s = String::new();
    s.push_str("| case | FK paper (N) | FK neckload (N) | ΔFK | FR paper (N) | FR neckload (N) | ΔFR | FK:FR paper | FK:FR neckload |\n");
    s.push_str("| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
    let num = |v: Option<f64>| v.map_or("no solution".to_string(), |v| format!("{v:.1}"));
    let pct = |v: Option<f64>| v.map_or("—".to_string(), |v| format!("{:+.1} %", v * 100.0));
    for r in rows {
        let ratio = match (r.fk_n, r.fr_n) {
            (Some(k), Some(f)) if k > 0.0 => format!("1:{:.2}", f / k),
            _ => "—".into(),
        };
        s.push_str(&format!(
            "| {} | {:.0} | {} | {} | {:.0} | {} | {} | 1:{:.2} | {} |\n",
            r.case.label,
            r.case.fk_paper_n,
            num(r.fk_n),
            pct(r.fk_rel_diff()),
            r.case.fr_paper_n,
            num(r.fr_n),
            pct(r.fr_rel_diff()),
            r.case.fr_paper_n / r.case.fk_paper_n,
            ratio
        ));
    }
    let worst = |f: fn(&Table1Row) -> Option<f64>| {
        rows.iter().filter_map(f).map(f64::abs).fold(0.0, f64::max)
    };
    s.push_str(&format!(
        "\nMean |ΔFK| = {:.1} % (worst {:.1} %), mean |ΔFR| = {:.1} % (worst {:.1} %); mean FK:FR = 1:{:.2} (paper 1:{:.2}).\n",
        100.0 * mean_abs(rows, Table1Row::fk_rel_diff),
        100.0 * worst(Table1Row::fk_rel_diff),
        100.0 * mean_abs(rows, Table1Row::fr_rel_diff),
        100.0 * worst(Table1Row::fr_rel_diff),
        mean_ratio(rows, |r| r.fk_n.zip(r.fr_n)),
        mean_ratio(rows, |r| Some((r.case.fk_paper_n, r.case.fr_paper_n))),
    ));
    s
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

/// Straight against wrapped lines of action, pose by pose: FK and FR with
/// `paper` paths and with `wrapped` paths, and the relative change.
pub fn format_paths_markdown(paper: &[Table1Row], wrapped: &[Table1Row]) -> String {
    let mut s = String::new();
    s.push_str("| case | FK paper paths (N) | FK wrapped (N) | change | FR paper paths (N) | FR wrapped (N) | change |\n");
    s.push_str("| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n");
    let num = |v: Option<f64>| v.map_or("no solution".to_string(), |v| format!("{v:.1}"));
    let change = |a: Option<f64>, b: Option<f64>| match (a, b) {
        (Some(a), Some(b)) if a > 0.0 => format!("{:+.1} %", (b - a) / a * 100.0),
        _ => "—".to_string(),
    };
    for (p, w) in paper.iter().zip(wrapped) {
        s.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} | {} |\n",
            p.case.label,
            num(p.fk_n),
            num(w.fk_n),
            change(p.fk_n, w.fk_n),
            num(p.fr_n),
            num(w.fr_n),
            change(p.fr_n, w.fr_n)
        ));
    }
    s.push_str(&format!(
        "\nWith wrapped paths: mean |ΔFK| against the paper = {:.1} %, mean |ΔFR| = {:.1} %.\n",
        100.0 * mean_abs(wrapped, Table1Row::fk_rel_diff),
        100.0 * mean_abs(wrapped, Table1Row::fr_rel_diff),
    ));
    s
}
