//! Inverse dynamics of a chain model over a motion: the coordinates
//! against time in (a CSV with `t_s` and a `{coordinate}_deg` column per
//! independent coordinate, as `neckload simulate` writes, or an OpenSim
//! `.mot`), their rates and accelerations by central differences; out, at
//! each time, the generalised force the muscles must supply,
//! M q̈ + h − gravity (and the pulse's field) − the bushings (stiffness and
//! damping), and the muscle forces that supply it by static optimisation
//! with the inertia in the balance — OpenSim's InverseDynamics and
//! StaticOptimization tools over a motion (docs/model.md §HYOID dynamics,
//! "Inverse dynamics").
//!
//! Layer: analyses (tests/layers.rs reads this line).

use super::base_motion::rotation_generalised_nm;
use super::dampers::damper_generalised_nm;
use super::dynamics::{bushing_damping_nm, mass_matrix_kg_m2, velocity_terms_nm};
use super::kinematics::ChainKinematics;
use super::model::ChainModel;
use super::simulate::Simulation;
use super::statics::{
    bushing_generalised_nm, gravity_generalised_nm, solve_chain_balancing, ChainOptions,
    ChainSolution,
};

/// The most samples a motion may have.
pub const MAX_SAMPLES: usize = 100_000;

/// A motion: the independent coordinates (radians) at increasing times.
#[derive(Debug, Clone, PartialEq)]
pub struct Motion {
    pub time_s: Vec<f64>,
    pub q_rad: Vec<Vec<f64>>,
}

/// The time's column and each independent coordinate's in a motion's
/// header (a storage file names them bare, a CSV as `{name}_deg`).
fn motion_columns(
    header: &[String],
    storage: bool,
    model: &ChainModel,
) -> Result<(usize, Vec<usize>), String> {
    let time_col = header
        .iter()
        .position(|h| h == "t_s" || h == "time")
        .ok_or("no t_s (or time) column")?;
    let mut cols = Vec::new();
    for c in &model.coordinates {
        let want = if storage {
            c.name.clone()
        } else {
            format!("{}_deg", c.name)
        };
        let i = header.iter().position(|h| *h == want).ok_or_else(|| {
            format!(
                "no column {want}: the motion needs every independent coordinate ({})",
                model.coordinate_names()
            )
        })?;
        cols.push(i);
    }
    Ok((time_col, cols))
}

/// Reads a motion for `model` from a CSV (a header with `t_s` — or
/// `time` — and every independent coordinate as `{name}_deg`, other
/// columns ignored) or an OpenSim `.mot`/`.sto` (a header ending in
/// `endheader`, then `time` and the coordinates by name, in degrees when
/// `inDegrees=yes`).
///
/// Returns: the motion, or the first problem as `ORIGIN:LINE: what to
/// change`.
pub fn parse_motion(text: &str, origin: &str, model: &ChainModel) -> Result<Motion, String> {
    let mut lines = text.lines().enumerate().peekable();
    let mut degrees = true;
    let storage = text.lines().any(|l| l.trim() == "endheader");
    if storage {
        degrees = false;
        for (_, l) in lines.by_ref() {
            let l = l.trim();
            if l.replace(' ', "") == "inDegrees=yes" {
                degrees = true;
            }
            if l == "endheader" {
                break;
            }
        }
    }
    let split = |l: &str| -> Vec<String> {
        l.split([',', '\t'])
            .flat_map(|c| {
                if storage {
                    c.split_whitespace().map(String::from).collect::<Vec<_>>()
                } else {
                    vec![c.trim().to_string()]
                }
            })
            .collect()
    };
    let Some((hi, header)) = lines.find(|(_, l)| !l.trim().is_empty()) else {
        return Err(format!(
            "{origin}: no header: write t_s and the coordinates as NAME_deg"
        ));
    };
    let header = split(header);
    let at = |i: usize| format!("{origin}:{}", i + 1);
    let (time_col, cols) =
        motion_columns(&header, storage, model).map_err(|e| format!("{}: {e}", at(hi)))?;
    let mut m = Motion {
        time_s: Vec::new(),
        q_rad: Vec::new(),
    };
    for (i, l) in lines.filter(|(_, l)| !l.trim().is_empty()) {
        let cells = split(l);
        let num = |c: usize| {
            cells
                .get(c)
                .and_then(|v| v.parse::<f64>().ok())
                .filter(|v| v.is_finite())
        };
        let t = num(time_col).ok_or_else(|| format!("{}: the time is not a number", at(i)))?;
        if m.time_s.last().is_some_and(|last| t <= *last) {
            return Err(format!(
                "{}: the time {t} s does not come after the line before's",
                at(i)
            ));
        }
        let q = cols
            .iter()
            .map(|&c| num(c).map(|v| if degrees { v.to_radians() } else { v }))
            .collect::<Option<Vec<f64>>>()
            .ok_or_else(|| format!("{}: a coordinate is not a number", at(i)))?;
        m.time_s.push(t);
        m.q_rad.push(q);
        if m.time_s.len() > MAX_SAMPLES {
            return Err(format!("{origin}: more than {MAX_SAMPLES} samples"));
        }
    }
    if m.time_s.len() < 3 {
        return Err(format!(
            "{origin}: {} samples: give at least three (the accelerations are differenced)",
            m.time_s.len()
        ));
    }
    Ok(m)
}

/// The inverse dynamics at one time.
#[derive(Debug, Clone)]
pub struct InverseRow {
    pub time_s: f64,
    pub q_rad: Vec<f64>,
    pub qdot_rad_s: Vec<f64>,
    pub qddot_rad_s2: Vec<f64>,
    /// The generalised force the muscles must supply (N·m).
    pub muscles_nm: Vec<f64>,
    /// The static optimum that supplies it, or why none does.
    pub solution: Result<ChainSolution, String>,
}

/// Central differences of `v` against `t` at `i` (one-sided at the ends).
fn rate(t: &[f64], v: &[Vec<f64>], i: usize) -> Vec<f64> {
    let n = t.len();
    let (a, b) = match i {
        0 => (0, 1),
        i if i + 1 == n => (i - 1, i),
        i => (i - 1, i + 1),
    };
    v[a].iter()
        .zip(&v[b])
        .map(|(x, y)| (y - x) / (t[b] - t[a]))
        .collect()
}

/// The inverse dynamics of `motion` under `sim`'s loads, pulse and
/// bushings (its muscles are what is solved for), the load shared as
/// `options` say.
pub fn inverse_dynamics(
    sim: &Simulation<'_>,
    motion: &Motion,
    options: &ChainOptions,
) -> Vec<InverseRow> {
    let t = &motion.time_s;
    let qdot: Vec<Vec<f64>> = (0..t.len()).map(|i| rate(t, &motion.q_rad, i)).collect();
    (0..t.len())
        .map(|i| {
            let qddot = rate(t, &qdot, i);
            inverse_at(sim, t[i], (&motion.q_rad[i], &qdot[i], &qddot), options)
        })
        .collect()
}

/// The inverse dynamics at one state and its accelerations.
pub fn inverse_at(
    sim: &Simulation<'_>,
    time_s: f64,
    (q, qdot, qddot): (&[f64], &[f64], &[f64]),
    options: &ChainOptions,
) -> InverseRow {
    let model = sim.model;
    let kin = ChainKinematics::unchecked(model, q);
    let (loads, rot) = sim.loads_turned_at(time_s);
    let m = mass_matrix_kg_m2(model, &kin);
    let h = velocity_terms_nm(model, q, qdot);
    let k = q.len();
    let gravity = gravity_generalised_nm(model, &kin, &loads);
    let bushing = bushing_generalised_nm(model, &kin);
    let zeros = || vec![0.0; k];
    let damping = match sim.bushing_damping {
        true => bushing_damping_nm(model, &kin, qdot)
            .iter()
            .zip(damper_generalised_nm(model, &kin, qdot))
            .map(|(b, d)| b + d)
            .collect(),
        false => zeros(),
    };
    let limits = sim
        .limits
        .map_or_else(zeros, |l| l.forces_nm(model, q, qdot));
    let restraint = sim
        .restraint
        .map_or_else(zeros, |r| r.generalised_nm(model, &kin, qdot));
    let turning = rotation_generalised_nm(model, &kin, qdot, &loads, rot);
    let inertia: Vec<f64> = (0..k)
        .map(|r| (0..k).map(|c| m[r * k + c] * qddot[c]).sum::<f64>() + h[r])
        .collect();
    // Besides gravity and the bushings' stiffness (the statics' own
    // terms): the damping, the limits, the restraint, T1's turning, less
    // the inertia.
    let other: Vec<f64> = (0..k)
        .map(|c| damping[c] + limits[c] + restraint[c] + turning[c] - inertia[c])
        .collect();
    let muscles_nm = (0..k)
        .map(|c| -(gravity[c] + bushing[c] + other[c]))
        .collect();
    let solution =
        solve_chain_balancing(model, kin, &loads, options, Some(&other)).map_err(|e| e.to_string());
    InverseRow {
        time_s,
        q_rad: q.to_vec(),
        qdot_rad_s: qdot.to_vec(),
        qddot_rad_s2: qddot.to_vec(),
        muscles_nm,
        solution,
    }
}
