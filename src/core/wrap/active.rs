//! One muscle's wrapping in one pose: its surfaces placed in the world, the
//! closed forms that decide which are engaged, and one round's solution of
//! the active chain (closed form for one sphere or cylinder, shooting
//! otherwise, warm-started from the last pose).

use glam::{DAffine3, DVec3};

use super::geometry::shooting::Placed;
use super::guess::shortest;
use super::types::{PathCache, PathError, Wrapped};
use super::{cylinder, sphere, world_from_surface, Arc, Shape, WrapError};
use crate::core::kinematics::Kinematics;
use crate::core::model::{Model, MuscleId, SurfaceId};

/// Muscle `mi`'s wrap surfaces in one pose.
pub(super) struct Wrapping<'a> {
    model: &'a Model,
    mi: MuscleId,
    /// The muscle's two points, world (mm).
    p: DVec3,
    q: DVec3,
    /// World from each wrap surface's frame, in the muscle's wrap order.
    frames: Vec<DAffine3>,
    inverses: Vec<DAffine3>,
    /// Each sphere's or cylinder's closed form between the two points
    /// (`None` for an ellipsoid): whether the surface is used and, if it is
    /// the only one, the path.
    direct: Vec<Option<Result<Option<Arc>, WrapError>>>,
}

impl<'a> Wrapping<'a> {
    /// Places the surfaces; an error if a point of the muscle lies inside
    /// one (no path exists).
    pub(super) fn new(
        model: &'a Model,
        kin: &Kinematics,
        mi: MuscleId,
    ) -> Result<Wrapping<'a>, PathError> {
        let m = &model.muscles[mi];
        let frames: Vec<DAffine3> = m
            .wraps
            .iter()
            .map(|w| {
                let s = &model.surfaces[w.surface];
                world_from_surface(&kin.world_from_body[s.body], s)
            })
            .collect();
        let inverses = frames.iter().map(|f| f.inverse()).collect();
        let mut w = Wrapping {
            model,
            mi,
            p: kin.points_mm[m.points[0]],
            q: kin.points_mm[m.points[1]],
            frames,
            inverses,
            direct: Vec::new(),
        };
        let (p, q) = (w.p, w.q);
        for (k, wr) in m.wraps.iter().enumerate() {
            let s = w.shape(k);
            let (lp, lq) = (w.local(k, p), w.local(k, q));
            if s.level(lp) < 0.0 && lp.z.abs() < s.half_length_mm()
                || s.level(lq) < 0.0 && lq.z.abs() < s.half_length_mm()
            {
                return Err(PathError {
                    surface: wr.surface,
                    error: WrapError::EndInside,
                });
            }
        }
        w.direct = (0..m.wraps.len())
            .map(|k| closed_form(&w.shape(k), w.local(k, p), w.local(k, q), w.side(k)))
            .collect();
        Ok(w)
    }

    fn local(&self, k: usize, x: DVec3) -> DVec3 {
        self.inverses[k].transform_point3(x)
    }

    fn shape(&self, k: usize) -> Shape {
        self.model.surfaces[self.model.muscles[self.mi].wraps[k].surface].shape
    }

    fn side(&self, k: usize) -> DVec3 {
        self.model.muscles[self.mi].wraps[k].side
    }

    fn surface(&self, k: usize) -> SurfaceId {
        self.model.muscles[self.mi].wraps[k].surface
    }

    fn placed(&self, k: usize) -> Placed {
        Placed {
            shape: self.shape(k),
            world_from_surface: self.frames[k],
        }
    }

    fn side_hints(&self, active: &[usize]) -> Vec<DVec3> {
        active.iter().map(|&k| self.side(k)).collect()
    }

    /// The surfaces the straight line between the two points engages.
    pub(super) fn engaged_by_the_straight_line(&self) -> Vec<usize> {
        let (p, q) = (self.p, self.q);
        (0..self.frames.len())
            .filter(|&k| match &self.direct[k] {
                Some(r) => !matches!(r, Ok(None)),
                None => engaged(
                    &self.shape(k),
                    self.local(k, p),
                    self.local(k, q),
                    self.side(k),
                ),
            })
            .collect()
    }

    /// The arcs over the `active` surfaces, in order: `Ok(None)` if a single
    /// closed-form surface turns out unused.
    pub(super) fn arcs(
        &self,
        active: &[usize],
        cache: &mut PathCache,
    ) -> Result<Option<Vec<Arc>>, WrapError> {
        let (p, q) = (self.p, self.q);
        if let [k] = active[..] {
            let single = match self.direct[k] {
                Some(r) => r,
                None => iterate(
                    &[self.placed(k)],
                    &[k],
                    p,
                    q,
                    self.mi,
                    cache,
                    self.side_hints(active),
                )
                .map(|v| v.into_iter().next()),
            };
            return single.map(|c| c.map(|c| vec![c]));
        }
        let chain: Vec<Placed> = active.iter().map(|&k| self.placed(k)).collect();
        iterate(
            &chain,
            active,
            p,
            q,
            self.mi,
            cache,
            self.side_hints(active),
        )
        .map(Some)
    }

    /// A surface not yet active that a straight leg of the path now engages.
    pub(super) fn newly_engaged(&self, active: &[usize], arcs: &[Arc]) -> Option<usize> {
        let mut corners = vec![self.p];
        for (c, &k) in arcs.iter().zip(active) {
            corners.push(self.frames[k].transform_point3(c.start_local_mm));
            corners.push(self.frames[k].transform_point3(c.end_local_mm));
        }
        corners.push(self.q);
        let legs: Vec<(DVec3, DVec3)> = corners.chunks_exact(2).map(|ab| (ab[0], ab[1])).collect();
        (0..self.frames.len()).find(|k| {
            !active.contains(k)
                && legs.iter().any(|(a, b)| {
                    engaged(
                        &self.shape(*k),
                        self.local(*k, *a),
                        self.local(*k, *b),
                        self.side(*k),
                    )
                })
        })
    }

    /// The arcs as the path's wraps, with their ends in the world.
    pub(super) fn wrapped(&self, active: &[usize], arcs: &[Arc]) -> Vec<Wrapped> {
        arcs.iter()
            .zip(active)
            .map(|(c, &k)| Wrapped {
                surface: self.surface(k),
                arc: *c,
                start_world_mm: self.frames[k].transform_point3(c.start_local_mm),
                end_world_mm: self.frames[k].transform_point3(c.end_local_mm),
            })
            .collect()
    }
}

/// The closed-form path over a sphere or cylinder from `a` to `b` (surface
/// frame) on `side`; `None` for an ellipsoid, which has none.
pub(super) fn closed_form(
    shape: &Shape,
    a: DVec3,
    b: DVec3,
    side: DVec3,
) -> Option<Result<Option<Arc>, WrapError>> {
    match *shape {
        Shape::Sphere { radius_mm } => Some(sphere::wrap(radius_mm, a, b, side)),
        Shape::Cylinder {
            radius_mm,
            half_length_mm,
        } => Some(cylinder::wrap(radius_mm, half_length_mm, a, b, side)),
        Shape::Ellipsoid { .. } => None,
    }
}

/// Whether the straight segment `a`–`b` (surface frame) must wrap: it enters
/// the surface or passes it on the other side than `side`. An ellipsoid
/// answers as the unit sphere it becomes when scaled (the question is
/// affine-invariant).
pub(super) fn engaged(shape: &Shape, a: DVec3, b: DVec3, side: DVec3) -> bool {
    match (*shape, closed_form(shape, a, b, side)) {
        (_, Some(r)) => !matches!(r, Ok(None)),
        (Shape::Ellipsoid { radii_mm }, None) => matches!(
            sphere::wrap(1.0, a / radii_mm, b / radii_mm, side / radii_mm),
            Ok(Some(_))
        ),
        _ => false,
    }
}

/// The iterative solution for the chain of `active` wraps: the shortest
/// path on the muscle's side from the warm start (the cache, if it holds
/// the same chain) and every cold start ([`shortest`]).
pub(super) fn iterate(
    chain: &[Placed],
    active: &[usize],
    p: DVec3,
    q: DVec3,
    mi: MuscleId,
    cache: &mut PathCache,
    sides: Vec<DVec3>,
) -> Result<Vec<Arc>, WrapError> {
    let warm = match &cache.warm[mi] {
        Some((set, g)) if set == active => Some(g.clone()),
        _ => None,
    };
    match shortest(chain, p, q, &sides, warm) {
        Ok(g) => {
            cache.warm[mi] = Some((active.to_vec(), g.clone()));
            Ok(g.iter()
                .zip(chain)
                .map(|(gi, pl)| gi.arc(&pl.shape))
                .collect())
        }
        Err(e) => {
            cache.warm[mi] = None;
            Err(e)
        }
    }
}
