//! A chain model's equations of motion in its independent coordinates q
//! (the couplers make every other rotation a function of them): the mass
//! matrix M(q) = Σ Jᵀ M J over the bodies' twists, the velocity terms
//! h(q, q̇) = Ṁ q̇ − ½ ∂(q̇ᵀ M q̇)/∂q, and the generalised forces of gravity
//! (or any acceleration of the thorax, as a uniform field: a sled pulse on
//! T1 is `acceleration_g` along x), the bushings' stiffness and damping,
//! and given muscle tensions; then M q̈ = τ − h (docs/model.md §HYOID
//! dynamics). This is the first part of issue 28's forward dynamics: the
//! accelerations of a state; the integrator, the muscles' own dynamics
//! and the scenarios build on it.
//!
//! Layer: analyses (tests/layers.rs reads this line).

use glam::DVec3;

use super::base_motion::{rotation_generalised_nm, BaseRotation};
use super::dampers::damper_generalised_nm;
use super::kinematics::ChainKinematics;
use super::limits::RangeLimits;
use super::model::ChainModel;
use super::paths::chain_paths;
use super::restraint::HeadRestraint;
use super::statics::{
    bushing_angles, bushing_generalised_nm, gravity_generalised_nm, muscle_generalised_nm, weights,
    ChainLoads,
};
use crate::core::linalg::solve_dense;

/// The step of the central differences of the mass matrix (radians, or
/// seconds along q̇): the velocity terms' truncation error is ~1e-12 of
/// them, their rounding ~1e-10.
const DIFFERENCE_STEP: f64 = 1e-6;

/// Why a state has no acceleration.
#[derive(Debug, Clone, PartialEq)]
pub enum DynamicsError {
    /// The state's sizes do not match the model's coordinates.
    WrongSize { expected: usize, got: usize },
    /// A value of the state is not a finite number.
    NotFinite,
    /// The mass matrix is singular (a coordinate moves no mass).
    Singular,
}

impl std::fmt::Display for DynamicsError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DynamicsError::WrongSize { expected, got } => write!(
                f,
                "a state of {got} values for a model of {expected} coordinates"
            ),
            DynamicsError::NotFinite => {
                write!(f, "a coordinate or its rate is not a finite number")
            }
            DynamicsError::Singular => {
                write!(f, "the mass matrix is singular: a coordinate moves no mass")
            }
        }
    }
}

impl std::error::Error for DynamicsError {}

pub use super::kinematics::inertia_now_kg_m2;

/// The mass matrix at `kin` (row-major k×k, kg·m²): each moving body's
/// mass times its centre's rates and its inertia times its angular rates.
pub fn mass_matrix_kg_m2(model: &ChainModel, kin: &ChainKinematics) -> Vec<f64> {
    let k = model.coordinates.len();
    let mut m = vec![0.0; k * k];
    for (b, body) in model.bodies.iter().enumerate() {
        if body.parent.is_none() || body.mass_kg == 0.0 {
            continue;
        }
        let com = kin.point_mm(b, body.com_mm);
        let inertia = inertia_now_kg_m2(model, kin, b);
        let tw = &kin.twists[b];
        let v: Vec<DVec3> = tw.iter().map(|t| t.velocity_of(com) / 1000.0).collect();
        for i in 0..k {
            for j in i..k {
                let e = body.mass_kg * v[i].dot(v[j]) + tw[i].angular.dot(inertia * tw[j].angular);
                m[i * k + j] += e;
                if i != j {
                    m[j * k + i] += e;
                }
            }
        }
    }
    m
}

/// `xᵀ A y` for a row-major square `a`.
fn quadratic(a: &[f64], x: &[f64], y: &[f64]) -> f64 {
    let k = x.len();
    (0..k)
        .map(|i| x[i] * (0..k).map(|j| a[i * k + j] * y[j]).sum::<f64>())
        .sum()
}

/// The kinetic energy `½ q̇ᵀ M q̇` (J).
pub fn kinetic_energy_j(model: &ChainModel, kin: &ChainKinematics, qdot_rad_s: &[f64]) -> f64 {
    0.5 * quadratic(&mass_matrix_kg_m2(model, kin), qdot_rad_s, qdot_rad_s)
}

/// The mass matrix at `q` moved by `step` along `dir`.
fn mass_at(model: &ChainModel, q: &[f64], dir: &[f64], step: f64) -> Vec<f64> {
    let moved: Vec<f64> = q.iter().zip(dir).map(|(a, d)| a + step * d).collect();
    mass_matrix_kg_m2(model, &ChainKinematics::unchecked(model, &moved))
}

/// The velocity terms h (N·m) as Newton and Euler have them: each moving
/// body's `m J_vᵀ (J̇_v q̇) + J_ωᵀ (I J̇_ω q̇ + ω × I ω)`, the rates J̇ q̇ of
/// its centre's velocity and its angular velocity along q̇ by central
/// differences (two placements a state, where
/// [`velocity_terms_by_mass_matrix_nm`] takes fourteen mass matrices; the
/// two agree, tests/hyoid_dynamics.rs).
pub fn velocity_terms_nm(model: &ChainModel, q_rad: &[f64], qdot_rad_s: &[f64]) -> Vec<f64> {
    velocity_terms_at(model, &ChainKinematics::unchecked(model, q_rad), qdot_rad_s)
}

/// [`velocity_terms_nm`] at placements already made.
pub fn velocity_terms_at(
    model: &ChainModel,
    kin: &ChainKinematics,
    qdot_rad_s: &[f64],
) -> Vec<f64> {
    let q_rad = &kin.q_rad;
    let k = q_rad.len();
    let mut tau = vec![0.0; k];
    if qdot_rad_s.iter().all(|v| *v == 0.0) {
        return tau;
    }
    let step = DIFFERENCE_STEP;
    let moved = |s: f64| -> Vec<f64> {
        q_rad
            .iter()
            .zip(qdot_rad_s)
            .map(|(q, v)| q + s * v)
            .collect()
    };
    let plus = ChainKinematics::unchecked(model, &moved(step));
    let minus = ChainKinematics::unchecked(model, &moved(-step));
    // A body's centre's velocity (m/s) and its angular velocity at `at`.
    let rates = |at: &ChainKinematics, b: usize, com_mm: DVec3| -> (DVec3, DVec3) {
        let p = at.point_mm(b, com_mm);
        at.twists[b]
            .iter()
            .zip(qdot_rad_s)
            .fold((DVec3::ZERO, DVec3::ZERO), |(v, w), (t, qd)| {
                (v + t.velocity_of(p) * (*qd / 1000.0), w + t.angular * *qd)
            })
    };
    for (b, body) in model.bodies.iter().enumerate() {
        if body.parent.is_none() || body.mass_kg == 0.0 {
            continue;
        }
        let (v1, w1) = rates(&plus, b, body.com_mm);
        let (v0, w0) = rates(&minus, b, body.com_mm);
        let (_, omega) = rates(kin, b, body.com_mm);
        let (jv, jw) = ((v1 - v0) / (2.0 * step), (w1 - w0) / (2.0 * step));
        let inertia = inertia_now_kg_m2(model, kin, b);
        let force = body.mass_kg * jv;
        let moment = inertia * jw + omega.cross(inertia * omega);
        let p = kin.point_mm(b, body.com_mm);
        for (i, t) in tau.iter_mut().enumerate() {
            let tw = &kin.twists[b][i];
            *t += force.dot(tw.velocity_of(p) / 1000.0) + moment.dot(tw.angular);
        }
    }
    tau
}

/// The velocity terms `h = Ṁ q̇ − ½ ∂(q̇ᵀ M q̇)/∂q` (N·m), by central
/// differences of the mass matrix (its derivative along q̇, and along each
/// coordinate): Lagrange's form, the cross-check of [`velocity_terms_nm`].
pub fn velocity_terms_by_mass_matrix_nm(
    model: &ChainModel,
    q_rad: &[f64],
    qdot_rad_s: &[f64],
) -> Vec<f64> {
    let k = q_rad.len();
    if qdot_rad_s.iter().all(|v| *v == 0.0) {
        return vec![0.0; k];
    }
    let h = DIFFERENCE_STEP;
    let plus = mass_at(model, q_rad, qdot_rad_s, h);
    let minus = mass_at(model, q_rad, qdot_rad_s, -h);
    let mdot: Vec<f64> = plus
        .iter()
        .zip(&minus)
        .map(|(a, b)| (a - b) / (2.0 * h))
        .collect();
    (0..k)
        .map(|i| {
            let mut e = vec![0.0; k];
            e[i] = 1.0;
            let up = quadratic(&mass_at(model, q_rad, &e, h), qdot_rad_s, qdot_rad_s);
            let down = quadratic(&mass_at(model, q_rad, &e, -h), qdot_rad_s, qdot_rad_s);
            let mdot_qdot: f64 = (0..k).map(|j| mdot[i * k + j] * qdot_rad_s[j]).sum();
            mdot_qdot - 0.25 * (up - down) / h
        })
        .collect()
}

/// The moment (N·m, model frame) each bushing's damping applies to its
/// child body (its parent takes the opposite): it resists the rates of its
/// body-fixed x-y-z angles, `−C θ̇`, through the same map as its stiffness
/// (`statics::bushing_moments_nm`).
pub fn bushing_damping_moments_nm(
    model: &ChainModel,
    kin: &ChainKinematics,
    qdot_rad_s: &[f64],
) -> Vec<DVec3> {
    model
        .bushings
        .iter()
        .map(|b| {
            let (frame1, _, e) = bushing_angles(b, kin);
            let omega: DVec3 = qdot_rad_s
                .iter()
                .enumerate()
                .map(|(k, v)| {
                    (kin.twists[b.child][k].angular - kin.twists[b.parent][k].angular) * *v
                })
                .sum();
            let theta_dot = e.inverse() * (frame1.transpose() * omega);
            frame1 * (e.inverse().transpose() * -(b.damping_nm_s_per_rad * theta_dot))
        })
        .collect()
}

/// The bushings' damping (N·m per radian of each coordinate): each
/// bushing's damping moment on its child times the child's angular rate
/// relative to its parent.
pub fn bushing_damping_nm(
    model: &ChainModel,
    kin: &ChainKinematics,
    qdot_rad_s: &[f64],
) -> Vec<f64> {
    let mut tau = vec![0.0; model.coordinates.len()];
    let moments = bushing_damping_moments_nm(model, kin, qdot_rad_s);
    for (b, moment) in model.bushings.iter().zip(moments) {
        for (k, t) in tau.iter_mut().enumerate() {
            *t += moment.dot(kin.twists[b.child][k].angular - kin.twists[b.parent][k].angular);
        }
    }
    tau
}

/// The potential energy (J) whose gradient gravity's (or the field's) and
/// the bushings' generalised forces are: `−Σ w·p` of every weight and
/// `½ Σ θᵀ K θ` of every bushing.
pub fn potential_energy_j(model: &ChainModel, kin: &ChainKinematics, loads: &ChainLoads) -> f64 {
    let gravity: f64 = weights(model, kin, loads)
        .iter()
        .filter(|(b, _, _)| model.bodies[*b].parent.is_some())
        .map(|(_, at_mm, w)| -w.dot(*at_mm) / 1000.0)
        .sum();
    let springs: f64 = model
        .bushings
        .iter()
        .map(|b| {
            let (_, theta, _) = bushing_angles(b, kin);
            0.5 * theta.dot(b.stiffness_nm_per_rad * theta)
        })
        .sum();
    gravity + springs
}

/// What acts on the chain in motion besides its inertia.
#[derive(Debug, Clone, Copy)]
pub struct MotionForces<'a> {
    /// Gravity, the thorax's acceleration as a field, a helmet.
    pub loads: &'a ChainLoads,
    /// Each muscle's tension (N), or none (passive, no muscles).
    pub muscle_force_n: Option<&'a [f64]>,
    /// The muscles' generalised forces (N·m), computed already: in place
    /// of `muscle_force_n`'s when given.
    pub muscle_nm: Option<&'a [f64]>,
    /// Whether the bushings damp (HYOID's file: 10 % of their stiffness)
    /// and the dampers pull (seed 001's muscles).
    pub bushing_damping: bool,
    /// Range limits on the independent coordinates, or none (HYOID's
    /// file has none).
    pub limits: Option<RangeLimits>,
    /// A head restraint, or none.
    pub restraint: Option<HeadRestraint>,
    /// T1's turning now (`base_motion`; still for every built-in pulse).
    pub base_rotation: BaseRotation,
}

/// The generalised forces at a state (N·m per radian of each coordinate).
pub fn generalised_forces_nm(
    model: &ChainModel,
    kin: &ChainKinematics,
    qdot_rad_s: &[f64],
    forces: &MotionForces<'_>,
) -> Vec<f64> {
    let k = model.coordinates.len();
    let mut tau = gravity_generalised_nm(model, kin, forces.loads);
    let add = |tau: &mut Vec<f64>, more: Vec<f64>| {
        for (t, m) in tau.iter_mut().zip(more) {
            *t += m;
        }
    };
    add(&mut tau, bushing_generalised_nm(model, kin));
    if forces.bushing_damping {
        add(&mut tau, bushing_damping_nm(model, kin, qdot_rad_s));
        add(&mut tau, damper_generalised_nm(model, kin, qdot_rad_s));
    }
    if let Some(r) = forces.restraint {
        add(&mut tau, r.generalised_nm(model, kin, qdot_rad_s));
    }
    let rot = forces.base_rotation;
    if !rot.is_still() {
        add(
            &mut tau,
            rotation_generalised_nm(model, kin, qdot_rad_s, forces.loads, rot),
        );
    }
    if let Some(l) = forces.limits {
        add(&mut tau, l.forces_nm(model, &kin.q_rad, qdot_rad_s));
    }
    if let Some(nm) = forces.muscle_nm {
        add(&mut tau, nm.to_vec());
    } else if let Some(f) = forces.muscle_force_n {
        add(
            &mut tau,
            muscle_generalised_nm(&chain_paths(model, kin), f, k),
        );
    }
    tau
}

/// The accelerations `q̈` (rad/s²) at `q_rad`, `qdot_rad_s`.
///
/// Returns: an error for a state of the wrong size or not finite, or a
/// singular mass matrix.
pub fn acceleration_rad_s2(
    model: &ChainModel,
    q_rad: &[f64],
    qdot_rad_s: &[f64],
    forces: &MotionForces<'_>,
) -> Result<Vec<f64>, DynamicsError> {
    let k = model.coordinates.len();
    for got in [q_rad.len(), qdot_rad_s.len()] {
        if got != k {
            return Err(DynamicsError::WrongSize { expected: k, got });
        }
    }
    if !q_rad.iter().chain(qdot_rad_s).all(|v| v.is_finite()) {
        return Err(DynamicsError::NotFinite);
    }
    let kin = ChainKinematics::unchecked(model, q_rad);
    acceleration_at(model, &kin, qdot_rad_s, forces)
}

/// [`acceleration_rad_s2`] at placements already made (their sizes and
/// values checked by the caller).
pub fn acceleration_at(
    model: &ChainModel,
    kin: &ChainKinematics,
    qdot_rad_s: &[f64],
    forces: &MotionForces<'_>,
) -> Result<Vec<f64>, DynamicsError> {
    let k = model.coordinates.len();
    let mut m = mass_matrix_kg_m2(model, kin);
    let tau = generalised_forces_nm(model, kin, qdot_rad_s, forces);
    let h = velocity_terms_at(model, kin, qdot_rad_s);
    let mut rhs: Vec<f64> = tau.iter().zip(&h).map(|(t, h)| t - h).collect();
    solve_dense(&mut m, &mut rhs, k, 1e-14).ok_or(DynamicsError::Singular)
}
