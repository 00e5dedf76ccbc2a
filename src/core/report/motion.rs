//! A simulation's trajectory as CSV (`neckload simulate`): per output
//! time, T1's pulse, every independent coordinate, and the head relative
//! to T1 — its extension (the skull's rotation about the model's y axis,
//! positive backwards) and its retraction (its centre of mass's x from
//! where it started, positive forward, mm), the top of the neck's x
//! relative to T1 and NIC (`core::chain::injury`) — and whether every coordinate
//! is within its range (HYOID has no range limits: a passive neck passes
//! them, and what follows is no longer a neck's motion).

use super::csv::fmt_num;
use crate::core::chain::injury::{neck_top_x, nic_m2_s2};
use crate::core::chain::kinematics::ChainKinematics;
use crate::core::chain::model::ChainModel;
use crate::core::chain::simulate::{Pulse, Trajectory};

/// The head's extension (degrees, + back) and its centre of mass's x
/// (mm) at `q_rad`; `None` without a body named `skull`.
pub fn head_motion(model: &ChainModel, q_rad: &[f64]) -> Option<(f64, f64)> {
    let skull = model.body("skull")?;
    let kin = ChainKinematics::unchecked(model, q_rad);
    let r = kin.world_from_body[skull].matrix3;
    // The skull's up axis tipped forward is flexion: extension is minus.
    let extension_deg = -r.z_axis.x.atan2(r.z_axis.z).to_degrees();
    let com_x_mm = kin.point_mm(skull, model.bodies[skull].com_mm).x;
    Some((extension_deg, com_x_mm))
}

/// The trajectory's CSV (header, then a row per output time).
pub fn trajectory_csv(model: &ChainModel, t: &Trajectory, pulse: Pulse<'_>) -> String {
    let mut cols = vec!["t_s".to_string(), "t1_forward_g".to_string()];
    cols.extend(model.coordinates.iter().map(|c| format!("{}_deg", c.name)));
    cols.extend(
        [
            "head_extension_deg",
            "head_retraction_mm",
            "neck_top_x_mm",
            "nic_m2_s2",
            "in_range",
        ]
        .map(String::from),
    );
    let top = neck_top_x(model, t).map(|(x, _)| x);
    let nic = nic_m2_s2(model, t);
    let mut out = cols.join(",") + "\n";
    let start_x = t
        .q_rad
        .first()
        .and_then(|q| head_motion(model, q))
        .map_or(0.0, |h| h.1);
    let cell = |v: Option<&Vec<f64>>, i: usize| {
        v.and_then(|v| v.get(i))
            .map_or(String::new(), |x| fmt_num(*x))
    };
    for (i, (time, q)) in t.time_s.iter().zip(&t.q_rad).enumerate() {
        // Output times to 1e-9 s: no 0.09999999999999999.
        let mut cells = vec![
            fmt_num(super::round_deg(*time)),
            fmt_num(pulse.forward_g(*time)),
        ];
        cells.extend(q.iter().map(|v| fmt_num(v.to_degrees())));
        match head_motion(model, q) {
            Some((ext, x)) => cells.extend([fmt_num(ext), fmt_num(x - start_x)]),
            None => cells.extend([String::new(), String::new()]),
        }
        cells.push(cell(top.as_ref(), i));
        cells.push(cell(nic.as_ref(), i));
        cells.push(if out_of_range(model, q) { "0" } else { "1" }.into());
        out += &cells.join(",");
        out.push('\n');
    }
    out
}

/// Whether a coordinate of `q_rad` is outside its range (by 1e-9 rad).
fn out_of_range(model: &ChainModel, q_rad: &[f64]) -> bool {
    model
        .coordinates
        .iter()
        .zip(q_rad)
        .any(|(c, q)| *q < c.min_rad - 1e-9 || *q > c.max_rad + 1e-9)
}

/// The first output time at which a coordinate leaves its range: (time,
/// the coordinate's name).
pub fn leaves_range(model: &ChainModel, t: &Trajectory) -> Option<(f64, String)> {
    t.time_s.iter().zip(&t.q_rad).find_map(|(time, q)| {
        model
            .coordinates
            .iter()
            .zip(q)
            .find(|(c, q)| **q < c.min_rad - 1e-9 || **q > c.max_rad + 1e-9)
            .map(|(c, _)| (*time, c.name.clone()))
    })
}
