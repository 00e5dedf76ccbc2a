//! The types of a muscle's path: the path itself with its pulls on the
//! bodies and its wraps, the warm-start cache, and why a path may not exist.
//! (Below both `path` and `active`, which use them.)

use glam::DVec3;

use super::geometry::shooting::Geodesic;
use super::{geodesic, world_from_surface, Arc, WrapError};
use crate::core::kinematics::Kinematics;
use crate::core::model::{BodyId, Model, SurfaceId};

/// A unit pull of a muscle on one body (multiply by the tension).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pull {
    pub body: BodyId,
    pub point_mm: DVec3,
    pub dir: DVec3,
}

/// One wrap of a path: its arc on one surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wrapped {
    /// Index into [`Model::surfaces`].
    pub surface: SurfaceId,
    /// In the surface's own frame.
    pub arc: Arc,
    /// Where the path meets and leaves the surface, world (mm).
    pub start_world_mm: DVec3,
    pub end_world_mm: DVec3,
}

/// A muscle's path in one pose.
#[derive(Debug, Clone, PartialEq)]
pub struct MusclePath {
    pub length_mm: f64,
    /// Wraps in order from the muscle's first point.
    pub wraps: Vec<Wrapped>,
    /// First point, each wrap's start and end, second point (world, mm).
    pub corners_mm: Vec<DVec3>,
    /// Unit pulls on bodies, first point first.
    pub pulls: Vec<Pull>,
}

impl MusclePath {
    /// Whether the path touches any surface.
    pub fn is_wrapped(&self) -> bool {
        !self.wraps.is_empty()
    }

    /// Points along the path for drawing, `per_arc` segments per geodesic.
    pub fn polyline(&self, model: &Model, kin: &Kinematics, per_arc: usize) -> Vec<DVec3> {
        let mut out = Vec::with_capacity(2 + self.wraps.len() * (per_arc + 1));
        out.push(self.corners_mm[0]);
        for w in &self.wraps {
            let s = &model.surfaces[w.surface];
            let m = world_from_surface(&kin.world_from_body[s.body], s);
            let c = &w.arc;
            let n = if c.length_mm > 0.0 { per_arc } else { 1 };
            out.extend(
                geodesic::trace(&s.shape, c.start_local_mm, c.start_dir, c.length_mm, n)
                    .into_iter()
                    .map(|x| m.transform_point3(x)),
            );
        }
        out.push(self.corners_mm[self.corners_mm.len() - 1]);
        out
    }
}

/// Last pose's iterative solutions, one entry per muscle, for warm starts.
#[derive(Debug, Clone, Default)]
pub struct PathCache {
    pub(super) warm: Vec<Option<(Vec<usize>, Vec<Geodesic>)>>,
}

/// Why a muscle has no path, with the surface concerned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PathError {
    pub surface: SurfaceId,
    pub error: WrapError,
}
