//! A chain model's kinematics: from the independent coordinates to every
//! body's placement (relative to neutral, `world_from_body`) and to its
//! Jacobian, the twist each coordinate gives it.
//!
//! `world_from_body = world_from_parent · m1 · m2 · …`, each `m` a
//! rotation about an axis through a point, both at neutral (the lumped
//! model's composition, docs/model.md §Composition). This is OpenSim's
//! CustomJoint: its rotations about the joint frame's axes in order, the
//! frame fixed in the parent (tests/hyoid.rs checks it against OpenSim).
//!
//! Layer: kinematics (tests/layers.rs reads this line).

use glam::{DAffine3, DMat3, DVec3};

use super::model::ChainModel;
use crate::core::error::InputError;

/// The rate at which one coordinate moves a body: a point `p` fixed in it
/// moves at `angular × p + linear` (per radian; `linear` in mm).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Twist {
    pub angular: DVec3,
    pub linear_mm: DVec3,
}

impl Twist {
    /// The rate of a point at `p_mm` (world) fixed in the body.
    pub fn velocity_of(&self, p_mm: DVec3) -> DVec3 {
        self.angular.cross(p_mm) + self.linear_mm
    }
}

/// Every body's placement and Jacobian at one set of coordinates.
#[derive(Debug, Clone)]
pub struct ChainKinematics {
    /// The independent coordinates (radians).
    pub q_rad: Vec<f64>,
    /// Each body's motion from neutral (model frame, mm).
    pub world_from_body: Vec<DAffine3>,
    /// `twists[body][coordinate]`.
    pub twists: Vec<Vec<Twist>>,
}

impl ChainKinematics {
    /// The placements at `q_rad`, one value per independent coordinate.
    ///
    /// Returns: an error naming the coordinate whose value is not finite
    /// or lies outside its range (by more than 1e-9 rad), or a wrong count.
    pub fn new(model: &ChainModel, q_rad: &[f64]) -> Result<ChainKinematics, InputError> {
        check_coordinates(model, q_rad)?;
        Ok(ChainKinematics::unchecked(model, q_rad))
    }

    /// As [`ChainKinematics::new`], without the range check (sweeps that
    /// have checked, derivatives).
    pub fn unchecked(model: &ChainModel, q_rad: &[f64]) -> ChainKinematics {
        let n = model.coordinates.len();
        let mut world_from_body = Vec::with_capacity(model.bodies.len());
        let mut twists: Vec<Vec<Twist>> = Vec::with_capacity(model.bodies.len());
        for b in &model.bodies {
            let (mut x, mut t) = match b.parent {
                Some(p) => (world_from_body[p], twists[p].clone()),
                None => (DAffine3::IDENTITY, vec![Twist::default(); n]),
            };
            for r in &b.joint {
                let axis_w = x.matrix3 * r.axis;
                let centre_w = x.transform_point3(r.through_mm);
                let tw = &mut t[r.independent];
                tw.angular += r.slope * axis_w;
                tw.linear_mm -= r.slope * axis_w.cross(centre_w);
                let angle = r.slope * q_rad.get(r.independent).copied().unwrap_or(0.0) + r.offset;
                x *= rotation_about(r.axis, r.through_mm, angle);
            }
            world_from_body.push(x);
            twists.push(t);
        }
        ChainKinematics {
            q_rad: q_rad.to_vec(),
            world_from_body,
            twists,
        }
    }

    /// Where a point fixed in `body` (at `neutral_mm`) is now.
    pub fn point_mm(&self, body: usize, neutral_mm: DVec3) -> DVec3 {
        self.world_from_body[body].transform_point3(neutral_mm)
    }

    /// A body's placement in OpenSim's ground: its frame's rotation and
    /// origin (m), as OpenSim's `getTransformInGround` gives it.
    pub fn opensim_placement(&self, model: &ChainModel, body: usize) -> (DMat3, DVec3) {
        let b = &model.bodies[body];
        let x = self.world_from_body[body];
        let osim_from_model = OSIM_FROM_MODEL_AXES;
        let rotation = osim_from_model * x.matrix3 * b.frame_axes;
        let origin = model.opensim_origin_m
            + osim_from_model * x.transform_point3(b.frame_origin_mm) / 1000.0;
        (rotation, origin)
    }
}

/// This model's axes (x ventral, y left, z cranial) in OpenSim's ground
/// (x forward, y up, z right).
pub const OSIM_FROM_MODEL_AXES: DMat3 = DMat3::from_cols(
    DVec3::new(1.0, 0.0, 0.0),
    DVec3::new(0.0, 0.0, -1.0),
    DVec3::new(0.0, 1.0, 0.0),
);

/// A rotation by `angle` about `axis` (unit) through `through`.
fn rotation_about(axis: DVec3, through: DVec3, angle: f64) -> DAffine3 {
    let r = DMat3::from_axis_angle(axis, angle);
    DAffine3::from_mat3_translation(r, through - r * through)
}

fn check_coordinates(model: &ChainModel, q_rad: &[f64]) -> Result<(), InputError> {
    if q_rad.len() != model.coordinates.len() {
        return Err(InputError::Coordinates {
            message: format!(
                "{} coordinates given, the model has {} ({})",
                q_rad.len(),
                model.coordinates.len(),
                model.coordinate_names()
            ),
        });
    }
    for (c, &q) in model.coordinates.iter().zip(q_rad) {
        if !q.is_finite() || q < c.min_rad - 1e-9 || q > c.max_rad + 1e-9 {
            return Err(InputError::Coordinates {
                message: format!(
                    "{} = {:.2}° is outside its range {:.1}° … {:.1}° ({})",
                    c.name,
                    q.to_degrees(),
                    c.min_rad.to_degrees(),
                    c.max_rad.to_degrees(),
                    c.label
                ),
            });
        }
    }
    Ok(())
}

/// A body's inertia about its centre of mass in the model frame now
/// (kg·m²): `R I₀ Rᵀ` from the file's tensor at neutral.
pub fn inertia_now_kg_m2(model: &ChainModel, kin: &ChainKinematics, body: usize) -> DMat3 {
    let [xx, yy, zz, xy, xz, yz] = model.bodies[body].inertia_kg_mm2;
    let i0 = DMat3::from_cols(
        DVec3::new(xx, xy, xz),
        DVec3::new(xy, yy, yz),
        DVec3::new(xz, yz, zz),
    ) * 1e-6;
    let r = kin.world_from_body[body].matrix3;
    r * i0 * r.transpose()
}
