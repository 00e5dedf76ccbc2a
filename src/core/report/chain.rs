//! Reports of a chain model's solution (HYOID): the readable table of
//! `neckload solve --model-name hyoid12` and its JSON (docs/json.md
//! §Chain models; schema 2, the lumped model's fields that apply plus the
//! chain's own, with the same meanings: compression and shear as
//! [`joint_load`] gives them).

use serde_json::{json, Value};

use super::json::JSON_SCHEMA;
use crate::core::chain::model::ChainModel;
use crate::core::chain::reactions::{joint_load, JointReaction};
use crate::core::chain::statics::{ChainLoads, ChainSolution};

/// Whether the joint of `child` is welded (no coordinate moves it: the
/// mandible on the skull), so that panels and plots may leave it out.
pub fn is_welded(model: &ChainModel, child: usize) -> bool {
    model.bodies[child].joint.is_empty()
}

/// A joint's name from its child: "C7–T1", "C1–C2", "C0–C1" (skull on
/// the atlas), "mandible" (welded).
pub fn joint_label(model: &ChainModel, child: usize) -> String {
    let child = &model.bodies[child];
    let parent = child
        .parent
        .map(|p| model.bodies[p].name.as_str())
        .unwrap_or("");
    let level = |n: &str| match n {
        "spine" | "t1" => "T1".to_string(),
        "skull" | "head" => "C0".to_string(),
        n => n
            .strip_prefix("cerv")
            .or_else(|| n.strip_prefix('c').filter(|k| k.parse::<u8>().is_ok()))
            .map(|k| format!("C{k}"))
            .unwrap_or_else(|| n.to_string()),
    };
    if child.name == "jaw" {
        return "mandible (welded)".into();
    }
    format!("{}–{}", level(&child.name), level(parent))
}

/// The text table: the pose, the joints, and every muscle above its
/// minimum activation.
pub fn chain_text(model: &ChainModel, s: &ChainSolution, reactions: &[JointReaction]) -> String {
    let mut out = format!("{}\n", model.name);
    out += "coordinates:";
    for (c, q) in model.coordinates.iter().zip(&s.kinematics.q_rad) {
        // No "-0.00°" for a coordinate at rounding distance from zero.
        let deg = q.to_degrees();
        let deg = if deg.abs() < 0.005 { 0.0 } else { deg };
        out += &format!(" {} {deg:.2}°", c.name);
    }
    out += "\n\njoint                     force N   compression N   AP shear N   lateral shear N   moment N·m\n";
    for j in reactions {
        let l = joint_load(model, &s.kinematics, j);
        // No "-0.0" for a value that prints as zero.
        let z = |v: f64| super::clean(v, 1);
        out += &format!(
            "{:24} {:8.1} {:15.1} {:12.1} {:17.1} {:12.2}\n",
            joint_label(model, j.child),
            j.force_n.length(),
            z(l.compression_n),
            z(l.shear_ap_n),
            z(l.shear_lateral_n),
            j.moment_nm.length()
        );
    }
    out += "(compression + squeezes the joint; shear: + when the body above pushes the one below forward / to the left)\n";
    if model.muscles.is_empty() {
        out += "\nstatic torque (what muscles must supply to hold the pose, N·m; + extends)\n";
        for (k, c) in model.coordinates.iter().enumerate() {
            let t = super::clean(-(s.gravity_nm[k] + s.bushing_nm[k]), 3);
            out += &format!("{:24} {t:8.3}\n", c.name);
        }
        return out;
    }
    out += "\nmuscle (above its minimum activation)         activation   force N   of full N\n";
    for (i, m) in model.muscles.iter().enumerate() {
        if s.activation[i] > m.minimum_activation + 1e-6 {
            out += &format!(
                "{:46} {:10.3} {:9.1} {:11.1}\n",
                m.label, s.activation[i], s.force_n[i], s.full_force_n[i]
            );
        }
    }
    let at_min = model
        .muscles
        .iter()
        .enumerate()
        .filter(|(i, m)| s.activation[*i] <= m.minimum_activation + 1e-6)
        .count();
    out += &format!("({at_min} more at their minimum activation)\n");
    out
}

/// The JSON document (schema 2; docs/json.md §Chain models).
pub fn chain_json(
    model: &ChainModel,
    s: &ChainSolution,
    reactions: &[JointReaction],
    loads: &ChainLoads,
) -> Value {
    let coordinates: serde_json::Map<String, Value> = model
        .coordinates
        .iter()
        .zip(&s.kinematics.q_rad)
        .map(|(c, q)| (c.name.clone(), json!(q.to_degrees())))
        .collect();
    // What the muscles (active and passive) must supply about each
    // coordinate: seed 001's static torque Ts (eqs. 4.33-4.41).
    let static_torque: serde_json::Map<String, Value> = model
        .coordinates
        .iter()
        .enumerate()
        .map(|(k, c)| (c.name.clone(), json!(-(s.gravity_nm[k] + s.bushing_nm[k]))))
        .collect();
    let muscles: Vec<Value> = model
        .muscles
        .iter()
        .enumerate()
        .map(|(i, m)| {
            json!({
                "name": m.name, "label": m.label, "group": m.group, "side": m.side,
                "activation": s.activation[i], "force_n": s.force_n[i],
                "passive_force_n": s.passive_force_n[i],
                "full_activation_force_n": s.full_force_n[i], "length_mm": s.paths.length_mm[i],
            })
        })
        .collect();
    let joints: Vec<Value> = reactions
        .iter()
        .map(|j| {
            let l = joint_load(model, &s.kinematics, j);
            json!({
                "joint": joint_label(model, j.child), "child": model.bodies[j.child].name,
                "centre_mm": j.centre_mm.to_array(), "force_n": j.force_n.to_array(),
                "moment_nm": j.moment_nm.to_array(),
                "joint_load": {
                    "compression_n": l.compression_n, "shear_ap_n": l.shear_ap_n,
                    "shear_lateral_n": l.shear_lateral_n,
                    "normal": l.normal.to_array(), "anterior": l.anterior.to_array(),
                },
            })
        })
        .collect();
    json!({
        "schema": JSON_SCHEMA,
        "model": model.name,
        "kind": "chain",
        "status": "ok",
        "criterion": s.options.criterion.name(),
        "coordinates_deg": coordinates,
        "static_torque_nm": static_torque,
        "loads": {
            "gravity_g": loads.acceleration_g.z,
            "acceleration_g": loads.acceleration_g.to_array(),
            "helmet": loads.helmet.map(|h| json!({ "mass_kg": h.mass_kg, "com_mm": h.com_mm.to_array() })),
            // Options, kept where schema 1 put them (docs/json.md).
            "passive_fibres": s.options.passive_fibres,
            "fibre_force": s.options.fibre_force.name(),
        },
        "muscles": muscles,
        "joints": joints,
    })
}

/// The CSV header of a chain model's sweep: the head angles, every
/// coordinate, the status, every muscle's force, every joint's force,
/// compression, AP and lateral shear (the lumped model's column names).
pub fn chain_csv_header(model: &ChainModel, joints: &[String]) -> String {
    let mut cols: Vec<String> = vec!["beta_deg".into(), "alpha_deg".into(), "gamma_deg".into()];
    cols.extend(model.coordinates.iter().map(|c| format!("{}_deg", c.name)));
    cols.push("status".into());
    cols.extend(model.muscles.iter().map(|m| format!("{}_n", m.name)));
    for j in joints {
        cols.push(format!("{j}_force_n"));
        cols.push(format!("{j}_compression_n"));
        cols.push(format!("{j}_shear_ap_n"));
        cols.push(format!("{j}_shear_lateral_n"));
    }
    cols.join(",") + "\n"
}

/// The joints' names in CSV column names (`C0-C1`, …), in the order
/// [`joint_reactions`](crate::core::chain::reactions::joint_reactions) gives them.
pub fn csv_joint_names(model: &ChainModel) -> Vec<String> {
    (0..model.bodies.len())
        .filter(|&b| model.bodies[b].parent.is_some())
        .map(|b| {
            let label = joint_label(model, b).replace('–', "-");
            label.split(' ').next().unwrap_or_default().to_string()
        })
        .collect()
}

/// One row: the pose's values, or `beyond-strength` and empty cells.
pub fn chain_csv_row(
    model: &ChainModel,
    angles_deg: [f64; 3],
    q_rad: &[f64],
    solved: Option<(&ChainSolution, &[JointReaction])>,
    joints: usize,
) -> String {
    // The one CSV number format (`csv::fmt_num`); angles to 1e-9°, as
    // the 1991 model's.
    let num = super::csv::fmt_num;
    let deg = |v: f64| num(super::round_deg(v));
    let mut cells: Vec<String> = angles_deg.iter().map(|v| deg(*v)).collect();
    cells.extend(q_rad.iter().map(|q| deg(q.to_degrees())));
    match solved {
        Some((s, reactions)) => {
            cells.push("ok".into());
            cells.extend(s.force_n.iter().map(|f| num(*f)));
            for j in reactions {
                let l = joint_load(model, &s.kinematics, j);
                cells.push(num(j.force_n.length()));
                cells.push(num(l.compression_n));
                cells.push(num(l.shear_ap_n));
                cells.push(num(l.shear_lateral_n));
            }
        }
        None => {
            cells.push("beyond-strength".into());
            cells.extend(std::iter::repeat_n(
                String::new(),
                model.muscles.len() + 4 * joints,
            ));
        }
    }
    cells.join(",") + "\n"
}
