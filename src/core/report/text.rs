//! The solution as a readable text table (`neckload solve`).

use std::fmt::Write as _;

use super::{clean, status_message};
use crate::core::capacity::MuscleCapacity;
use crate::core::ids::Angle;
use crate::core::model::{Model, Unknown};
use crate::core::statics::Solution;

/// The solution as a readable text table.
pub fn to_text(model: &Model, sol: &Solution) -> String {
    let p = sol.kin.pose;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "neckload — {}\npose: β = {:.2}°, α = {:.2}°, γ = {:.2}°   loads: head {:.1} N, G = ({:.2}, {:.2}, {:.2}){}",
        model.name,
        p.deg(Angle::Beta),
        p.deg(Angle::Alpha),
        p.deg(Angle::Gamma),
        sol.loads.head_weight_n,
        sol.loads.acceleration_g.x,
        sol.loads.acceleration_g.y,
        sol.loads.acceleration_g.z,
        sol.loads
            .helmet
            .map(|h| format!(", helmet {:.2} kg at ({:.1}, {:.1}, {:.1}) mm", h.mass_kg, h.com_head_mm.x, h.com_head_mm.y, h.com_head_mm.z))
            .unwrap_or_default()
    );
    let _ = writeln!(
        s,
        "criterion: {} — {}{}",
        sol.criterion.name(),
        sol.criterion.description(),
        if sol.loads.segment_weights {
            "\nsegment weights: C1–C7 included (001 Table 4.1)"
        } else {
            ""
        }
    );
    if let Some(m) = status_message(model, sol) {
        let _ = writeln!(s, "STATUS: INFEASIBLE — {m}");
    } else {
        let _ = writeln!(s, "status: ok");
    }
    if let Ok(a) = crate::core::validity::assess(model, sol) {
        let tag = if a.validity.credible() {
            "validity"
        } else {
            "VALIDITY"
        };
        let _ = writeln!(s, "{tag}: {}", a.message(model));
    }
    if sol.steps.iter().flatten().any(|r| r.criterion_fallback) {
        let _ = writeln!(s, "WARNING: the criterion's optimiser failed on a step; that step keeps the paper's subset");
    }
    let neutral = crate::core::capacity::neutral_lengths_mm(model, sol.options.paths);
    let caps = crate::core::capacity::capacities(
        model,
        sol,
        neutral,
        crate::core::capacity::Stress::Table003,
    );
    if let Some(m) = crate::core::capacity::over_capacity_message(
        model,
        &crate::core::capacity::over_capacity(model, sol, &caps),
    ) {
        let _ = writeln!(s, "WARNING: {m}");
    }
    let _ = writeln!(s, "\njoint coordinates:");
    for (c, v) in model.couplings.iter().zip(&sol.kin.coordinates) {
        let _ = writeln!(
            s,
            "  {:<10} {:>9.3} {:<3}  {}",
            c.name,
            clean(*v, 3),
            c.unit.name(),
            c.label
        );
    }
    for i in 0..model.steps.len() {
        write_step(&mut s, model, sol, i, &caps);
    }
    s
}

/// Step `i`: its chosen unknowns, every unknown's force (with its share of
/// capacity) and the joint reaction.
fn write_step(
    s: &mut String,
    model: &Model,
    sol: &Solution,
    i: usize,
    caps: &[Option<MuscleCapacity>],
) {
    let step = &model.steps[i];
    let w = sol.loads.head_weight_n;
    let _ = writeln!(s, "\n{} ({}):", step.label, step.name);
    let Some(r) = sol.steps[i] else {
        let _ = writeln!(s, "  not solved");
        return;
    };
    let chosen: Vec<&str> = r.chosen.iter().map(|u| model.unknown_name(*u)).collect();
    let _ = writeln!(
        s,
        "  chosen: {}  ({} of {} subsets feasible)",
        chosen.join(", "),
        r.feasible_subsets,
        step.subsets.len()
    );
    for u in &step.unknowns {
        let (name, label, v, cap) = match *u {
            Unknown::Muscle(m) => (
                &model.muscles[m].name,
                &model.muscles[m].label,
                sol.muscle_n[m],
                caps[m],
            ),
            Unknown::Ligament(c) => (
                &model.ligaments[c].name,
                &model.ligaments[c].label,
                sol.ligament_n[c],
                None,
            ),
        };
        let cap = cap.map_or(String::new(), |c| {
            format!(
                "{:>4.0} % of {:>5.0} N",
                c.used(v.max(0.0)) * 100.0,
                c.capacity_n
            )
        });
        let _ = writeln!(
            s,
            "  {:<6} {:>9.2} N {:>7} {:>17}  {}",
            name,
            clean(v, 2),
            times_head(v, w),
            cap,
            label
        );
    }
    let rn = r.reaction_n;
    let _ = writeln!(
        s,
        "  {:<6} {:>9.2} N {:>7}  {} = ({:.2}, {:.2}, {:.2}) N",
        step.reaction.name,
        rn.length(),
        times_head(rn.length(), w),
        step.reaction.label,
        clean(rn.x, 2),
        clean(rn.y, 2),
        clean(rn.z, 2)
    );
    if let Some(j) = sol.joint_load(model, i) {
        let _ = writeln!(
            s,
            "         compression {:.2} N, shear {:+.2} N anterior, {:+.2} N left (the joint's own frame, docs/model.md §Joint frames)",
            clean(j.compression_n, 2),
            clean(j.shear_ap_n, 2),
            clean(j.shear_lateral_n, 2)
        );
    }
}

fn times_head(v: f64, w: f64) -> String {
    if w > 0.0 {
        format!("{:.2}×W", clean(v / w, 2))
    } else {
        String::new()
    }
}
