//! Pure geometry of wrapping: shapes, arcs, closed forms, geodesics and
//! shooting. Imports only glam (like parry's `query` modules): nothing here
//! knows of bodies, muscles or poses.
//!
//! - [`sphere`] and [`cylinder`]: closed forms for one surface;
//! - [`geodesic`]: walking along a geodesic (exact on spheres and
//!   cylinders, RK4 on ellipsoids);
//! - [`shooting`]: the iterative method (geodesic shooting with Newton's
//!   method) for ellipsoids and for paths over several surfaces;
//! - [`horizon`]: starts for the shooting from every way round an
//!   ellipsoid;
//! - [`clearance`]: how far a straight leg stays outside a surface.
//!
//! Every surface is described in its own frame: centre at the origin; a
//! cylinder's axis and an ellipsoid's third semi-axis along +z.

pub mod clearance;
pub mod cylinder;
pub mod geodesic;
pub mod horizon;
pub mod shooting;
pub mod sphere;

use glam::DVec3;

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

    /// A bound on the length of a wrap arc: once round the surface's
    /// largest circumference (and along a cylinder's whole length). The
    /// iterative method rejects a step beyond it (Newton far from a
    /// solution may otherwise lengthen a geodesic without end).
    pub fn longest_arc_mm(&self) -> f64 {
        use std::f64::consts::TAU;
        match *self {
            Shape::Sphere { radius_mm } => TAU * radius_mm,
            Shape::Cylinder {
                radius_mm,
                half_length_mm,
            } => TAU * radius_mm + 2.0 * half_length_mm,
            Shape::Ellipsoid { radii_mm } => TAU * radii_mm.max_element(),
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

/// One wrap arc: the geodesic part of a path on one surface. Its points
/// and directions are in the surface's own frame (mm).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Arc {
    /// Where the path meets the surface, in the surface's frame (mm).
    pub start_local_mm: DVec3,
    /// Unit direction of the path there (tangent to the surface).
    pub start_dir: DVec3,
    /// Length of the geodesic, mm (0 for an arc on a cylinder's rim).
    pub length_mm: f64,
    /// Where the path leaves the surface, in the surface's frame (mm).
    pub end_local_mm: DVec3,
    /// Unit direction of the path there.
    pub end_dir: DVec3,
    /// The path crosses a cylinder's rim (an edge, not a smooth contact).
    pub on_edge: bool,
}

impl Arc {
    /// An arc that starts at `start` along `start_dir` and follows the
    /// geodesic for `length_mm`.
    pub fn along_geodesic(shape: &Shape, start: DVec3, start_dir: DVec3, length_mm: f64) -> Arc {
        let (end, end_dir) = geodesic::walk(shape, start, start_dir, length_mm);
        Arc {
            start_local_mm: start,
            start_dir,
            length_mm,
            end_local_mm: end,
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
