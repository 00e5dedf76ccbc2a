//! T1's rotation in a simulation: the thorax (the base, T1 in the
//! nine-body chain) turning in the sagittal plane against time, as the
//! JARI volunteers' T1 does in a rear impact. The equations stay in the
//! base's frame, which now turns: gravity turns in it, and every mass
//! feels the frame's transport accelerations besides the pulse's uniform
//! field — Euler's α × r, the centripetal ω × (ω × r) and Coriolis'
//! 2 ω × v — and every body's rotational inertia the frame's turning.
//!
//! Layer: analyses (tests/layers.rs reads this line).

use glam::{DMat3, DVec3};

use super::kinematics::{inertia_now_kg_m2, ChainKinematics};
use super::model::ChainModel;
use super::pulse::{Pulse, PulseSample};
use super::statics::ChainLoads;

/// The base's rotation at an instant, about the lateral axis: extension +
/// as the coordinates (the head turning back), so about −y.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BaseRotation {
    pub angle_rad: f64,
    pub rate_rad_s: f64,
    pub accel_rad_s2: f64,
}

impl BaseRotation {
    /// Whether it turns at all now (a zero rotation adds nothing).
    pub fn is_still(&self) -> bool {
        self.angle_rad == 0.0 && self.rate_rad_s == 0.0 && self.accel_rad_s2 == 0.0
    }

    /// ω and α in the base's frame.
    pub fn omega(&self) -> DVec3 {
        -DVec3::Y * self.rate_rad_s
    }
    pub fn alpha(&self) -> DVec3 {
        -DVec3::Y * self.accel_rad_s2
    }

    /// A field fixed in the world (G; gravity's 1 G up) as the turned
    /// base sees it: a base extended by φ sees "up" lean forward by φ.
    ///
    /// Example: at φ = 90° gravity's (0, 0, 1) reads (1, 0, 0).
    pub fn field_in_base(&self, world_g: DVec3) -> DVec3 {
        DMat3::from_rotation_y(self.angle_rad) * world_g
    }

    /// The transport acceleration (m/s²) of a point at `r_m` from the
    /// base's origin moving at `v_m_s` in the base's frame: α × r +
    /// ω × (ω × r) + 2 ω × v (the base origin's own acceleration is the
    /// pulse's uniform field).
    pub fn transport_m_s2(&self, r_m: DVec3, v_m_s: DVec3) -> DVec3 {
        let w = self.omega();
        self.alpha().cross(r_m) + w.cross(w.cross(r_m)) + 2.0 * w.cross(v_m_s)
    }

    /// A body's angular acceleration from the frame's turning (rad/s²), its
    /// angular velocity in the base being `omega_rel`: α + ω × ω_rel.
    pub fn angular_transport(&self, omega_rel: DVec3) -> DVec3 {
        self.alpha() + self.omega().cross(omega_rel)
    }
}

/// The generalised forces (N·m) of the base's turning at `kin`,
/// `qdot_rad_s`: each body's mass times its transport acceleration, and
/// its inertia's `I (α + ω × ω_rel) + Ω × I Ω − ω_rel × I ω_rel` (Ω the
/// absolute angular velocity), with a helmet as a point mass on the head.
///
/// Returns: zeros for a still base.
pub fn rotation_generalised_nm(
    model: &ChainModel,
    kin: &ChainKinematics,
    qdot_rad_s: &[f64],
    loads: &ChainLoads,
    rot: BaseRotation,
) -> Vec<f64> {
    let k = model.coordinates.len();
    let mut tau = vec![0.0; k];
    if rot.is_still() {
        return tau;
    }
    let mut masses: Vec<(usize, DVec3, f64, bool)> = model
        .bodies
        .iter()
        .enumerate()
        .filter(|(_, b)| b.parent.is_some() && b.mass_kg > 0.0)
        .map(|(i, b)| (i, b.com_mm, b.mass_kg, true))
        .collect();
    if let (Some(h), Some(head)) = (loads.helmet, model.head()) {
        masses.push((head, h.com_mm, h.mass_kg, false));
    }
    for (b, at_mm, mass_kg, turns) in masses {
        let p_mm = kin.point_mm(b, at_mm);
        let tw = &kin.twists[b];
        let v_mm_s: DVec3 = tw
            .iter()
            .zip(qdot_rad_s)
            .map(|(t, v)| t.velocity_of(p_mm) * *v)
            .sum();
        let w_rel: DVec3 = tw.iter().zip(qdot_rad_s).map(|(t, v)| t.angular * *v).sum();
        let force_n = -mass_kg * rot.transport_m_s2(p_mm / 1000.0, v_mm_s / 1000.0);
        let moment_nm = match turns {
            true => {
                let i = inertia_now_kg_m2(model, kin, b);
                let big_w = rot.omega() + w_rel;
                -(i * rot.angular_transport(w_rel) + big_w.cross(i * big_w)
                    - w_rel.cross(i * w_rel))
            }
            false => DVec3::ZERO,
        };
        for (c, t) in tau.iter_mut().enumerate() {
            *t += force_n.dot(tw[c].velocity_of(p_mm)) / 1000.0 + moment_nm.dot(tw[c].angular);
        }
    }
    tau
}

/// T1's rotation at `t_s` under `pulse`: a pulse file's column
/// `t1_extension_rad_s2`; none for the built-in pulses.
pub fn pulse_rotation(pulse: &Pulse<'_>, t_s: f64) -> BaseRotation {
    match pulse {
        Pulse::Table(samples) => rotation_of_samples(samples, t_s),
        _ => BaseRotation::default(),
    }
}

/// The rotation at `t_s` of a base whose angular acceleration is linear
/// between samples (0 before the first and after the last), at rest at
/// t = 0: the rate and angle integrated exactly.
pub fn rotation_of_samples(samples: &[PulseSample], t_s: f64) -> BaseRotation {
    let (mut angle, mut rate, mut last_t) = (0.0, 0.0, 0.0f64);
    let mut accel = 0.0;
    for w in samples.windows(2) {
        let (t0, a0) = (w[0].t_s, w[0].extension_rad_s2);
        let (t1, a1) = (w[1].t_s, w[1].extension_rad_s2);
        let slope = (a1 - a0) / (t1 - t0);
        if (t0..=t1).contains(&t_s) {
            accel = a0 + slope * (t_s - t0);
        }
        let end = t1.min(t_s);
        if end <= t0 {
            break;
        }
        // α = a0 + slope τ over [t0, end].
        let tau = end - t0;
        angle += rate * tau + a0 * tau * tau / 2.0 + slope * tau.powi(3) / 6.0;
        rate += a0 * tau + slope * tau * tau / 2.0;
        last_t = end;
    }
    // Past the last sample the base turns on at its last rate.
    angle += rate * (t_s - last_t).max(0.0);
    BaseRotation {
        angle_rad: angle,
        rate_rad_s: rate,
        accel_rad_s2: accel,
    }
}
