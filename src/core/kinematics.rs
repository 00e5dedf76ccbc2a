//! Kinematics: from the head angles (β, α, γ) to every joint coordinate by
//! the coupling laws, and to every body's placement and point position.
//!
//! Each body's placement relative to its parent is the product of its
//! joint's elementary motions, each defined on neutral coordinates:
//! `parent_from_body = m1 · m2 · …` and
//! `world_from_body = world_from_parent · parent_from_body`
//! (docs/model.md §Composition).

use glam::{DAffine3, DMat3, DQuat, DVec3};

use super::error::InputError;
use super::ids::{Angle, BodyId};
use super::model::{Model, MotionKind};

/// How far outside its range an angle may be and still count as the range
/// end (absorbs rounding in sweeps).
pub const RANGE_TOL_DEG: f64 = 1e-9;

/// The three head angles, in radians.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pose {
    pub beta_rad: f64,
    pub alpha_rad: f64,
    pub gamma_rad: f64,
}

impl Pose {
    /// The neutral pose.
    pub const NEUTRAL: Pose = Pose {
        beta_rad: 0.0,
        alpha_rad: 0.0,
        gamma_rad: 0.0,
    };

    /// A pose from angles in degrees.
    pub fn from_deg(beta_deg: f64, alpha_deg: f64, gamma_deg: f64) -> Pose {
        Pose {
            beta_rad: beta_deg.to_radians(),
            alpha_rad: alpha_deg.to_radians(),
            gamma_rad: gamma_deg.to_radians(),
        }
    }

    /// One angle, in degrees.
    pub fn deg(&self, a: Angle) -> f64 {
        self.rad(a).to_degrees()
    }

    /// One angle, in radians.
    pub fn rad(&self, a: Angle) -> f64 {
        match a {
            Angle::Beta => self.beta_rad,
            Angle::Alpha => self.alpha_rad,
            Angle::Gamma => self.gamma_rad,
        }
    }

    /// This pose with one angle replaced (radians).
    pub fn with(mut self, a: Angle, value_rad: f64) -> Pose {
        match a {
            Angle::Beta => self.beta_rad = value_rad,
            Angle::Alpha => self.alpha_rad = value_rad,
            Angle::Gamma => self.gamma_rad = value_rad,
        }
        self
    }

    /// Checks that every angle is finite and within the model's range.
    pub fn check(&self, model: &Model) -> Result<(), InputError> {
        for a in Angle::ALL {
            let v = self.deg(a);
            if !v.is_finite() {
                return Err(InputError::NotFinite { what: a.name() });
            }
            let r = model.range(a);
            if v < r.min_deg - RANGE_TOL_DEG || v > r.max_deg + RANGE_TOL_DEG {
                return Err(InputError::AngleOutOfRange {
                    angle: a,
                    value_deg: v,
                    min_deg: r.min_deg,
                    max_deg: r.max_deg,
                });
            }
        }
        Ok(())
    }
}

/// The model placed in one pose.
#[derive(Debug, Clone)]
pub struct Kinematics {
    pub pose: Pose,
    /// Every coupled coordinate, in its unit (deg or mm), indexed as
    /// [`Model::couplings`].
    pub coordinates: Vec<f64>,
    /// Placement of each body, indexed as [`Model::bodies`].
    pub world_from_body: Vec<DAffine3>,
    /// Position of each point (mm), indexed as [`Model::points`].
    pub points_mm: Vec<DVec3>,
}

impl Kinematics {
    /// Places the model in `pose`.
    ///
    /// Returns: an error if an angle is non-finite or out of range.
    ///
    /// # Example
    /// ```
    /// use neckload::core::{Kinematics, Model, Pose};
    /// let model = Model::builtin().expect("built-in model");
    /// let k = Kinematics::new(&model, Pose::from_deg(30.0, 0.0, 0.0)).expect("in range");
    /// let tc = model.point_id("TC").expect("TC");
    /// assert!(k.points_mm[tc].z < 162.0); // the head bends forward and down
    /// ```
    pub fn new(model: &Model, pose: Pose) -> Result<Kinematics, InputError> {
        pose.check(model)?;
        let drivers = [
            pose.deg(Angle::Beta),
            pose.deg(Angle::Alpha),
            pose.deg(Angle::Gamma),
        ];
        let coordinates: Vec<f64> = model
            .couplings
            .iter()
            .map(|c| c.eval(drivers[c.driver.index()]))
            .collect();
        let mut world_from_body = Vec::with_capacity(model.bodies.len());
        for b in &model.bodies {
            let mut parent_from_body = DAffine3::IDENTITY;
            for m in &b.joint {
                parent_from_body *= motion_transform(m.kind, coordinates[m.coordinate]);
            }
            let world_from_parent = b
                .parent
                .and_then(|p| world_from_body.get(p.index()).copied())
                .unwrap_or(DAffine3::IDENTITY);
            world_from_body.push(world_from_parent * parent_from_body);
        }
        let points_mm = model
            .points
            .iter()
            .map(|p| world_from_body[p.body].transform_point3(p.neutral_mm))
            .collect();
        Ok(Kinematics {
            pose,
            coordinates,
            world_from_body,
            points_mm,
        })
    }

    /// The net rotation of a body from neutral, in radians (the angle of its
    /// axis–angle form).
    pub fn net_rotation_rad(&self, body: BodyId) -> f64 {
        let m = self.world_from_body[body].matrix3;
        let q = DQuat::from_mat3(&DMat3::from_cols(m.x_axis, m.y_axis, m.z_axis));
        q.to_axis_angle()
            .1
            .abs()
            .min(std::f64::consts::TAU - q.to_axis_angle().1.abs())
    }
}

/// The rigid transform of one elementary motion at coordinate value `q`
/// (degrees for rotations, millimetres for translations).
fn motion_transform(kind: MotionKind, q: f64) -> DAffine3 {
    match kind {
        MotionKind::Rotation { through_mm, axis } => {
            let r = DMat3::from_axis_angle(axis, q.to_radians());
            DAffine3::from_mat3_translation(r, through_mm - r * through_mm)
        }
        MotionKind::Translation {
            direction,
            reference_mm,
        } => DAffine3::from_translation(direction * (q - reference_mm)),
    }
}
