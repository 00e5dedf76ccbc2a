//! A muscle's path in a pose, and the forces it puts on the bodies.
//!
//! Behavior: in [`PathMode::Paper`] the path is the straight line between
//! the muscle's two points. In [`PathMode::Wrapped`] it is the shortest path
//! that does not enter any of the muscle's wrap surfaces and passes each on
//! the muscle's own side ([`crate::core::model::WrapRef::side`]): the
//! surfaces the straight line enters or passes on the other side become
//! active; one active sphere or cylinder is
//! solved in closed form, anything else by [`super::shooting`] (warm-started from
//! the last pose in a [`PathCache`], cold-started from closed-form guesses
//! if that fails or lands on the other side). Surfaces whose geodesic
//! shrinks to nothing are dropped and surfaces a straight leg enters are
//! added until neither happens.
//!
//! Forces: a muscle of tension T pulls each end towards the next point of
//! its path, and pulls a wrap surface's body with T·(−d_in) where the path
//! meets it and T·d_out where it leaves (d the path's unit direction, from
//! the first point to the second): the resultant of the path's bending.

use glam::DVec3;

use super::active::Wrapping;
pub use super::guess::{cold_start, shortest};
pub use super::types::{MusclePath, PathCache, PathError, Pull, Wrapped};
use super::{PathMode, WrapError};
use crate::core::kinematics::{Kinematics, Pose};
use crate::core::model::{BodyId, Model, MuscleId};

/// A geodesic shorter than this (mm) has lifted off.
const LIFT_OFF_MM: f64 = 1e-9;

/// Muscle `mi`'s path in the pose `kin`.
///
/// Behavior: straight in [`PathMode::Paper`] or without wrap surfaces;
/// otherwise the surfaces the straight line engages are made active, and
/// each round solves the active chain (closed form or shooting), drops a
/// surface whose geodesic has lifted off, adds one a leg now enters, until
/// neither happens (at most 2n + 2 rounds for n surfaces).
///
/// Returns: the path, or the surface where it could not be found.
pub fn muscle_path(
    model: &Model,
    kin: &Kinematics,
    mi: MuscleId,
    mode: PathMode,
    cache: &mut PathCache,
) -> Result<MusclePath, PathError> {
    let m = &model.muscles[mi];
    let p = kin.points_mm[m.points[0]];
    let q = kin.points_mm[m.points[1]];
    let body_p = model.points[m.points[0]].body;
    let body_q = model.points[m.points[1]].body;
    if mode == PathMode::Paper || m.wraps.is_empty() {
        return Ok(assemble(model, body_p, body_q, p, q, Vec::new()));
    }
    if cache.warm.len() < model.muscles.len() {
        cache.warm.resize(model.muscles.len(), None);
    }
    let w = Wrapping::new(model, kin, mi)?;
    let mut active = w.engaged_by_the_straight_line();
    let mut last_err = WrapError::NoConvergence;
    for _round in 0..2 * m.wraps.len() + 2 {
        if active.is_empty() {
            cache.warm[mi] = None;
            return Ok(assemble(model, body_p, body_q, p, q, Vec::new()));
        }
        let arcs = match w.arcs(&active, cache) {
            Ok(Some(arcs)) => arcs,
            Ok(None) => {
                active.clear();
                continue;
            }
            Err(e) => {
                last_err = e;
                break;
            }
        };
        // Drop lifted-off geodesics.
        if let Some(pos) = arcs
            .iter()
            .position(|c| !c.on_edge && c.length_mm < LIFT_OFF_MM)
        {
            active.remove(pos);
            continue;
        }
        if let Some(k) = w.newly_engaged(&active, &arcs) {
            let pos = active.iter().position(|&a| a > k).unwrap_or(active.len());
            active.insert(pos, k);
            continue;
        }
        return Ok(assemble(
            model,
            body_p,
            body_q,
            p,
            q,
            w.wrapped(&active, &arcs),
        ));
    }
    Err(PathError {
        surface: active
            .first()
            .map_or(m.wraps[0].surface, |&k| m.wraps[k].surface),
        error: last_err,
    })
}

/// The path through `corners` (p, each arc's start and end, q) and its pulls.
fn assemble(
    model: &Model,
    body_p: BodyId,
    body_q: BodyId,
    p: DVec3,
    q: DVec3,
    wraps: Vec<Wrapped>,
) -> MusclePath {
    let mut corners = Vec::with_capacity(2 + 2 * wraps.len());
    corners.push(p);
    for w in &wraps {
        corners.push(w.start_world_mm);
        corners.push(w.end_world_mm);
    }
    corners.push(q);
    let unit = |a: DVec3, b: DVec3| (b - a).try_normalize().unwrap_or(DVec3::ZERO);
    let mut pulls = Vec::with_capacity(corners.len());
    pulls.push(Pull {
        body: body_p,
        point_mm: p,
        dir: unit(p, corners[1]),
    });
    let mut length = 0.0;
    for (i, w) in wraps.iter().enumerate() {
        let body = model.surfaces[w.surface].body;
        let prev = corners[2 * i];
        let next = corners[2 * i + 3];
        pulls.push(Pull {
            body,
            point_mm: w.start_world_mm,
            dir: -unit(prev, w.start_world_mm),
        });
        pulls.push(Pull {
            body,
            point_mm: w.end_world_mm,
            dir: unit(w.end_world_mm, next),
        });
        length += (w.start_world_mm - prev).length() + w.arc.length_mm;
    }
    let before_q = corners[corners.len() - 2];
    length += (q - before_q).length();
    pulls.push(Pull {
        body: body_q,
        point_mm: q,
        dir: unit(q, before_q),
    });
    MusclePath {
        length_mm: length,
        wraps,
        corners_mm: corners,
        pulls,
    }
}

/// Each muscle's path length in the neutral pose with `paths` (mm; its
/// optimal length in the capacity and the min-max criterion), computed
/// once per model and kept in [`Model::constants`]. 0 for a muscle without
/// a path there (a broken variant in a sensitivity study).
pub fn neutral_lengths_mm(model: &Model, paths: PathMode) -> &[f64] {
    let slot = match paths {
        PathMode::Paper => 0,
        PathMode::Wrapped => 1,
    };
    model.constants.neutral_length_mm[slot].get_or_init(|| {
        let Ok(kin) = Kinematics::new(model, Pose::NEUTRAL) else {
            return vec![0.0; model.muscles.len()];
        };
        let mut cache = PathCache::default();
        (0..model.muscles.len())
            .map(|mi| {
                muscle_path(model, &kin, MuscleId(mi), paths, &mut cache)
                    .map_or(0.0, |p| p.length_mm)
            })
            .collect()
    })
}
