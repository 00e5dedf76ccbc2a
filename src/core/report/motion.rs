//! A simulation's outputs (`neckload simulate`, the app's export, the JS
//! API): CSV, a row per output time, and JSON, a series per quantity
//! (docs/json.md §Simulation). Per time: T1's pulse, every independent
//! coordinate, the head relative to T1 — its extension (+ back) and its
//! retraction (its centre of mass's x from where it started, + forward,
//! mm) — the neck's load on the head, NIC and Nkm, each joint's
//! compression and shear (the statics' meanings, inertia included), and
//! whether every coordinate is within its range (HYOID has no range
//! limits: a passive neck passes them, and what follows is no longer a
//! neck's motion).

use serde::Serialize;

use super::chain::{is_welded, joint_label};
use super::csv::fmt_num;
use crate::core::chain::base_motion::pulse_rotation;
use crate::core::chain::injury::{neck_top_x, NIC_THRESHOLD_M2_S2, NIC_WINDOW_S, NKM_THRESHOLD};
use crate::core::chain::model::ChainModel;
use crate::core::chain::run::{in_range, MotionRun};
use crate::core::chain::simulate::{Pulse, PulseAxis, ATOL, RTOL};

/// The joints a report lists: every body's joint with its parent but the
/// welded ones, as (index into the run's reactions, short name).
fn reported_joints(model: &ChainModel, run: &MotionRun) -> Vec<(usize, String)> {
    run.loads
        .first()
        .map(|l| {
            l.reactions
                .iter()
                .enumerate()
                .filter(|(_, r)| !is_welded(model, r.child))
                .map(|(i, r)| {
                    let label = joint_label(model, r.child).replace('–', "-");
                    (i, label.split(' ').next().unwrap_or_default().to_string())
                })
                .collect()
        })
        .unwrap_or_default()
}

/// The run's CSV (header, then a row per output time).
pub fn motion_csv(model: &ChainModel, run: &MotionRun) -> String {
    let t = &run.trajectory;
    let joints = reported_joints(model, run);
    let mut cols: Vec<String> = ["t_s", "t1_forward_g", "t1_up_g", "t1_extension_deg"]
        .map(String::from)
        .to_vec();
    cols.extend(model.coordinates.iter().map(|c| format!("{}_deg", c.name)));
    cols.extend(
        [
            "head_extension_deg",
            "head_retraction_mm",
            "neck_top_x_mm",
            "head_force_x_n",
            "head_force_z_n",
            "head_moment_y_nm",
            "restraint_force_n",
            "nic_m2_s2",
            "nkm",
            "nkm_kind",
        ]
        .map(String::from),
    );
    for (_, j) in &joints {
        cols.push(format!("{j}_compression_n"));
        cols.push(format!("{j}_shear_ap_n"));
    }
    cols.push("in_range".into());
    let top = neck_top_x(model, t).map(|(x, _)| x);
    let pulse = run.request.pulse.pulse();
    let mut out = cols.join(",") + "\n";
    let opt = |v: Option<f64>| v.map_or(String::new(), fmt_num);
    for (i, (time, q)) in t.time_s.iter().zip(&t.q_rad).enumerate() {
        let a = pulse.acceleration_g(*time);
        // Output times to 1e-9 s: no 0.09999999999999999.
        let t1 = pulse_rotation(&pulse, *time).angle_rad.to_degrees();
        let mut cells = vec![
            fmt_num(super::round_deg(*time)),
            fmt_num(a.x),
            fmt_num(a.z),
            fmt_num(t1),
        ];
        cells.extend(q.iter().map(|v| fmt_num(v.to_degrees())));
        let head = run.head.get(i);
        cells.push(opt(head.map(|h| h.extension_deg)));
        cells.push(opt(head.map(|h| h.retraction_mm)));
        cells.push(opt(top.as_ref().and_then(|x| x.get(i).copied())));
        let load = run.loads.get(i).and_then(|l| l.head);
        cells.push(opt(load.map(|h| h.force_n.x)));
        cells.push(opt(load.map(|h| h.force_n.z)));
        cells.push(opt(load.map(|h| h.moment_nm.y)));
        let pad = run
            .loads
            .get(i)
            .map(|l| l.restraint.map_or(0.0, |c| c.force_n.length()));
        cells.push(opt(pad));
        cells.push(opt(run.nic_m2_s2.get(i).copied()));
        let n = run.nkm.get(i);
        cells.push(opt(n.map(|n| n.value)));
        cells.push(n.map_or(String::new(), |n| n.kind.to_string()));
        for (j, _) in &joints {
            let l = run.loads.get(i).and_then(|l| l.joint_loads.get(*j));
            cells.push(opt(l.map(|l| l.compression_n)));
            cells.push(opt(l.map(|l| l.shear_ap_n)));
        }
        cells.push(if in_range(model, q) { "1" } else { "0" }.into());
        out += &cells.join(",");
        out.push('\n');
    }
    out
}

/// The pulse in words.
pub fn pulse_words(pulse: Pulse<'_>) -> String {
    let along = |a: PulseAxis| match a {
        PulseAxis::Forward => "forward",
        PulseAxis::Up => "up the trunk",
    };
    match pulse {
        Pulse::None => "no pulse (1 G only)".into(),
        Pulse::HalfSine {
            peak_g,
            duration_s,
            axis,
        } => format!(
            "a half-sine of {peak_g} G {} for {} ms",
            along(axis),
            duration_s * 1000.0
        ),
        Pulse::Onset { to_g, rise_s, axis } => format!(
            "{to_g} G more {} over {rise_s} s, then held ({} G in all)",
            along(axis),
            1.0 + to_g
        ),
        Pulse::Table(s) if s.iter().any(|p| p.extension_rad_s2 != 0.0) => {
            format!("{} samples from a file, T1 turning", s.len())
        }
        Pulse::Table(s) => format!("{} samples from a file", s.len()),
    }
}

#[derive(Serialize)]
struct CriterionJson {
    max: Option<f64>,
    at_s: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    kind: Option<&'static str>,
    threshold: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    window_s: Option<f64>,
    values: Vec<f64>,
}

#[derive(Serialize)]
struct JointSeriesJson {
    name: String,
    compression_n: Vec<f64>,
    shear_ap_n: Vec<f64>,
    shear_lateral_n: Vec<f64>,
}

#[derive(Serialize)]
struct HeadJson {
    extension_deg: Vec<f64>,
    retraction_mm: Vec<f64>,
    com_mm: Vec<[f64; 3]>,
    /// The neck's load on the head, head axes.
    force_n: Vec<[f64; 3]>,
    moment_nm: Vec<[f64; 3]>,
    /// The head restraint's push on the head (model frame), 0 apart.
    restraint_force_n: Vec<[f64; 3]>,
}

#[derive(Serialize)]
struct RestraintJson {
    backset_mm: f64,
    height_mm: f64,
    stiffness_n_per_mm: f64,
    damping_n_s_per_mm: f64,
}

#[derive(Serialize)]
struct LeavesRangeJson {
    t_s: f64,
    coordinate: String,
}

#[derive(Serialize)]
struct RangeLimitsJson {
    stiffness_nm_per_deg: f64,
    transition_deg: f64,
    damping_nm_s_per_deg: f64,
}

#[derive(Serialize)]
struct IntegratorJson {
    method: &'static str,
    rtol: f64,
    atol: f64,
    evaluations: u32,
    accepted_steps: u32,
    rejected_steps: u32,
}

#[derive(Serialize)]
struct MotionJson<'a> {
    schema: u32,
    kind: &'static str,
    model: &'a str,
    scenario: Option<&'static str>,
    pulse: String,
    start: &'static str,
    muscles: String,
    helmet_kg: f64,
    bushing_damping: bool,
    range_limits: Option<RangeLimitsJson>,
    restraint: Option<RestraintJson>,
    duration_s: f64,
    dt_out_s: f64,
    integrator: IntegratorJson,
    coordinates: Vec<&'a str>,
    time_s: Vec<f64>,
    t1_acceleration_g: Vec<[f64; 3]>,
    t1_extension_deg: Vec<f64>,
    q_deg: Vec<Vec<f64>>,
    qdot_deg_s: Vec<Vec<f64>>,
    head: HeadJson,
    joints: Vec<JointSeriesJson>,
    nic: CriterionJson,
    nkm: CriterionJson,
    in_range: Vec<bool>,
    leaves_range: Option<LeavesRangeJson>,
}

/// Each reported joint's series.
fn joints_json(model: &ChainModel, run: &MotionRun) -> Vec<JointSeriesJson> {
    reported_joints(model, run)
        .into_iter()
        .map(|(j, name)| {
            let get = |f: fn(&crate::core::statics::JointLoad) -> f64| {
                run.loads.iter().map(|l| f(&l.joint_loads[j])).collect()
            };
            JointSeriesJson {
                name,
                compression_n: get(|l| l.compression_n),
                shear_ap_n: get(|l| l.shear_ap_n),
                shear_lateral_n: get(|l| l.shear_lateral_n),
            }
        })
        .collect()
}

/// The head's series.
fn head_json(run: &MotionRun) -> HeadJson {
    let heads = run.loads.iter().filter_map(|l| l.head);
    HeadJson {
        extension_deg: run.head.iter().map(|h| h.extension_deg).collect(),
        retraction_mm: run.head.iter().map(|h| h.retraction_mm).collect(),
        com_mm: run.head.iter().map(|h| h.com_mm.to_array()).collect(),
        force_n: heads.clone().map(|h| h.force_n.to_array()).collect(),
        moment_nm: heads.map(|h| h.moment_nm.to_array()).collect(),
        restraint_force_n: run
            .loads
            .iter()
            .map(|l| l.restraint.map_or([0.0; 3], |c| c.force_n.to_array()))
            .collect(),
    }
}

/// NIC's series, maximum and threshold.
fn nic_json(run: &MotionRun) -> CriterionJson {
    CriterionJson {
        max: run.nic_max.map(|m| m.0),
        at_s: run.nic_max.map(|m| m.1),
        kind: None,
        threshold: NIC_THRESHOLD_M2_S2,
        window_s: Some(NIC_WINDOW_S),
        values: run.nic_m2_s2.clone(),
    }
}

/// Nkm's series, maximum, kind and threshold.
fn nkm_json(run: &MotionRun) -> CriterionJson {
    CriterionJson {
        max: run.nkm_max.map(|m| m.0.value),
        at_s: run.nkm_max.map(|m| m.1),
        kind: run.nkm_max.map(|m| m.0.kind),
        threshold: NKM_THRESHOLD,
        window_s: None,
        values: run.nkm.iter().map(|n| n.value).collect(),
    }
}

/// The run's JSON (docs/json.md §Simulation).
pub fn motion_json(model: &ChainModel, run: &MotionRun) -> String {
    let t = &run.trajectory;
    let r = &run.request;
    let pulse = r.pulse.pulse();
    let deg = |v: &Vec<f64>| v.iter().map(|x| x.to_degrees()).collect::<Vec<f64>>();
    let joints = joints_json(model, run);
    let doc = MotionJson {
        schema: 2,
        kind: "simulation",
        model: &model.name,
        scenario: r.scenario,
        pulse: pulse_words(pulse),
        start: r.start_name(),
        muscles: run.muscles_words.clone(),
        helmet_kg: r.helmet_kg,
        bushing_damping: r.bushing_damping,
        range_limits: r.limits.map(|l| RangeLimitsJson {
            stiffness_nm_per_deg: l.stiffness_nm_per_deg,
            transition_deg: l.transition_deg,
            damping_nm_s_per_deg: l.damping_nm_s_per_deg,
        }),
        restraint: r.restraint.map(|p| RestraintJson {
            backset_mm: p.backset_mm,
            height_mm: p.height_mm,
            stiffness_n_per_mm: p.stiffness_n_per_mm,
            damping_n_s_per_mm: p.damping_n_s_per_mm,
        }),
        duration_s: r.duration_s,
        dt_out_s: r.dt_out_s,
        integrator: IntegratorJson {
            method: "dopri5",
            rtol: RTOL,
            atol: ATOL,
            evaluations: t.evaluations,
            accepted_steps: t.accepted_steps,
            rejected_steps: t.rejected_steps,
        },
        coordinates: model.coordinates.iter().map(|c| c.name.as_str()).collect(),
        time_s: t.time_s.iter().map(|v| super::round_deg(*v)).collect(),
        t1_acceleration_g: t
            .time_s
            .iter()
            .map(|v| pulse.acceleration_g(*v).to_array())
            .collect(),
        t1_extension_deg: t
            .time_s
            .iter()
            .map(|v| pulse_rotation(&pulse, *v).angle_rad.to_degrees())
            .collect(),
        q_deg: t.q_rad.iter().map(deg).collect(),
        qdot_deg_s: t.qdot_rad_s.iter().map(deg).collect(),
        head: head_json(run),
        joints,
        nic: nic_json(run),
        nkm: nkm_json(run),
        in_range: t.q_rad.iter().map(|q| in_range(model, q)).collect(),
        leaves_range: run.leaves_range.as_ref().map(|(t_s, c)| LeavesRangeJson {
            t_s: *t_s,
            coordinate: c.clone(),
        }),
    };
    serde_json::to_string_pretty(&doc).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
}

/// The run's summary in a few lines (the CLI's, when the series go to a
/// file): what ran, NIC and Nkm against their thresholds, the range.
pub fn motion_summary(run: &MotionRun) -> String {
    let r = &run.request;
    let mut s = format!(
        "{} for {} s from neutral ({}; {}), {} output times, {} evaluations\n",
        r.scenario.map_or_else(
            || pulse_words(r.pulse.pulse()),
            |n| format!("{n}: {}", pulse_words(r.pulse.pulse()))
        ),
        r.duration_s,
        r.start_name(),
        run.muscles_words,
        run.trajectory.time_s.len(),
        run.trajectory.evaluations
    );
    if let Some((nic, at)) = run.nic_max {
        s += &format!(
            "NIC max {nic:.1} m²/s² at t = {at:.3} s (first 150 ms; {NIC_THRESHOLD_M2_S2} m²/s² is Boström 1996's threshold)\n"
        );
    }
    if let Some((n, at)) = run.nkm_max {
        s += &format!(
            "Nkm max {:.2} ({}) at t = {at:.3} s ({NKM_THRESHOLD} is Schmitt 2002's threshold)\n",
            n.value, n.kind
        );
    }
    if let Some(p) = run.request.restraint {
        let most = run
            .loads
            .iter()
            .zip(&run.trajectory.time_s)
            .filter_map(|(l, t)| l.restraint.map(|c| (c.force_n.length(), *t)))
            .reduce(|a, b| if b.0 > a.0 { b } else { a });
        s += &match most {
            Some((f, t)) => format!(
                "the head restraint ({} mm behind, its top {} mm from the head's centre of mass) pushes the head with up to {f:.0} N, at t = {t:.3} s\n",
                p.backset_mm, p.height_mm
            ),
            None => format!(
                "the head restraint ({} mm behind, its top {} mm from the head's centre of mass) is never touched\n",
                p.backset_mm, p.height_mm
            ),
        };
    }
    match (&run.leaves_range, run.request.limits) {
        (Some((time, name)), None) => s += &format!(
            "{name} leaves its range at t = {time:.3} s, and no range limits hold it (--no-limits): the motion after (in_range = 0) is no longer a neck's\n"
        ),
        (Some((time, name)), Some(_)) => s += &format!(
            "{name} passes the end of its range at t = {time:.3} s, into the range limits (in_range = 0 while it does)\n"
        ),
        (None, _) => {}
    }
    s
}
