//! The starts for geodesic shooting (closed-form guesses for each surface of
//! a chain, and for one ellipsoid every way round it) and the shortest path
//! from them.

use glam::DVec3;

use super::geometry::horizon;
use super::geometry::shooting::{self, Geodesic, Placed};
use super::{cylinder, geodesic, sphere, Arc, Shape, WrapError};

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

/// The shortest path over the chain on the side of `sides` that Newton's
/// method reaches (docs/model.md §Wrap surfaces, methods): from `warm` (the
/// last pose's solution) and the cold start, and then, for a single
/// ellipsoid, from the ways round it that a scan of the first point's
/// horizon finds shorter ([`horizon::starts`]). On an ellipsoid the scaled
/// sphere's great circle is only a guess, and Newton's method from it may
/// settle on a longer geodesic than the shortest.
pub fn shortest(
    chain: &[Placed],
    p: DVec3,
    q: DVec3,
    sides: &[DVec3],
    warm: Option<Vec<Geodesic>>,
) -> Result<Vec<Geodesic>, WrapError> {
    let cold = cold_start(chain, p, q, sides);
    let mut candidates: Vec<Vec<Geodesic>> = warm.into_iter().collect();
    candidates.push(cold.clone());
    let found = shooting::shortest(chain, p, q, &candidates, &cold);
    let [pl] = chain else {
        return found;
    };
    let Shape::Ellipsoid { radii_mm } = pl.shape else {
        return found;
    };
    let inv = pl.world_from_surface.inverse();
    let (a, b) = (inv.transform_point3(p), inv.transform_point3(q));
    let known = found.as_ref().ok().map(|g| horizon::Known {
        length_mm: shooting::path_length(chain, p, q, g),
        start: g[0].start,
    });
    let more = horizon::starts(radii_mm, a, b, known);
    if more.is_empty() {
        return found;
    }
    let mut candidates: Vec<Vec<Geodesic>> = found.into_iter().collect();
    candidates.extend(more.into_iter().map(|g| vec![g]));
    shooting::shortest(chain, p, q, &candidates, &cold)
}

/// An ellipsoid guess from an arc on the unit sphere of the scaled space:
/// its points mapped back, the length of the mapped polyline, the
/// direction mapped and made tangent.
fn from_scaled(shape: &Shape, radii_mm: DVec3, c: &Arc) -> Arc {
    let unit = Shape::Sphere { radius_mm: 1.0 };
    let pts = geodesic::trace(&unit, c.start_local_mm, c.start_dir, c.length_mm, 8);
    let len: f64 = pts
        .windows(2)
        .map(|w| ((w[1] - w[0]) * radii_mm).length())
        .sum();
    let start = c.start_local_mm * radii_mm;
    let nrm = shape.normal(start);
    let t = c.start_dir * radii_mm;
    let dir = (t - nrm * t.dot(nrm)).try_normalize().unwrap_or(DVec3::X);
    Arc::along_geodesic(shape, start, dir, len)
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
                .map(|c| from_scaled(shape, radii_mm, &c))
        }
    };
    if let Some(c) = closed {
        return Geodesic::from_arc(&c);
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
