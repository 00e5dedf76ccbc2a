//! A chain model's statics, as OpenSim's StaticOptimization computes
//! them (docs/model.md §HYOID statics): in a pose at rest, the generalised
//! forces about the independent coordinates balance — each muscle's
//! moment arm times its force, gravity on every body, the bushings — with
//! each muscle's activation between its minimum and 1 and its force the
//! activation times its force at full activation (active force–length
//! at the rigid-tendon fibre length), minimising Σ activation². The
//! passive fibre force is left out, as OpenSim's static optimisation
//! leaves it out, unless [`ChainOptions::passive_fibres`] has it act: then
//! each muscle's passive force at its fibre length, fixed by the pose, adds
//! to the active force the optimisation chooses.
//!
//! Layer: statics (tests/layers.rs reads this line).

use glam::DVec3;

use super::boxqp::{BoxQp, BoxQpError};
pub(crate) use super::bushings::bushing_angles;
pub use super::bushings::{bushing_generalised_nm, bushing_moments_nm};
use super::criterion::{least_max_activation, ChainCriterion};
use super::kinematics::ChainKinematics;
use super::model::{ChainModel, Muscle};
use super::paths::{chain_paths, ChainPaths};

/// A helmet (or any mass) fixed to the skull.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChainHelmet {
    pub mass_kg: f64,
    /// Its centre of mass at neutral, in the model frame (mm, origin the
    /// T1–C7 joint centre); it moves with the skull.
    pub com_mm: DVec3,
}

/// The largest acceleration a chain model takes (G), as the 1991 model's.
pub const MAX_CHAIN_ACCELERATION_G: f64 = 12.0;
/// The heaviest helmet a chain model takes (kg).
pub const MAX_CHAIN_HELMET_KG: f64 = 5.0;

/// What loads the chain besides its muscles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChainLoads {
    /// Acceleration in G in the model (thorax) frame: every mass weighs
    /// along −`acceleration_g` times the model's gravity, so (0, 0, 1) is
    /// 1 G as the model file has it, and a pilot's +9 Gz is (0, 0, 9), as
    /// for the 1991 model.
    pub acceleration_g: DVec3,
    /// A helmet on the skull.
    pub helmet: Option<ChainHelmet>,
}

impl Default for ChainLoads {
    fn default() -> Self {
        ChainLoads {
            acceleration_g: DVec3::Z,
            helmet: None,
        }
    }
}

/// How a chain model is solved, apart from what loads it (options are not
/// loads, as the 1991 model's `SolveOptions`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ChainOptions {
    /// How the load is shared among the muscles (Σ activation², OpenSim's,
    /// by default).
    pub criterion: ChainCriterion,
    /// Whether the muscles' passive fibre force acts, fixed by the pose,
    /// beside the active force the optimisation chooses. OpenSim's static
    /// optimisation leaves it out (false, the default; docs/model.md
    /// §HYOID statics).
    pub passive_fibres: bool,
    /// How the force at full activation is taken along the tendon
    /// (OpenSim's expression by default).
    pub fibre_force: FibreForce,
}

impl ChainOptions {
    /// The defaults with another criterion.
    pub fn with_criterion(criterion: ChainCriterion) -> ChainOptions {
        ChainOptions {
            criterion,
            ..ChainOptions::default()
        }
    }
}

impl ChainLoads {
    /// +Gz only: `gz` G along the trunk.
    pub fn gz(gz: f64) -> ChainLoads {
        ChainLoads {
            acceleration_g: DVec3::new(0.0, 0.0, gz),
            ..ChainLoads::default()
        }
    }

    /// Checks the values.
    ///
    /// Returns: what is wrong, in words for the user.
    pub fn check(&self) -> Result<(), String> {
        let a = self.acceleration_g;
        if !a.is_finite() || a.length() > MAX_CHAIN_ACCELERATION_G {
            return Err(format!(
                "an acceleration of ({}, {}, {}) G is not a finite one of at most {MAX_CHAIN_ACCELERATION_G} G",
                a.x, a.y, a.z
            ));
        }
        if let Some(h) = self.helmet {
            if !(h.mass_kg.is_finite() && (0.0..=MAX_CHAIN_HELMET_KG).contains(&h.mass_kg)) {
                return Err(format!(
                    "a helmet of {} kg is outside 0 … {MAX_CHAIN_HELMET_KG} kg",
                    h.mass_kg
                ));
            }
            if !h.com_mm.is_finite() || h.com_mm.length() > 1000.0 {
                return Err("the helmet's centre of mass must be finite and within 1 m of the T1–C7 joint centre".into());
            }
        }
        Ok(())
    }
}

/// Every weight on the chain: each body's and the helmet's, as (body,
/// where it acts now (mm), force (N)).
pub fn weights(
    model: &ChainModel,
    kin: &ChainKinematics,
    loads: &ChainLoads,
) -> Vec<(usize, DVec3, DVec3)> {
    let per_kg = -model.gravity_m_s2.length() * loads.acceleration_g;
    let mut out: Vec<(usize, DVec3, DVec3)> = model
        .bodies
        .iter()
        .enumerate()
        .filter(|(_, b)| b.mass_kg != 0.0)
        .map(|(i, b)| (i, kin.point_mm(i, b.com_mm), b.mass_kg * per_kg))
        .collect();
    if let (Some(h), Some(skull)) = (loads.helmet, model.head()) {
        out.push((skull, kin.point_mm(skull, h.com_mm), h.mass_kg * per_kg));
    }
    out
}

/// How a muscle's force at full activation is taken along its tendon.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FibreForce {
    /// As OpenSim 4.6's static optimisation computes it (the default, for
    /// parity): `calcInextensibleTendonActiveFiberForce(s, 1)` calls
    /// `calcActiveFiberForceAlongTendon`, which passes the *normalised*
    /// fibre length to `calcPennationAngle`, where metres are expected, so
    /// its cos φ is that of asin(h / l̃) with h the fibre height in metres
    /// and l̃ ≈ 1 — nearly 1 (docs/model.md §HYOID statics).
    #[default]
    OpenSim,
    /// The force along the tendon as the pennation model means it:
    /// F_max · f_L(l̃) · cos φ, sin φ = h / l (both in mm).
    AlongTendon,
}

impl FibreForce {
    pub const ALL: [FibreForce; 2] = [FibreForce::OpenSim, FibreForce::AlongTendon];

    /// Its name on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            FibreForce::OpenSim => "opensim",
            FibreForce::AlongTendon => "along-tendon",
        }
    }

    /// What it means, in words.
    pub fn label(self) -> &'static str {
        match self {
            FibreForce::OpenSim => "as OpenSim 4.6 computes it (its pennation angle from the normalised fibre length: cos φ ≈ 1)",
            FibreForce::AlongTendon => "along the tendon (the fibre force times the true cos φ)",
        }
    }

    /// The value of a name.
    pub fn parse(name: &str) -> Option<FibreForce> {
        FibreForce::ALL.into_iter().find(|f| f.name() == name)
    }
}

/// The force a muscle of path length `length_mm` exerts at full
/// activation, at rest, with a rigid tendon (constant fibre height h):
/// F_max · f_L(l / l_opt) · cos φ, zero when the path is no longer than the
/// tendon or the fibre is at or below its shortest length
/// (max(f_L's lowest length, h / sin φ_max), as Millard2012's).
///
/// `how` picks φ: [`FibreForce::OpenSim`] reproduces OpenSim 4.6's
/// expression to 1e-9 of F_max (sin φ = h_m / l̃, h in metres over the
/// normalised length; tests/hyoid_statics.rs); [`FibreForce::AlongTendon`]
/// the true one (sin φ = h / l), 10.8 % lower for trap_cl at neutral.
pub fn full_activation_force_n(m: &Muscle, length_mm: f64, how: FibreForce) -> f64 {
    let along = length_mm - m.tendon_slack_length_mm;
    if along <= 0.0 {
        return 0.0;
    }
    let l_opt = m.optimal_fibre_length_mm;
    let height = l_opt * m.pennation_at_optimal_rad.sin();
    let fibre = (along * along + height * height).sqrt();
    let max_pennation = m.dynamics.maximum_pennation_rad;
    let shortest = (m.active_force_length[0] * l_opt).max(height / max_pennation.sin());
    if fibre <= shortest {
        return 0.0;
    }
    let norm = fibre / l_opt;
    // MuscleFixedWidthPennationModel::calcPennationAngle(x): asin(h / x),
    // h in metres, capped at the maximum pennation.
    let pennation = |x: f64, height: f64| {
        if m.pennation_at_optimal_rad <= f64::EPSILON {
            0.0
        } else if height / x < max_pennation.sin() {
            (height / x).asin()
        } else {
            max_pennation
        }
    };
    let phi = match how {
        FibreForce::OpenSim => pennation(norm, height / 1000.0),
        FibreForce::AlongTendon => pennation(fibre, height),
    };
    m.max_isometric_force_n * m.curve.value(norm) * phi.cos()
}

/// The passive force a muscle of path length `length_mm` exerts along its
/// tendon at rest with a rigid tendon, as OpenSim's Millard2012 muscle
/// gives it (`getPassiveFiberForceAlongTendon` with
/// `ignore_tendon_compliance`): the maximum isometric force times the
/// passive curve at the fibre length, times cos(pennation). Zero when the
/// path is no longer than the tendon.
pub fn passive_force_n(m: &Muscle, length_mm: f64) -> f64 {
    let along = length_mm - m.tendon_slack_length_mm;
    if along <= 0.0 {
        return 0.0;
    }
    let height = m.optimal_fibre_length_mm * m.pennation_at_optimal_rad.sin();
    let fibre = (along * along + height * height).sqrt();
    m.max_isometric_force_n * m.passive_curve.value(fibre / m.optimal_fibre_length_mm) * along
        / fibre
}

/// Every muscle's passive force along its path in `paths` when `options`
/// have it act, else zeros.
pub fn passive_forces_n(
    model: &ChainModel,
    paths: &ChainPaths,
    options: &ChainOptions,
) -> Vec<f64> {
    model
        .muscles
        .iter()
        .zip(&paths.length_mm)
        .map(|(m, &l)| {
            if options.passive_fibres {
                passive_force_n(m, l)
            } else {
                0.0
            }
        })
        .collect()
}

/// The generalised force (N·m) about each coordinate of forces `force_n`
/// along the muscles' paths.
pub fn muscle_generalised_nm(paths: &ChainPaths, force_n: &[f64], coordinates: usize) -> Vec<f64> {
    (0..coordinates)
        .map(|k| {
            paths
                .moment_arm_mm
                .iter()
                .zip(force_n)
                .map(|(arms, f)| arms[k] / 1000.0 * f)
                .sum()
        })
        .collect()
}

/// [`full_activation_force_n`] of every muscle along its path in `paths`.
pub fn full_activation_forces_n(
    model: &ChainModel,
    paths: &ChainPaths,
    how: FibreForce,
) -> Vec<f64> {
    model
        .muscles
        .iter()
        .zip(&paths.length_mm)
        .map(|(m, &l)| full_activation_force_n(m, l, how))
        .collect()
}

/// The generalised force of gravity about each independent coordinate
/// (N·m per radian).
pub fn gravity_generalised_nm(
    model: &ChainModel,
    kin: &ChainKinematics,
    loads: &ChainLoads,
) -> Vec<f64> {
    let mut tau = vec![0.0; model.coordinates.len()];
    for (b, at_mm, w) in weights(model, kin, loads) {
        if model.bodies[b].parent.is_none() {
            continue;
        }
        for (k, t) in tau.iter_mut().enumerate() {
            *t += w.dot(kin.twists[b][k].velocity_of(at_mm)) / 1000.0;
        }
    }
    tau
}

/// One pose solved.
#[derive(Debug, Clone)]
pub struct ChainSolution {
    pub kinematics: ChainKinematics,
    pub paths: ChainPaths,
    /// Each muscle's force at full activation (N).
    pub full_force_n: Vec<f64>,
    pub activation: Vec<f64>,
    /// Each muscle's passive force (N; zeros unless the loads have it act).
    pub passive_force_n: Vec<f64>,
    /// Each muscle's tension: activation × full force, plus the passive.
    pub force_n: Vec<f64>,
    /// Gravity's and the bushings' generalised forces (N·m).
    pub gravity_nm: Vec<f64>,
    pub bushing_nm: Vec<f64>,
    /// How it was solved (the criterion, the passive force, the fibre
    /// force).
    pub options: ChainOptions,
}

/// Why a pose has no static optimum.
#[derive(Debug, Clone, PartialEq)]
pub enum ChainStaticsError {
    /// No activations within their bounds hold the pose: it is beyond the
    /// model's strength; the least imbalance reached (N·m).
    BeyondStrength { imbalance_nm: f64 },
}

impl std::fmt::Display for ChainStaticsError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ChainStaticsError::BeyondStrength { imbalance_nm } => write!(
                f,
                "this pose and load are beyond the model's strength: no activations of at most 1 hold it (an imbalance of {imbalance_nm:.2} N·m remains)"
            ),
        }
    }
}

/// Static optimisation at `kin`: min Σ a² with every independent
/// coordinate in balance (to 1e-9 N·m), as OpenSim's.
pub fn solve_chain(
    model: &ChainModel,
    kin: ChainKinematics,
    loads: &ChainLoads,
) -> Result<ChainSolution, ChainStaticsError> {
    solve_chain_with(model, kin, loads, &ChainOptions::default())
}

/// [`solve_chain`] with other options (another load-sharing criterion, the
/// passive force, the fibre force along the tendon).
pub fn solve_chain_with(
    model: &ChainModel,
    kin: ChainKinematics,
    loads: &ChainLoads,
    options: &ChainOptions,
) -> Result<ChainSolution, ChainStaticsError> {
    solve_chain_balancing(model, kin, loads, options, None)
}

/// [`solve_chain_with`] with `other_nm`, a generalised force about each
/// coordinate beside gravity, the bushings and the passive force (in
/// motion: the bushings' damping less M q̈ + h, so that the muscles
/// balance the inertia too — OpenSim's StaticOptimization over a motion).
pub fn solve_chain_balancing(
    model: &ChainModel,
    kin: ChainKinematics,
    loads: &ChainLoads,
    options: &ChainOptions,
    other_nm: Option<&[f64]>,
) -> Result<ChainSolution, ChainStaticsError> {
    let criterion = options.criterion;
    let paths = chain_paths(model, &kin);
    let full = full_activation_forces_n(model, &paths, options.fibre_force);
    let gravity = gravity_generalised_nm(model, &kin, loads);
    let bushing = bushing_generalised_nm(model, &kin);
    let passive = passive_forces_n(model, &paths, options);
    let (k, n) = (model.coordinates.len(), model.muscles.len());
    let passive_nm = muscle_generalised_nm(&paths, &passive, k);
    let mut a = vec![0.0; k * n];
    for (i, arms) in paths.moment_arm_mm.iter().enumerate() {
        for (c, arm) in arms.iter().enumerate() {
            a[c * n + i] = arm / 1000.0 * full[i];
        }
    }
    let other = |c: usize| other_nm.and_then(|o| o.get(c)).copied().unwrap_or(0.0);
    let b: Vec<f64> = (0..k)
        .map(|c| -(gravity[c] + bushing[c] + passive_nm[c] + other(c)))
        .collect();
    let lo: Vec<f64> = model.muscles.iter().map(|m| m.minimum_activation).collect();
    // min/max: no activation above the least largest one (a hair above,
    // for the simplex's rounding); else every activation up to 1.
    let top = match criterion {
        ChainCriterion::MinMaxActivation => least_max_activation(&a, k, &b, &lo)
            .map_or(1.0, |t| (t * (1.0 + 1e-9) + 1e-12).min(1.0)),
        _ => 1.0,
    };
    let max_n: Vec<f64> = model
        .muscles
        .iter()
        .map(|m| m.max_isometric_force_n)
        .collect();
    let qp = BoxQp {
        rows: k,
        n,
        a,
        b,
        w: criterion.weights(&full, &max_n),
        lo,
        hi: vec![top; n],
    };
    // A model without muscles (the nine-body chain) is held by the static
    // torques alone (seed 001 §4.2: Ts, "added by us"); nothing to share.
    let x = match n {
        0 => Vec::new(),
        _ => {
            qp.solve(1e-9)
                .map_err(
                    |BoxQpError::Infeasible { residual }| ChainStaticsError::BeyondStrength {
                        imbalance_nm: residual,
                    },
                )?
                .x
        }
    };
    let force_n = x
        .iter()
        .zip(&full)
        .zip(&passive)
        .map(|((a, f), p)| a * f + p)
        .collect();
    Ok(ChainSolution {
        kinematics: kin,
        paths,
        full_force_n: full,
        passive_force_n: passive,
        activation: x,
        force_n,
        gravity_nm: gravity,
        bushing_nm: bushing,
        options: *options,
    })
}
