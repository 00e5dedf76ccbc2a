//! Muscle wrapping: wrap surfaces and the shortest path over them.
//!
//! A wrap surface (sphere, finite cylinder, ellipsoid) is fixed in a body.
//! A muscle that may wrap over it takes the shortest path from its first to
//! its second point that does not enter the surface: straight legs, tangent
//! to the surface, joined by a geodesic on it.
//!
//! - [`geometry`]: the pure geometry (shapes, arcs, closed forms,
//!   geodesics, shooting), which imports only glam;
//! - [`path`]: a muscle's path in a pose, and the forces it puts on bodies.
//!
//! The wrap surfaces themselves are model data ([`Surface`], re-exported
//! from the model); which lines of action to use is a solve option
//! ([`PathMode`]).

mod active;
pub mod geometry;
mod guess;
pub mod path;
mod types;

pub use super::model::Surface;
pub use super::options::PathMode;
pub use geometry::{
    clearance, cylinder, geodesic, horizon, shooting, sphere, Arc, Shape, WrapError,
};

use glam::DAffine3;

/// Where a wrap surface is in world coordinates.
pub fn world_from_surface(world_from_body: &DAffine3, s: &Surface) -> DAffine3 {
    *world_from_body * s.body_from_surface
}
