//! CSV rows of solutions: one row per pose of a sweep.

use super::{clean, round_deg};
use crate::core::ids::Angle;
use crate::core::ids::MuscleId;
use crate::core::model::{Model, Unknown};
use crate::core::statics::Solution;

/// CSV header for sweep rows.
pub fn csv_header(model: &Model) -> String {
    let mut cols: Vec<String> = vec![
        "beta_deg".into(),
        "alpha_deg".into(),
        "gamma_deg".into(),
        "status".into(),
    ];
    cols.extend(model.muscles.iter().map(|m| format!("{}_n", m.name)));
    cols.extend(model.ligaments.iter().map(|c| format!("{}_n", c.name)));
    for s in &model.steps {
        let r = &s.reaction.name;
        cols.extend([
            format!("{r}_n"),
            format!("{r}_x_n"),
            format!("{r}_y_n"),
            format!("{r}_z_n"),
        ]);
    }
    cols.extend(model.steps.iter().map(|s| format!("chosen_{}", s.name)));
    cols.push("criterion".into());
    // Appended, so that the columns before keep their places.
    for s in model.steps.iter().filter(|s| s.reaction.frame.is_some()) {
        let r = &s.reaction.name;
        cols.extend([
            format!("{r}_compression_n"),
            format!("{r}_shear_ap_n"),
            format!("{r}_shear_lateral_n"),
        ]);
    }
    cols.join(",")
}

/// One CSV row; cells of unsolved steps are empty.
pub fn csv_row(model: &Model, sol: &Solution) -> String {
    let p = sol.kin.pose;
    let mut cells: Vec<String> = vec![
        fmt_num(round_deg(p.deg(Angle::Beta))),
        fmt_num(round_deg(p.deg(Angle::Alpha))),
        fmt_num(round_deg(p.deg(Angle::Gamma))),
        if sol.is_ok() {
            "ok".into()
        } else {
            "infeasible".into()
        },
    ];
    let solved_step = |u: Unknown| sol.solved(model, u);
    for (i, _) in model.muscles.iter().enumerate() {
        cells.push(if solved_step(Unknown::Muscle(MuscleId(i))) {
            fmt_num(sol.muscle_n[i])
        } else {
            String::new()
        });
    }
    for (i, _) in model.ligaments.iter().enumerate() {
        cells.push(if solved_step(Unknown::Ligament(i)) {
            fmt_num(sol.ligament_n[i])
        } else {
            String::new()
        });
    }
    for r in &sol.steps {
        match r {
            Some(r) => cells.extend([
                fmt_num(r.reaction_n.length()),
                fmt_num(r.reaction_n.x),
                fmt_num(r.reaction_n.y),
                fmt_num(r.reaction_n.z),
            ]),
            None => cells.extend(std::iter::repeat_n(String::new(), 4)),
        }
    }
    for r in &sol.steps {
        cells.push(
            r.map(|r| {
                r.chosen
                    .iter()
                    .map(|u| model.unknown_name(*u))
                    .collect::<Vec<_>>()
                    .join("+")
            })
            .unwrap_or_default(),
        );
    }
    cells.push(sol.criterion.name().into());
    for (si, _) in model
        .steps
        .iter()
        .enumerate()
        .filter(|(_, s)| s.reaction.frame.is_some())
    {
        match sol.joint_load(model, si) {
            Some(j) => cells.extend([
                fmt_num(j.compression_n),
                fmt_num(j.shear_ap_n),
                fmt_num(j.shear_lateral_n),
            ]),
            None => cells.extend(std::iter::repeat_n(String::new(), 3)),
        }
    }
    cells.join(",")
}

/// A number in every CSV neckload writes (both models' sweeps): as many
/// digits as it takes to read back the same `f64`, and 0 (never -0) below
/// 5e-10.
pub fn fmt_num(v: f64) -> String {
    format!("{}", clean(v, 9))
}

/// The sweep as CSV (the rows of `neckload sweep`): a header, then one row
/// per solution.
pub fn sweep_csv(model: &Model, sols: &[Solution]) -> String {
    let mut text = csv_header(model);
    text.push('\n');
    for s in sols {
        text.push_str(&csv_row(model, s));
        text.push('\n');
    }
    text
}
