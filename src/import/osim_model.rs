//! An OpenSim model's mechanics as `neckload import-osim` reads them
//! (the types; `osim_doc.rs` reads them from the document):
//! coordinates, coordinate couplers, bodies (mass, centre of mass,
//! inertia), CustomJoints and WeldJoints, muscles with their path points
//! and Millard2012 parameters, bushings and gravity. OpenSim's own frame
//! and units (metres, radians); `chain_toml.rs` converts.
//!
//! What it reads is what HYOID 1.2 uses; anything else it meets (a
//! conditional path point, a wrap object, another muscle model, a spline
//! of more than two points, a coupler of several coordinates) is an error
//! naming its line, never silently dropped (`osim_schema.rs`, an
//! allow-list). Forces with `appliesForce` false and constraints with
//! `isEnforced` false are left out, as OpenSim leaves them out. Every
//! number is checked where it is read: finite and in its physical range,
//! each error at the `.osim`'s own line and column; every name a coupler,
//! path point or bushing refers to must exist.

use glam::{DAffine3, DVec3};

/// A coordinate of a joint.
#[derive(Debug, Clone)]
pub struct OsimCoordinate {
    pub name: String,
    pub range: [f64; 2],
    pub locked: bool,
}

/// A CoordinateCouplerConstraint `dependent = slope · independent + offset`
/// (a two-point SimmSpline or a LinearFunction).
#[derive(Debug, Clone)]
pub struct OsimCoupler {
    pub name: String,
    pub dependent: String,
    pub independent: String,
    pub slope: f64,
    pub offset: f64,
    pub function_text: String,
}

/// One TransformAxis of a CustomJoint: `value = slope · coordinate + offset`
/// (a Constant has no coordinate and slope 0).
#[derive(Debug, Clone)]
pub struct OsimAxis {
    pub rotation: bool,
    pub axis: DVec3,
    pub coordinate: Option<String>,
    pub slope: f64,
    pub offset: f64,
}

/// A joint: parent and child body with the offset frames, and its axes
/// (empty for a WeldJoint).
#[derive(Debug, Clone)]
pub struct OsimJoint {
    pub name: String,
    pub kind: String,
    pub parent: String,
    pub parent_from_frame: DAffine3,
    pub child: String,
    pub child_from_frame: DAffine3,
    pub axes: Vec<OsimAxis>,
    pub coordinates: Vec<OsimCoordinate>,
}

#[derive(Debug, Clone)]
pub struct OsimBody {
    pub name: String,
    pub mass_kg: f64,
    pub com_m: DVec3,
    /// Ixx Iyy Izz Ixy Ixz Iyz about the centre of mass, body axes.
    pub inertia: [f64; 6],
}

#[derive(Debug, Clone)]
pub struct OsimMuscle {
    pub name: String,
    /// (body, location in the body frame, metres).
    pub path: Vec<(String, DVec3)>,
    pub max_isometric_force_n: f64,
    pub optimal_fiber_length_m: f64,
    pub tendon_slack_length_m: f64,
    pub pennation_at_optimal_rad: f64,
    /// The lowest activation (OpenSim's static optimisation bound).
    pub minimum_activation: f64,
    /// min, transition, max normalised active fibre length, shallow
    /// ascending slope, minimum value (ActiveForceLengthCurve).
    pub active_force_length: [f64; 5],
    /// What only the dynamics use (OpenSim's defaults where absent).
    pub dynamics: OsimMuscleDynamics,
}

/// A Millard2012 muscle's properties that only a forward simulation uses.
#[derive(Debug, Clone)]
pub struct OsimMuscleDynamics {
    pub ignore_tendon_compliance: bool,
    pub max_contraction_velocity: f64,
    pub activation_time_constant: f64,
    pub deactivation_time_constant: f64,
    pub ignore_activation_dynamics: bool,
    pub default_activation: f64,
    pub fiber_damping: f64,
    pub maximum_pennation_angle: f64,
    pub force_velocity: [f64; 8],
    pub tendon_strain_at_one_norm_force: f64,
}

#[derive(Debug, Clone)]
pub struct OsimBushing {
    pub name: String,
    pub frame1: String,
    pub frame2: String,
    pub rotational_stiffness: DVec3,
    pub translational_stiffness: DVec3,
    pub rotational_damping: DVec3,
    pub translational_damping: DVec3,
}

#[derive(Debug, Clone, Default)]
pub struct OsimModel {
    pub name: String,
    pub gravity: DVec3,
    pub bodies: Vec<OsimBody>,
    pub joints: Vec<OsimJoint>,
    pub couplers: Vec<OsimCoupler>,
    pub muscles: Vec<OsimMuscle>,
    pub bushings: Vec<OsimBushing>,
}

/// A problem at a line and column of the `.osim` text.
pub type Located = (roxmltree::TextPos, String);
