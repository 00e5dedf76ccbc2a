//! Muscle wrapping: wrap surfaces and the shortest path over them.
//!
//! A wrap surface (sphere, finite cylinder, ellipsoid) is fixed in a body.
//! A muscle that may wrap over it takes the shortest path from its first to
//! its second point that does not enter the surface: straight legs, tangent
//! to the surface, joined by a geodesic on it.
//!
//! - [`sphere`] and [`cylinder`]: closed forms for one surface;
//! - [`geodesic`]: walking along a geodesic (exact on spheres and
//!   cylinders, RK4 on ellipsoids);
//! - [`shooting`]: the iterative method (geodesic shooting with Newton's
//!   method) for ellipsoids and for paths over several surfaces;
//! - [`path`]: a muscle's path in a pose, and the forces it puts on bodies;
//! - [`clearance`]: how far a straight leg stays outside a surface.
//!
//! Every surface is described in its own frame: centre at the origin; a
//! cylinder's axis and an ellipsoid's third semi-axis along +z.

pub mod clearance;
pub mod cylinder;
pub mod geodesic;
pub mod path;
pub mod shooting;
pub mod sphere;

use glam::{DAffine3, DVec3};

use super::model::BodyId;

/// The shape of a wrap surface, in its own frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape {
    Sphere {
        radius_mm: f64,
    },
    /// Axis along z from −half_length to +half_length; flat caps.
    Cylinder {
        radius_mm: f64,
        half_length_mm: f64,
    },
    /// Semi-axes along x, y, z.
    Ellipsoid {
        radii_mm: DVec3,
    },
}

impl Shape {
    /// The diagonal of A in the quadric xᵀ·A·x = 1 (0 along a cylinder's
    /// axis).
    pub fn quadric(&self) -> DVec3 {
        match *self {
            Shape::Sphere { radius_mm: r } => DVec3::splat(1.0 / (r * r)),
            Shape::Cylinder { radius_mm: r, .. } => DVec3::new(1.0 / (r * r), 1.0 / (r * r), 0.0),
            Shape::Ellipsoid { radii_mm: a } => DVec3::ONE / (a * a),
        }
    }

    /// The outward unit normal at a point on (or near) the surface.
    pub fn normal(&self, x: DVec3) -> DVec3 {
        (self.quadric() * x).try_normalize().unwrap_or(DVec3::Z)
    }

    /// F(x) = xᵀ·A·x − 1: negative inside, zero on the (side) surface.
    pub fn level(&self, x: DVec3) -> f64 {
        x.dot(self.quadric() * x) - 1.0
    }

    /// `x` moved along `dir` onto the surface (the root nearest to `x`);
    /// `x` itself if the line misses it.
    pub fn project_along(&self, x: DVec3, dir: DVec3) -> DVec3 {
        let a = self.quadric();
        let qa = dir.dot(a * dir);
        let qb = 2.0 * x.dot(a * dir);
        let qc = x.dot(a * x) - 1.0;
        if qa <= 0.0 {
            return x;
        }
        let disc = qb * qb - 4.0 * qa * qc;
        if disc < 0.0 {
            return x;
        }
        let sq = disc.sqrt();
        let l1 = (-qb + sq) / (2.0 * qa);
        let l2 = (-qb - sq) / (2.0 * qa);
        let l = if l1.abs() < l2.abs() { l1 } else { l2 };
        x + dir * l
    }

    /// Half the extent along the axis for a cylinder; infinite otherwise.
    pub fn half_length_mm(&self) -> f64 {
        match *self {
            Shape::Cylinder { half_length_mm, .. } => half_length_mm,
            _ => f64::INFINITY,
        }
    }

    /// The name used in model files.
    pub fn kind_name(&self) -> &'static str {
        match self {
            Shape::Sphere { .. } => "sphere",
            Shape::Cylinder { .. } => "cylinder",
            Shape::Ellipsoid { .. } => "ellipsoid",
        }
    }
}

/// A wrap surface of the model.
#[derive(Debug, Clone)]
pub struct Surface {
    pub name: String,
    pub label: String,
    /// The body it is fixed in.
    pub body: BodyId,
    pub shape: Shape,
    /// From the surface's own frame to the body's neutral model coordinates
    /// (a rotation and a translation, mm).
    pub body_from_surface: DAffine3,
    /// Indices into [`super::model::Model::muscles`] of the muscles that may
    /// wrap over it.
    pub muscles: Vec<usize>,
    pub source: String,
}

/// Which lines of action the statics use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PathMode {
    /// Straight lines between the two points, as in the paper.
    Paper,
    /// Shortest paths over the model's wrap surfaces.
    #[default]
    Wrapped,
}

impl PathMode {
    pub const ALL: [PathMode; 2] = [PathMode::Paper, PathMode::Wrapped];

    pub fn name(self) -> &'static str {
        match self {
            PathMode::Paper => "paper",
            PathMode::Wrapped => "wrapped",
        }
    }

    pub fn parse(s: &str) -> Option<PathMode> {
        PathMode::ALL.into_iter().find(|m| m.name() == s)
    }
}

/// One wrap contact: the geodesic part of a path on one surface, in the
/// surface's own frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// Where the path meets the surface.
    pub start: DVec3,
    /// Unit direction of the path there (tangent to the surface).
    pub start_dir: DVec3,
    /// Length of the geodesic, mm (0 for a contact on a cylinder's rim).
    pub length_mm: f64,
    /// Where the path leaves the surface.
    pub end: DVec3,
    /// Unit direction of the path there.
    pub end_dir: DVec3,
    /// The path crosses a cylinder's rim (an edge, not a smooth contact).
    pub on_edge: bool,
}

impl Contact {
    /// A contact that starts at `start` along `start_dir` and follows the
    /// geodesic for `length_mm`.
    pub fn along_geodesic(
        shape: &Shape,
        start: DVec3,
        start_dir: DVec3,
        length_mm: f64,
    ) -> Contact {
        let (end, end_dir) = geodesic::walk(shape, start, start_dir, length_mm);
        Contact {
            start,
            start_dir,
            length_mm,
            end,
            end_dir,
            on_edge: false,
        }
    }
}

/// Why a path cannot be found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WrapError {
    /// One of the muscle's points lies inside the surface.
    EndInside,
    /// The iterative method did not converge from a warm or a cold start.
    NoConvergence,
    /// The path would cross a cylinder's rim and then wrap its side, which
    /// is not supported (the cylinder is too short for this pose).
    RimAndSide,
}

/// Where a wrap surface is in world coordinates.
pub fn world_from_surface(world_from_body: &DAffine3, s: &Surface) -> DAffine3 {
    *world_from_body * s.body_from_surface
}
