//! A muscle's path in a pose, and the forces it puts on the bodies.
//!
//! Behavior: in [`PathMode::Paper`] the path is the straight line between
//! the muscle's two points. In [`PathMode::Wrapped`] it is the shortest path
//! that does not enter any of the muscle's wrap surfaces and passes each on
//! the muscle's own side ([`crate::core::model::WrapRef::side`]): the
//! surfaces the straight line enters or passes on the other side become
//! active; one active sphere or cylinder is
//! solved in closed form, anything else by [`shooting`] (warm-started from
//! the last pose in a [`PathCache`], cold-started from closed-form guesses
//! if that fails or lands on the other side). Surfaces whose geodesic
//! shrinks to nothing are dropped and surfaces a straight leg enters are
//! added until neither happens.
//!
//! Forces: a muscle of tension T pulls each end towards the next point of
//! its path, and pulls a wrap surface's body with T·(−d_in) where the path
//! meets it and T·d_out where it leaves (d the path's unit direction, from
//! the first point to the second): the resultant of the path's bending.

use glam::{DAffine3, DVec3};

use super::shooting::{self, Geodesic, Placed};
use super::{cylinder, geodesic, sphere, world_from_surface, Contact, PathMode, Shape, WrapError};
use crate::core::kinematics::Kinematics;
use crate::core::model::{BodyId, Model};

/// A geodesic shorter than this (mm) has lifted off.
const LIFT_OFF_MM: f64 = 1e-9;

/// A unit pull of a muscle on one body (multiply by the tension).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pull {
    pub body: BodyId,
    pub point_mm: DVec3,
    pub dir: DVec3,
}

/// One wrap contact of a path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wrapped {
    /// Index into [`Model::surfaces`].
    pub surface: usize,
    /// In the surface's own frame.
    pub contact: Contact,
    /// Where the path meets and leaves the surface, world (mm).
    pub start_mm: DVec3,
    pub end_mm: DVec3,
}

/// A muscle's path in one pose.
#[derive(Debug, Clone, PartialEq)]
pub struct MusclePath {
    pub length_mm: f64,
    /// Contacts in order from the muscle's first point.
    pub contacts: Vec<Wrapped>,
    /// First point, each contact's start and end, second point (world, mm).
    pub corners_mm: Vec<DVec3>,
    /// Unit pulls on bodies, first point first.
    pub pulls: Vec<Pull>,
}

impl MusclePath {
    /// Whether the path touches any surface.
    pub fn is_wrapped(&self) -> bool {
        !self.contacts.is_empty()
    }

    /// Points along the path for drawing, `per_arc` segments per geodesic.
    pub fn polyline(&self, model: &Model, kin: &Kinematics, per_arc: usize) -> Vec<DVec3> {
        let mut out = Vec::with_capacity(2 + self.contacts.len() * (per_arc + 1));
        out.push(self.corners_mm[0]);
        for w in &self.contacts {
            let s = &model.surfaces[w.surface];
            let m = world_from_surface(&kin.world_from_body[s.body], s);
            let c = &w.contact;
            let n = if c.length_mm > 0.0 { per_arc } else { 1 };
            out.extend(
                geodesic::trace(&s.shape, c.start, c.start_dir, c.length_mm, n)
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
    warm: Vec<Option<(Vec<usize>, Vec<Geodesic>)>>,
}

/// Why a muscle has no path, with the surface concerned.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PathError {
    pub surface: usize,
    pub error: WrapError,
}

/// Muscle `mi`'s path in the pose `kin`.
pub fn muscle_path(
    model: &Model,
    kin: &Kinematics,
    mi: usize,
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
    let frames: Vec<DAffine3> = m
        .wraps
        .iter()
        .map(|w| {
            let s = &model.surfaces[w.surface];
            world_from_surface(&kin.world_from_body[s.body], s)
        })
        .collect();
    let inverses: Vec<DAffine3> = frames.iter().map(|f| f.inverse()).collect();
    let local = |k: usize, x: DVec3| inverses[k].transform_point3(x);
    // Ends inside a surface: no path exists.
    for (k, w) in m.wraps.iter().enumerate() {
        let s = &model.surfaces[w.surface].shape;
        if s.level(local(k, p)) < 0.0 && local(k, p).z.abs() < s.half_length_mm()
            || s.level(local(k, q)) < 0.0 && local(k, q).z.abs() < s.half_length_mm()
        {
            return Err(PathError {
                surface: w.surface,
                error: WrapError::EndInside,
            });
        }
    }
    let shape = |k: usize| model.surfaces[m.wraps[k].surface].shape;
    let side = |k: usize| m.wraps[k].side;
    // The closed form of each sphere and cylinder between the two points:
    // it says whether the surface is used and, if it is the only one, is
    // the path.
    let direct: Vec<Option<Result<Option<Contact>, WrapError>>> = (0..m.wraps.len())
        .map(|k| closed_form(&shape(k), local(k, p), local(k, q), side(k)))
        .collect();
    let mut active: Vec<usize> = (0..m.wraps.len())
        .filter(|&k| match &direct[k] {
            Some(r) => !matches!(r, Ok(None)),
            None => engaged(&shape(k), local(k, p), local(k, q), side(k)),
        })
        .collect();
    let mut last_err = WrapError::NoConvergence;
    for _round in 0..2 * m.wraps.len() + 2 {
        if active.is_empty() {
            cache.warm[mi] = None;
            return Ok(assemble(model, body_p, body_q, p, q, Vec::new()));
        }
        let contacts: Vec<Contact> = if let [k] = active[..] {
            let single = match direct[k] {
                Some(r) => r,
                None => {
                    let chain = [placed(model, m.wraps[k].surface, frames[k])];
                    iterate(
                        &chain,
                        &[k],
                        p,
                        q,
                        mi,
                        cache,
                        side_hints(model, mi, &active),
                    )
                    .map(|v| v.into_iter().next())
                }
            };
            match single {
                Ok(Some(c)) => vec![c],
                Ok(None) => {
                    active.clear();
                    continue;
                }
                Err(e) => {
                    last_err = e;
                    break;
                }
            }
        } else {
            let chain: Vec<Placed> = active
                .iter()
                .map(|&k| placed(model, m.wraps[k].surface, frames[k]))
                .collect();
            match iterate(
                &chain,
                &active,
                p,
                q,
                mi,
                cache,
                side_hints(model, mi, &active),
            ) {
                Ok(v) => v,
                Err(e) => {
                    last_err = e;
                    break;
                }
            }
        };
        // Drop lifted-off geodesics.
        if let Some(pos) = contacts
            .iter()
            .position(|c| !c.on_edge && c.length_mm < LIFT_OFF_MM)
        {
            active.remove(pos);
            continue;
        }
        // Corners in world coordinates, then legs against the other surfaces.
        let mut corners = vec![p];
        for (c, &k) in contacts.iter().zip(&active) {
            corners.push(frames[k].transform_point3(c.start));
            corners.push(frames[k].transform_point3(c.end));
        }
        corners.push(q);
        let legs: Vec<(DVec3, DVec3)> = corners.chunks_exact(2).map(|ab| (ab[0], ab[1])).collect();
        let new = (0..m.wraps.len()).find(|k| {
            !active.contains(k)
                && legs
                    .iter()
                    .any(|(a, b)| engaged(&shape(*k), local(*k, *a), local(*k, *b), side(*k)))
        });
        if let Some(k) = new {
            let pos = active.iter().position(|&a| a > k).unwrap_or(active.len());
            active.insert(pos, k);
            continue;
        }
        let wrapped = contacts
            .iter()
            .zip(&active)
            .map(|(c, &k)| Wrapped {
                surface: m.wraps[k].surface,
                contact: *c,
                start_mm: frames[k].transform_point3(c.start),
                end_mm: frames[k].transform_point3(c.end),
            })
            .collect();
        return Ok(assemble(model, body_p, body_q, p, q, wrapped));
    }
    Err(PathError {
        surface: active
            .first()
            .map_or(m.wraps[0].surface, |&k| m.wraps[k].surface),
        error: last_err,
    })
}

/// The closed-form path over a sphere or cylinder from `a` to `b` (surface
/// frame) on `side`; `None` for an ellipsoid, which has none.
fn closed_form(
    shape: &Shape,
    a: DVec3,
    b: DVec3,
    side: DVec3,
) -> Option<Result<Option<Contact>, WrapError>> {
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
fn engaged(shape: &Shape, a: DVec3, b: DVec3, side: DVec3) -> bool {
    match (*shape, closed_form(shape, a, b, side)) {
        (_, Some(r)) => !matches!(r, Ok(None)),
        (Shape::Ellipsoid { radii_mm }, None) => matches!(
            sphere::wrap(1.0, a / radii_mm, b / radii_mm, side / radii_mm),
            Ok(Some(_))
        ),
        _ => false,
    }
}

fn placed(model: &Model, surface: usize, frame: DAffine3) -> Placed {
    Placed {
        shape: model.surfaces[surface].shape,
        world_from_surface: frame,
    }
}

fn side_hints(model: &Model, mi: usize, active: &[usize]) -> Vec<DVec3> {
    active
        .iter()
        .map(|&k| model.muscles[mi].wraps[k].side)
        .collect()
}

/// The iterative solution for the chain of `active` wraps: warm from the
/// cache if it holds the same chain, else (or if that fails or ends on the
/// other side) cold from closed-form guesses.
fn iterate(
    chain: &[Placed],
    active: &[usize],
    p: DVec3,
    q: DVec3,
    mi: usize,
    cache: &mut PathCache,
    sides: Vec<DVec3>,
) -> Result<Vec<Contact>, WrapError> {
    let cold = cold_start(chain, p, q, &sides);
    let warm = match &cache.warm[mi] {
        Some((set, g)) if set == active => Some(g.clone()),
        _ => None,
    };
    let mut result = Err(WrapError::NoConvergence);
    if let Some(w) = warm {
        if let Ok(g) = shooting::solve(chain, p, q, &w) {
            if same_side(chain, &g, &cold) {
                result = Ok(g);
            }
        }
    }
    if result.is_err() {
        result = shooting::solve(chain, p, q, &cold);
    }
    match result {
        Ok(g) => {
            cache.warm[mi] = Some((active.to_vec(), g.clone()));
            Ok(g.iter()
                .zip(chain)
                .map(|(gi, pl)| gi.contact(&pl.shape))
                .collect())
        }
        Err(e) => {
            cache.warm[mi] = None;
            Err(e)
        }
    }
}

/// Whether each geodesic of `g` lies on the same side of its surface as the
/// cold-start guess (its mid-point normals point the same way).
fn same_side(chain: &[Placed], g: &[Geodesic], cold: &[Geodesic]) -> bool {
    chain.iter().zip(g.iter().zip(cold)).all(|(pl, (a, b))| {
        let mid = |x: &Geodesic| {
            let (y, _) = geodesic::walk(&pl.shape, x.start, x.dir, x.length_mm / 2.0);
            pl.shape.normal(y)
        };
        mid(a).dot(mid(b)) > 0.0
    })
}

/// Closed-form guesses for each geodesic of a chain: surface i alone between
/// the previous surface's centre (or `p`) and the next one's (or `q`). An
/// ellipsoid is guessed as the sphere it becomes when scaled to unit radii.
pub fn cold_start(chain: &[Placed], p: DVec3, q: DVec3, sides: &[DVec3]) -> Vec<Geodesic> {
    let n = chain.len();
    (0..n)
        .map(|i| {
            let pl = &chain[i];
            let inv = pl.world_from_surface.inverse();
            let a = if i == 0 {
                p
            } else {
                chain[i - 1].world_from_surface.translation
            };
            let b = if i + 1 == n {
                q
            } else {
                chain[i + 1].world_from_surface.translation
            };
            let (a, b) = (inv.transform_point3(a), inv.transform_point3(b));
            let side = sides.get(i).copied().unwrap_or(DVec3::X);
            guess(&pl.shape, a, b, side)
        })
        .collect()
}

fn guess(shape: &Shape, a: DVec3, b: DVec3, side: DVec3) -> Geodesic {
    let closed = match *shape {
        Shape::Sphere { radius_mm } => sphere::wrap(radius_mm, a, b, side).ok().flatten(),
        Shape::Cylinder { radius_mm, .. } => cylinder::wrap(radius_mm, f64::INFINITY, a, b, side)
            .ok()
            .flatten(),
        Shape::Ellipsoid { radii_mm } => {
            sphere::wrap(1.0, a / radii_mm, b / radii_mm, side / radii_mm)
                .ok()
                .flatten()
                .map(|c| {
                    let pts = geodesic::trace(
                        &Shape::Sphere { radius_mm: 1.0 },
                        c.start,
                        c.start_dir,
                        c.length_mm,
                        8,
                    );
                    let len: f64 = pts
                        .windows(2)
                        .map(|w| ((w[1] - w[0]) * radii_mm).length())
                        .sum();
                    let start = c.start * radii_mm;
                    let nrm = shape.normal(start);
                    let t = c.start_dir * radii_mm;
                    let dir = (t - nrm * t.dot(nrm)).try_normalize().unwrap_or(DVec3::X);
                    Contact::along_geodesic(shape, start, dir, len)
                })
        }
    };
    if let Some(c) = closed {
        return Geodesic::from_contact(&c);
    }
    // The straight line misses: start where it comes closest, along it.
    let q = shape.quadric();
    let d = b - a;
    let t = (-a.dot(q * d) / d.dot(q * d).max(1e-300)).clamp(0.0, 1.0);
    let x = a + d * t;
    let lx = x.dot(q * x).sqrt();
    let start = if lx > 0.0 { x / lx } else { side };
    let nrm = shape.normal(start);
    let dir = (d - nrm * d.dot(nrm))
        .try_normalize()
        .unwrap_or(nrm.any_orthonormal_vector());
    Geodesic {
        start,
        dir,
        length_mm: 0.5,
    }
}

/// The path through `corners` (p, contact starts and ends, q) and its pulls.
fn assemble(
    model: &Model,
    body_p: BodyId,
    body_q: BodyId,
    p: DVec3,
    q: DVec3,
    contacts: Vec<Wrapped>,
) -> MusclePath {
    let mut corners = Vec::with_capacity(2 + 2 * contacts.len());
    corners.push(p);
    for w in &contacts {
        corners.push(w.start_mm);
        corners.push(w.end_mm);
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
    for (i, w) in contacts.iter().enumerate() {
        let body = model.surfaces[w.surface].body;
        let prev = corners[2 * i];
        let next = corners[2 * i + 3];
        pulls.push(Pull {
            body,
            point_mm: w.start_mm,
            dir: -unit(prev, w.start_mm),
        });
        pulls.push(Pull {
            body,
            point_mm: w.end_mm,
            dir: unit(w.end_mm, next),
        });
        length += (w.start_mm - prev).length() + w.contact.length_mm;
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
        contacts,
        corners_mm: corners,
        pulls,
    }
}
