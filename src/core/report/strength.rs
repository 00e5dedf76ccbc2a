//! The strength study as text (`neckload strength`) and JSON
//! (docs/json.md §Strength; schema 1).

use std::collections::BTreeMap;
use std::fmt::Write;

use serde::Serialize;

use super::json::JSON_SCHEMA;
use super::round_deg;
use crate::core::ids::Angle;
use crate::core::strength::lp::LpError;
use crate::core::strength::{measured, DirectionStrength, Push, StrengthSetup, Study};

#[derive(Serialize)]
pub struct StrengthJson<'m> {
    pub schema: u32,
    pub model: &'m str,
    /// β, α, γ in degrees.
    pub pose_deg: [f64; 3],
    /// `moment` (strength in N·m) or `pad` (strength in N).
    pub push: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub pad_head_mm: Option<[f64; 3]>,
    pub paths: &'static str,
    pub stress_n_per_cm2: f64,
    pub head_weight_n: f64,
    pub acceleration_g: [f64; 3],
    pub principal: Vec<DirectionJson<'m>>,
    pub sphere: Vec<DirectionJson<'m>>,
}

#[derive(Serialize)]
pub struct DirectionJson<'m> {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub direction: Option<&'static str>,
    /// The muscles' moment on the head, unit, thorax frame.
    pub vector: [f64; 3],
    /// The push (N·m for a moment, N for a pad); null where there is none,
    /// with `reason`.
    pub strength: Option<f64>,
    /// Its moment along the direction about O (C7–T1) and B (C0–C1), N·m.
    pub about_o_nm: Option<f64>,
    pub about_b_nm: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    /// Each joint's ceiling, model step order.
    pub joints: Vec<JointCeilingJson<'m>>,
    /// The reaction's name of the joint that limits; null: the chain.
    pub limited_at: Option<&'m str>,
    /// The muscle, or mirror pair, whose capacity limits.
    pub limiting_muscles: Vec<&'m str>,
    /// Each muscle's force at the optimum (N).
    pub muscle_n: BTreeMap<&'m str, f64>,
    pub measured: Vec<MeasuredJson>,
}

/// What the muscles crossing one joint could hold, the other joints rigid.
#[derive(Serialize)]
pub struct JointCeilingJson<'m> {
    /// The joint reaction's name (FN, FK, FR).
    pub reaction: &'m str,
    pub label: &'m str,
    /// In the push's unit; null with `note` where it has none.
    pub ceiling: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

#[derive(Serialize)]
pub struct MeasuredJson {
    pub source: &'static str,
    pub mean_nm: f64,
    pub sd_nm: Option<f64>,
}

fn r3(v: f64) -> f64 {
    (v * 1e3).round() / 1e3
}

fn direction_json<'m>(setup: &StrengthSetup<'m>, d: &DirectionStrength) -> DirectionJson<'m> {
    let model = setup.model();
    let hold = d.chain.as_ref().ok();
    DirectionJson {
        direction: d.principal.map(|p| p.label()),
        vector: d.direction.to_array().map(r3),
        strength: hold.map(|h| r3(h.push)),
        about_o_nm: hold.map(|h| r3(h.about_o_nm)),
        about_b_nm: hold.map(|h| r3(h.about_b_nm)),
        reason: d.chain.as_ref().err().map(|e| e.to_string()),
        joints: model
            .steps
            .iter()
            .zip(&d.ceilings)
            .map(|(s, c)| JointCeilingJson {
                reaction: &s.reaction.name,
                label: &s.reaction.label,
                ceiling: c.as_ref().ok().map(|v| r3(*v)),
                note: c.as_ref().err().map(|e| e.to_string()),
            })
            .collect(),
        limited_at: d
            .limiting_joint
            .map(|k| model.steps[k].reaction.name.as_str()),
        limiting_muscles: d
            .limiting_muscles
            .iter()
            .map(|m| model.muscles[*m].name.as_str())
            .collect(),
        muscle_n: hold.map_or_else(BTreeMap::new, |h| {
            model
                .muscles
                .iter()
                .zip(&h.muscle_n)
                .map(|(m, f)| (m.name.as_str(), r3(*f)))
                .collect()
        }),
        measured: d.principal.map_or_else(Vec::new, |p| {
            measured(p)
                .map(|m| MeasuredJson {
                    source: m.source,
                    mean_nm: m.mean_nm,
                    sd_nm: m.sd_nm,
                })
                .collect()
        }),
    }
}

/// The study as JSON.
pub fn to_json<'m>(study: &Study<'_, 'm>) -> StrengthJson<'m> {
    let s = study.setup;
    let model = s.model();
    let loads = &s.sol.loads;
    StrengthJson {
        schema: JSON_SCHEMA,
        model: &model.name,
        pose_deg: Angle::ALL.map(|a| round_deg(s.sol.kin.pose.deg(a))),
        push: match s.push {
            Push::Moment => "moment",
            Push::Pad { .. } => "pad",
        },
        pad_head_mm: match s.push {
            Push::Pad { head_mm } => Some(head_mm.to_array()),
            Push::Moment => None,
        },
        paths: s.sol.options.paths.name(),
        stress_n_per_cm2: s.sol.options.stress.n_per_cm2(),
        head_weight_n: loads.head_weight_n,
        acceleration_g: loads.acceleration_g.to_array(),
        principal: study
            .principal
            .iter()
            .map(|d| direction_json(s, d))
            .collect(),
        sphere: study.others.iter().map(|d| direction_json(s, d)).collect(),
    }
}

/// A number or a dash.
fn num(v: Option<f64>, decimals: usize) -> String {
    v.map_or_else(|| "—".to_string(), |v| format!("{v:.decimals$}"))
}

/// One table row of a direction.
fn row(setup: &StrengthSetup<'_>, d: &DirectionStrength, name: &str) -> String {
    let model = setup.model();
    let hold = d.chain.as_ref().ok();
    let mut line = format!("| {name} | {} |", num(hold.map(|h| h.push), 1));
    if matches!(setup.push, Push::Pad { .. }) {
        let _ = write!(
            line,
            " {} | {} |",
            num(hold.map(|h| h.about_o_nm), 1),
            num(hold.map(|h| h.about_b_nm), 1)
        );
    }
    let at = match (&d.chain, d.limiting_joint) {
        (Err(e), _) => e.to_string(),
        (Ok(_), Some(k)) => model.steps[k].reaction.label.clone(),
        (Ok(_), None) => "the chain (no one joint)".to_string(),
    };
    let by: Vec<&str> = d
        .limiting_muscles
        .iter()
        .map(|m| model.muscles[*m].name.as_str())
        .collect();
    let by = if by.is_empty() {
        "—".to_string()
    } else {
        by.join(" + ")
    };
    let _ = write!(line, " {at} | {by} |");
    for c in &d.ceilings {
        let cell = match c {
            Ok(v) => format!("{v:.1}"),
            Err(LpError::Unbounded) => "∞ (FT)".to_string(),
            Err(LpError::Infeasible) => "cannot hold".to_string(),
            Err(LpError::NoPush) => "—".to_string(),
            Err(LpError::Solver(_)) => "solver failed".to_string(),
        };
        let _ = write!(line, " {cell} |");
    }
    line
}

/// The study as text: a markdown table of the principal directions with
/// the measured values, then the other directions.
pub fn to_text(study: &Study<'_, '_>) -> String {
    let s = study.setup;
    let model = s.model();
    let pose = s.sol.kin.pose;
    let pad = matches!(s.push, Push::Pad { .. });
    let mut out = String::new();
    let _ = writeln!(
        out,
        "Neck strength, {} — pose β = {}°, α = {}°, γ = {}°",
        model.name,
        round_deg(pose.deg(Angle::Beta)),
        round_deg(pose.deg(Angle::Alpha)),
        round_deg(pose.deg(Angle::Gamma))
    );
    let what = match s.push {
        Push::Moment => "the largest pure moment (N·m) the muscles can exert on the head".to_string(),
        Push::Pad { head_mm } => format!(
            "the largest force (N) the head can push against a pad at ({:.0}, {:.0}, {:.0}) mm of the head, and its moment about C7–T1 and C0–C1 (N·m)",
            head_mm.x, head_mm.y, head_mm.z
        ),
    };
    let loads = &s.sol.loads;
    let _ = writeln!(
        out,
        "{what}, every joint in balance, each muscle up to its capacity ({} N/cm², {} lines), head {:.0} N at {:.1} G{}.\n",
        s.sol.options.stress.n_per_cm2(),
        s.sol.options.paths.name(),
        loads.head_weight_n,
        loads.acceleration_g.length(),
        if loads.helmet.is_some() { " with a helmet" } else { "" }
    );
    let ceilings: Vec<String> = model
        .steps
        .iter()
        .map(|st| format!("{} alone", st.reaction.label))
        .collect();
    let unit = if pad { "N" } else { "N·m" };
    let mut head = format!("| direction | strength ({unit}) |");
    if pad {
        head.push_str(" about C7–T1 (N·m) | about C0–C1 (N·m) |");
    }
    let _ = writeln!(
        out,
        "{head} limited at | limiting muscle | {} | measured (N·m) |",
        ceilings.join(" | ")
    );
    let cols = head.matches('|').count() + 3 + ceilings.len();
    let _ = writeln!(out, "{}|", "|---".repeat(cols - 1));
    for d in &study.principal {
        let p = d.principal.map_or("", |p| p.label());
        let m: Vec<String> = d
            .principal
            .into_iter()
            .flat_map(measured)
            .map(|m| format!("{} ({})", m.value_label(), m.source))
            .collect();
        let _ = writeln!(out, "{} {} |", row(s, d, p), m.join("; "));
    }
    if !study.others.is_empty() {
        let _ = writeln!(out, "\n{} more directions (the muscles' moment on the head, x ventral, y left, z cranial):\n", study.others.len());
        let _ = writeln!(
            out,
            "{} limited at | limiting muscle | {} |",
            head.replace("direction", "direction (x, y, z)"),
            ceilings.join(" | ")
        );
        let _ = writeln!(out, "{}|", "|---".repeat(cols - 2));
        for d in &study.others {
            let u = d.direction;
            let name = format!("({:+.2}, {:+.2}, {:+.2})", u.x, u.y, u.z);
            let _ = writeln!(out, "{}", row(s, d, &name));
        }
    }
    out
}

/// The principal directions against the measured values, as
/// docs/validation.md §Strength shows them (a test keeps it current).
pub fn validation_table(study: &Study<'_, '_>) -> String {
    let s = study.setup;
    let model = s.model();
    let joints: Vec<String> = model
        .steps
        .iter()
        .map(|st| format!("{} alone", st.reaction.name))
        .collect();
    let mut out = format!(
        "| direction | model (N·m) | limited at | limiting muscle | {} | Fice 2014 | Vasavada 2001 | Mortensen 2018 (model) |\n",
        joints.join(" | ")
    );
    let _ = writeln!(out, "{}|", "|---".repeat(7 + joints.len()));
    for d in &study.principal {
        let Some(p) = d.principal else { continue };
        let cell = |src: &str| {
            measured(p)
                .find(|m| m.source.starts_with(src))
                .map_or("—".to_string(), |m| m.value_label())
        };
        let line = row(s, d, p.label());
        let _ = writeln!(
            out,
            "{} {} | {} | {} |",
            line,
            cell("Fice"),
            cell("Vasavada"),
            cell("Mortensen")
        );
    }
    out
}
