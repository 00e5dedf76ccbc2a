//! A chain model's bushings at rest: the rotational springs between two
//! bodies (HYOID's intervertebral bushings, the nine-body chain's joint
//! springs), their moments and generalised forces.
//!
//! Layer: statics (tests/layers.rs reads this line).

use glam::{DMat3, DVec3};

use super::kinematics::ChainKinematics;
use super::model::{Bushing, ChainModel};

/// Body-fixed x-y-z angles of a rotation matrix, and the matrix E whose
/// columns are the angles' axes, so that ω = E θ̇ (in the first frame).
fn xyz_angles(r: DMat3) -> (DVec3, DMat3) {
    let t2 = r.z_axis.x.clamp(-1.0, 1.0).asin();
    let t1 = (-r.z_axis.y).atan2(r.z_axis.z);
    let t3 = (-r.y_axis.x).atan2(r.x_axis.x);
    let e1 = DVec3::X;
    let e2 = DMat3::from_rotation_x(t1) * DVec3::Y;
    let e3 = DMat3::from_rotation_x(t1) * DMat3::from_rotation_y(t2) * DVec3::Z;
    (DVec3::new(t1, t2, t3), DMat3::from_cols(e1, e2, e3))
}

/// The moment (N·m, model frame) each bushing applies to its child body
/// (its parent takes the opposite): `E⁻ᵀ (−K θ)` in the parent's bushing
/// frame, E the map from the angles' rates to angular velocity, so that
/// its power is the angles' generalised force times their rates.
pub fn bushing_moments_nm(model: &ChainModel, kin: &ChainKinematics) -> Vec<DVec3> {
    model
        .bushings
        .iter()
        .map(|b| {
            let (frame1, theta, e) = bushing_angles(b, kin);
            frame1 * (e.inverse().transpose() * -(b.stiffness_nm_per_rad * theta))
        })
        .collect()
}

/// A bushing's frame on its parent now (model frame), its body-fixed
/// x-y-z angles and the map E from their rates to angular velocity (in
/// that frame).
pub(crate) fn bushing_angles(b: &Bushing, kin: &ChainKinematics) -> (DMat3, DVec3, DMat3) {
    let frame1 = kin.world_from_body[b.parent].matrix3 * b.axes;
    let rel = frame1.transpose() * kin.world_from_body[b.child].matrix3 * b.axes;
    let (theta, e) = xyz_angles(rel);
    (frame1, theta, e)
}

/// The generalised force of the bushings about each independent
/// coordinate (N·m per radian): each bushing's moment on its child times
/// the child's angular rate relative to its parent. The moment resists the
/// body-fixed x-y-z angles, `−K θ`, a potential's gradient, so this is
/// that potential's generalised force.
pub fn bushing_generalised_nm(model: &ChainModel, kin: &ChainKinematics) -> Vec<f64> {
    let mut tau = vec![0.0; model.coordinates.len()];
    for (b, m_child) in model.bushings.iter().zip(bushing_moments_nm(model, kin)) {
        for (k, t) in tau.iter_mut().enumerate() {
            let omega = kin.twists[b.child][k].angular - kin.twists[b.parent][k].angular;
            *t += m_child.dot(omega);
        }
    }
    tau
}
