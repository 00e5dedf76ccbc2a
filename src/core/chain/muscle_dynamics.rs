//! A chain model's muscles as force elements in motion, as OpenSim's
//! Millard2012EquilibriumMuscle computes them with a rigid tendon
//! (`ignore_tendon_compliance`): the fibre's length and velocity follow
//! the path's (fixed-width pennation), its force is
//! F_max (a f_L(l̃) f_V(ṽ) + f_PE(l̃) + β ṽ), never compressive, taken along
//! the tendon by cos φ; and first-order activation dynamics,
//! ȧ = (u − a) / τ with τ = τ_act (0.5 + 1.5 a) while u > a, else
//! τ_deact / (0.5 + 1.5 a), a clamped to its minimum … 1
//! (MuscleFirstOrderActivationDynamicModel). HYOID's file asks for compliant
//! tendons; the equilibrium (elastic-tendon) model is not in yet, and a
//! simulation with muscles says it uses rigid ones (docs/model.md §HYOID
//! dynamics, "Muscles").
//!
//! Layer: analyses (tests/layers.rs reads this line).

use super::model::{ChainModel, Muscle};
use super::paths::ChainPaths;

/// One muscle's state of force at an instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FibreForce {
    /// The force along the tendon (N): what the path carries.
    pub tendon_n: f64,
    /// The fibre's active and passive force (N, along the fibre).
    pub active_n: f64,
    pub passive_n: f64,
    /// The fibre's lengthening velocity over its maximum (ṽ).
    pub norm_velocity: f64,
    /// Whether the fibre is at its shortest and would shorten further (or
    /// the tendon is slack): no force, as OpenSim's clamped state.
    pub clamped: bool,
}

/// The geometry of a muscle's fibre at a path length (mm): its length,
/// cos φ, and whether it is at its shortest.
fn fibre_geometry(m: &Muscle, length_mm: f64) -> (f64, f64) {
    let l_opt = m.optimal_fibre_length_mm;
    let phi0 = m.pennation_at_optimal_rad;
    let phi_max = m.dynamics.maximum_pennation_rad;
    let height = l_opt * phi0.sin();
    // MuscleFixedWidthPennationModel: its shortest fibre is the one at the
    // maximum pennation (1 % of l_opt for a straight one).
    let pen_min = if phi_max > 1e-14 {
        height / phi_max.sin()
    } else {
        0.01 * l_opt
    };
    let along = length_mm - m.tendon_slack_length_mm;
    let fibre = if along >= pen_min * phi_max.cos() {
        (height * height + along * along).sqrt()
    } else {
        pen_min
    };
    // Clamped to Millard's shortest.
    let fibre = fibre.max(shortest_fibre_mm(m));
    let phi = if phi0 <= f64::EPSILON {
        0.0
    } else if fibre > pen_min && height / fibre < phi_max.sin() {
        (height / fibre).asin()
    } else {
        phi_max
    };
    (fibre, phi.cos())
}

/// The muscle's shortest fibre (mm), as Millard2012's: the larger of the
/// pennation model's and the active curve's lowest length.
fn shortest_fibre_mm(m: &Muscle) -> f64 {
    let l_opt = m.optimal_fibre_length_mm;
    let phi_max = m.dynamics.maximum_pennation_rad;
    let height = l_opt * m.pennation_at_optimal_rad.sin();
    let pen_min = if phi_max > 1e-14 {
        height / phi_max.sin()
    } else {
        0.01 * l_opt
    };
    pen_min.max(m.active_force_length[0] * l_opt).max(1e-14)
}

/// The force of muscle `m` with a rigid tendon at path length `length_mm`,
/// lengthening at `lengthening_mm_s`, activation `activation` (clamped to
/// its minimum … 1).
pub fn rigid_tendon_force(
    m: &Muscle,
    length_mm: f64,
    lengthening_mm_s: f64,
    activation: f64,
) -> FibreForce {
    let a = activation.clamp(m.minimum_activation, 1.0);
    let l_opt = m.optimal_fibre_length_mm;
    let (fibre, cos_phi) = fibre_geometry(m, length_mm);
    let tendon = length_mm - fibre * cos_phi;
    let slack = tendon < m.tendon_slack_length_mm - 1e-11;
    let mut v = if slack {
        0.0
    } else {
        lengthening_mm_s * cos_phi
    };
    let shortest = shortest_fibre_mm(m);
    let clamped = (fibre <= shortest && v <= 0.0) || fibre < shortest;
    if clamped {
        v = 0.0;
    }
    let norm_v = v / (l_opt * m.dynamics.max_contraction_velocity_per_s);
    let none = FibreForce {
        tendon_n: 0.0,
        active_n: 0.0,
        passive_n: 0.0,
        norm_velocity: norm_v,
        clamped,
    };
    if clamped {
        return none;
    }
    let f_max = m.max_isometric_force_n;
    let norm_l = fibre / l_opt;
    let fv = if slack {
        1.0
    } else {
        m.velocity_curve.value(norm_v)
    };
    let active = f_max * a * m.curve.value(norm_l) * fv;
    let elastic = f_max * m.passive_curve.value(norm_l);
    let mut damping = f_max * m.dynamics.fibre_damping * norm_v;
    // A rigid tendon's fibre may not push: the damping saturates.
    if active + elastic + damping < 0.0 {
        damping = -active - elastic;
    }
    let passive = elastic + damping;
    FibreForce {
        tendon_n: (active + passive) * cos_phi,
        active_n: active,
        passive_n: passive,
        ..none
    }
}

/// The rate of activation (1/s) at activation `a` under excitation `u`.
pub fn activation_rate_per_s(m: &Muscle, a: f64, u: f64) -> f64 {
    let a = a.clamp(m.minimum_activation, 1.0);
    let d = &m.dynamics;
    let tau = if u > a {
        d.activation_time_constant_s * (0.5 + 1.5 * a)
    } else {
        d.deactivation_time_constant_s / (0.5 + 1.5 * a)
    };
    (u - a) / tau
}

/// Every muscle's force along its tendon (N) with its paths at `paths`,
/// the coordinates' rates `qdot_rad_s` and the activations: each path
/// lengthens at −Σ r q̇ (r = −dL/dq, mm per radian).
pub fn tendon_forces_n(
    model: &ChainModel,
    paths: &ChainPaths,
    qdot_rad_s: &[f64],
    activation: &[f64],
) -> Vec<f64> {
    model
        .muscles
        .iter()
        .enumerate()
        .map(|(i, m)| {
            let rate: f64 = -paths.moment_arm_mm[i]
                .iter()
                .zip(qdot_rad_s)
                .map(|(r, v)| r * v)
                .sum::<f64>();
            rigid_tendon_force(m, paths.length_mm[i], rate, activation[i]).tendon_n
        })
        .collect()
}
