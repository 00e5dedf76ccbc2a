//! The loads of a chain model in motion, at one state of a simulation:
//! its accelerations, every joint's reaction with the bodies' inertia in
//! the balance (d'Alembert's −m a and −(I α + ω × I ω)) and the bushings'
//! damping beside their stiffness, and the load the neck puts on the head
//! (the head's mass times its acceleration less its weight, the field's:
//! what a dummy's upper-neck load cell reads, muscles and all).
//!
//! The frame is the thorax's, which the pulse accelerates: its
//! acceleration is in the field (`loads.acceleration_g`), so the bodies'
//! accelerations here are relative to T1.
//!
//! Layer: analyses (tests/layers.rs reads this line).

use glam::{DMat3, DVec3};

use super::base_motion::BaseRotation;
use super::dampers::damper_tensions_n;
use super::dynamics::{
    acceleration_rad_s2, bushing_damping_moments_nm, inertia_now_kg_m2, DynamicsError, MotionForces,
};
use super::kinematics::ChainKinematics;
use super::model::ChainModel;
use super::muscle_dynamics::tendon_forces_n;
use super::paths::{chain_paths, damper_paths, ChainPaths};
use super::reactions::{joint_centre_mm, joint_load, reactions_of, ExtraLoad, JointReaction};
use super::restraint::Contact;
use super::simulate::Simulation;
use crate::core::statics::JointLoad;

/// The time step along q̇ of the velocity-product accelerations' central
/// differences (s).
const DIFFERENCE_STEP_S: f64 = 1e-6;

/// The load the neck puts on the head (skull, jaw, helmet), in the head's
/// own axes (the model's at neutral, turned with the skull): x forward, y
/// left, z up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeadLoad {
    /// Force on the head (N).
    pub force_n: DVec3,
    /// Moment on the head about the skull's joint centre (the C0–C1 joint,
    /// the occipital condyles; N·m): + y tips the head forward.
    pub moment_nm: DVec3,
}

/// Everything [`loads_at`] finds at one state.
#[derive(Debug, Clone)]
pub struct MotionLoads {
    pub qddot_rad_s2: Vec<f64>,
    /// Each joint's reaction on its child, in the order of the bodies.
    pub reactions: Vec<JointReaction>,
    /// The same as loads in the joints' frames, as the statics report
    /// them (`reactions::joint_load`).
    pub joint_loads: Vec<JointLoad>,
    /// The neck's load on the head; `None` without a body named `skull`.
    pub head: Option<HeadLoad>,
    /// Each muscle's tension (N): held, from its activation, length and
    /// speed, or 0 with the muscles off.
    pub tension_n: Vec<f64>,
    /// The head restraint's push on the head, if it touches.
    pub restraint: Option<Contact>,
}

/// A body's acceleration relative to T1 at a state: its centre of mass's
/// (m/s²), its angular one (rad/s²) and angular velocity (rad/s).
struct BodyMotion {
    com_m_s2: DVec3,
    angular_rad_s2: DVec3,
    angular_rad_s: DVec3,
    /// The point's velocity relative to T1 (m/s).
    velocity_m_s: DVec3,
}

impl BodyMotion {
    /// The same with T1's turning added (its frame's transport
    /// accelerations; `base_motion`): the point at `at_mm` now.
    fn turned(self, rot: BaseRotation, at_mm: DVec3) -> BodyMotion {
        if rot.is_still() {
            return self;
        }
        BodyMotion {
            com_m_s2: self.com_m_s2 + rot.transport_m_s2(at_mm / 1000.0, self.velocity_m_s),
            angular_rad_s2: self.angular_rad_s2 + rot.angular_transport(self.angular_rad_s),
            angular_rad_s: self.angular_rad_s + rot.omega(),
            velocity_m_s: self.velocity_m_s,
        }
    }
}

/// The velocity of point `p_mm` (at neutral) fixed in body `b` (mm/s)
/// and its angular velocity (rad/s) at `kin`, `qdot`.
fn body_velocity(kin: &ChainKinematics, qdot: &[f64], b: usize, p_mm: DVec3) -> (DVec3, DVec3) {
    let p = kin.point_mm(b, p_mm);
    let tw = &kin.twists[b];
    let v = tw
        .iter()
        .zip(qdot)
        .map(|(t, w)| t.velocity_of(p) * *w)
        .sum();
    let omega = tw.iter().zip(qdot).map(|(t, w)| t.angular * *w).sum();
    (v, omega)
}

/// The kinematics at a state and a step along q̇ either side of it (for
/// the velocity-product accelerations' central differences; none at rest).
struct StateKinematics<'a> {
    now: ChainKinematics,
    either_side: Option<(ChainKinematics, ChainKinematics)>,
    qdot: &'a [f64],
    qddot: &'a [f64],
}

impl<'a> StateKinematics<'a> {
    fn new(model: &ChainModel, q: &[f64], qdot: &'a [f64], qddot: &'a [f64]) -> Self {
        let h = DIFFERENCE_STEP_S;
        let moved = |s: f64| -> Vec<f64> { q.iter().zip(qdot).map(|(a, v)| a + s * v).collect() };
        let either_side = qdot.iter().any(|v| *v != 0.0).then(|| {
            (
                ChainKinematics::unchecked(model, &moved(h)),
                ChainKinematics::unchecked(model, &moved(-h)),
            )
        });
        StateKinematics {
            now: ChainKinematics::unchecked(model, q),
            either_side,
            qdot,
            qddot,
        }
    }

    /// Body `b`'s accelerations: `J q̈ + J̇ q̇`, the second term by central
    /// differences of the velocity along q̇ (q̇ held).
    fn body_motion(&self, b: usize, point_mm: DVec3) -> BodyMotion {
        let (a0, alpha0) = body_velocity(&self.now, self.qddot, b, point_mm);
        let (velocity, omega) = body_velocity(&self.now, self.qdot, b, point_mm);
        let (mut a, mut alpha) = (a0, alpha0);
        if let Some((plus, minus)) = &self.either_side {
            let h = DIFFERENCE_STEP_S;
            let (v1, w1) = body_velocity(plus, self.qdot, b, point_mm);
            let (v0, w0) = body_velocity(minus, self.qdot, b, point_mm);
            a += (v1 - v0) / (2.0 * h);
            alpha += (w1 - w0) / (2.0 * h);
        }
        BodyMotion {
            com_m_s2: a / 1000.0,
            angular_rad_s2: alpha,
            angular_rad_s: omega,
            velocity_m_s: velocity / 1000.0,
        }
    }
}

/// Every body's d'Alembert load at a state: −m a at its centre of mass
/// and −(I α + ω × I ω), and the helmet's −m a on the skull.
fn inertial_loads(
    model: &ChainModel,
    state: &StateKinematics<'_>,
    (helmet, rot): (Option<super::statics::ChainHelmet>, BaseRotation),
    skull: Option<usize>,
) -> Vec<ExtraLoad> {
    let kin = &state.now;
    let mut extra = vec![ExtraLoad::default(); model.bodies.len()];
    for (b, body) in model.bodies.iter().enumerate() {
        if body.parent.is_none() || body.mass_kg == 0.0 {
            continue;
        }
        let m = state
            .body_motion(b, body.com_mm)
            .turned(rot, kin.point_mm(b, body.com_mm));
        let inertia = inertia_now_kg_m2(model, kin, b);
        let f = -body.mass_kg * m.com_m_s2;
        let spin = inertia * m.angular_rad_s2 + m.angular_rad_s.cross(inertia * m.angular_rad_s);
        let com = kin.point_mm(b, body.com_mm);
        extra[b].force_n += f;
        extra[b].moment_nmm += com.cross(f) - spin * 1000.0;
    }
    if let (Some(h), Some(s)) = (helmet, skull) {
        let m = state
            .body_motion(s, h.com_mm)
            .turned(rot, kin.point_mm(s, h.com_mm));
        let f = -h.mass_kg * m.com_m_s2;
        extra[s].force_n += f;
        extra[s].moment_nmm += kin.point_mm(s, h.com_mm).cross(f);
    }
    extra
}

/// The loads at time `t_s` of `sim` in state (`q_rad`, `qdot_rad_s`).
///
/// Returns: them, or why the state has no acceleration.
pub fn loads_at(
    sim: &Simulation<'_>,
    t_s: f64,
    (q_rad, qdot_rad_s): (&[f64], &[f64]),
    activation: &[f64],
) -> Result<MotionLoads, DynamicsError> {
    let model = sim.model;
    let (loads, rot) = sim.loads_turned_at(t_s);
    let tension_n: Vec<f64> = match (sim.excitation, sim.muscle_force_n) {
        (Some(_), _) => {
            let paths = chain_paths(model, &ChainKinematics::unchecked(model, q_rad));
            tendon_forces_n(model, &paths, qdot_rad_s, activation)
        }
        (None, Some(f)) => f.to_vec(),
        (None, None) => vec![0.0; model.muscles.len()],
    };
    let forces = MotionForces {
        loads: &loads,
        muscle_force_n: Some(&tension_n),
        muscle_nm: None,
        bushing_damping: sim.bushing_damping,
        limits: sim.limits,
        restraint: sim.restraint,
        base_rotation: rot,
    };
    let qddot = acceleration_rad_s2(model, q_rad, qdot_rad_s, &forces)?;
    let state = StateKinematics::new(model, q_rad, qdot_rad_s, &qddot);
    let kin = &state.now;
    let skull = model.head();
    let mut extra = inertial_loads(model, &state, (loads.helmet, rot), skull);
    // The restraint's push is on the head, as its weight is.
    let contact = sim
        .restraint
        .and_then(|r| r.contact(model, kin, qdot_rad_s));
    if let (Some(c), Some(s)) = (contact, skull) {
        extra[s].force_n += c.force_n;
        extra[s].moment_nmm += c.point_mm.cross(c.force_n);
    }
    // The head's load from its weights, inertia and the restraint: the
    // bushings and the muscles that cross into it are the neck's.
    let head = skull.map(|s| head_load(model, kin, &loads, &extra, s));
    if sim.bushing_damping {
        let damping = bushing_damping_moments_nm(model, kin, qdot_rad_s);
        for (b, m) in model.bushings.iter().zip(damping) {
            extra[b.child].moment_nmm += m * 1000.0;
            extra[b.parent].moment_nmm -= m * 1000.0;
        }
    }
    // The dampers pull between bodies as the muscles do.
    let (paths, pulls) = pulling_elements(model, kin, qdot_rad_s, &tension_n, sim.bushing_damping);
    let muscles = Some((&paths, &pulls[..]));
    let reactions = reactions_of(model, kin, muscles, &loads, &extra);
    let joint_loads = reactions
        .iter()
        .map(|j| joint_load(model, kin, j))
        .collect();
    Ok(MotionLoads {
        qddot_rad_s2: qddot,
        reactions,
        joint_loads,
        head,
        tension_n,
        restraint: contact,
    })
}

/// The muscles' paths and tensions, and after them the dampers' (when
/// the damping acts), as one list for the reactions.
fn pulling_elements(
    model: &ChainModel,
    kin: &ChainKinematics,
    qdot_rad_s: &[f64],
    tension_n: &[f64],
    damping: bool,
) -> (ChainPaths, Vec<f64>) {
    let mut paths = chain_paths(model, kin);
    let mut pulls = tension_n.to_vec();
    if damping && !model.dampers.is_empty() {
        let d = damper_paths(model, kin);
        pulls.extend(damper_tensions_n(model, &d, qdot_rad_s));
        paths.points_mm.extend(d.points_mm);
        paths.length_mm.extend(d.length_mm);
        paths.moment_arm_mm.extend(d.moment_arm_mm);
    }
    (paths, pulls)
}

/// The neck's load on the head: minus the weights and d'Alembert loads
/// on the skull and every body beyond it (`extra` holds only the
/// d'Alembert loads and the restraint's push here), about the skull's joint centre,
/// in the skull's axes.
fn head_load(
    model: &ChainModel,
    kin: &ChainKinematics,
    loads: &super::statics::ChainLoads,
    extra: &[ExtraLoad],
    skull: usize,
) -> HeadLoad {
    let in_head = |b: usize| {
        let mut at = Some(b);
        while let Some(x) = at {
            if x == skull {
                return true;
            }
            at = model.bodies[x].parent;
        }
        false
    };
    let (mut f, mut m) = (DVec3::ZERO, DVec3::ZERO);
    for (b, at_mm, w) in super::statics::weights(model, kin, loads) {
        if in_head(b) {
            f += w;
            m += at_mm.cross(w);
        }
    }
    for (b, e) in extra.iter().enumerate() {
        if in_head(b) {
            f += e.force_n;
            m += e.moment_nmm;
        }
    }
    let centre = joint_centre_mm(model, kin, skull);
    let (force, moment) = (-f, (-m - centre.cross(-f)) / 1000.0);
    let head_from_model: DMat3 = kin.world_from_body[skull].matrix3.transpose();
    HeadLoad {
        force_n: head_from_model * force,
        moment_nm: head_from_model * moment,
    }
}

/// The loads at every output time of a trajectory of `sim`.
///
/// Returns: them, or the first state without an acceleration and its
/// time.
pub fn loads_along(
    sim: &Simulation<'_>,
    t: &super::simulate::Trajectory,
) -> Result<Vec<MotionLoads>, (f64, DynamicsError)> {
    t.time_s
        .iter()
        .zip(t.q_rad.iter().zip(&t.qdot_rad_s))
        .enumerate()
        .map(|(i, (time, (q, qd)))| {
            let a = t.activation.get(i).map_or(&[][..], |a| &a[..]);
            loads_at(sim, *time, (q, qd), a).map_err(|e| (*time, e))
        })
        .collect()
}
