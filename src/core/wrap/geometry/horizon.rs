//! Starts for the shooting on one ellipsoid, from every way round it: a
//! scan of the paths that leave the first point's horizon.
//!
//! Behavior: the horizon of a point p outside a quadric is where the
//! tangent planes hold p; on an ellipsoid it is the circle cut by the polar
//! plane xᵀ·A·p = 1 (in the space scaled to the unit sphere: centre
//! p′/|p′|², radius √(1 − 1/|p′|²), perpendicular to p′). A wrapped path
//! leaves p along a tangent leg, so it meets the surface on that circle and
//! goes on along the geodesic in the leg's direction. For each of
//! [`SAMPLES`] points of the circle the geodesic is walked until the second
//! point q comes into view (it crosses q's polar plane); there the path
//! leaves for q. Each such path is a valid path outside the surface (its
//! legs are tangent), with a kink where it leaves unless it is a solution,
//! so its length is a function on the circle whose local minima are near
//! the stationary paths. Those minima, shortest first, are the starts.
//!
//! Returns: at most [`KEPT`] starts (point, direction, length), or none
//! if p is not outside. Given a path already found ([`Known`]), only the
//! ways round that may be shorter (walked no further than that), and not
//! the one it starts on: the scan then costs a few short walks.
//!
//! Newton's method from the sphere's great circle alone (the cold start)
//! settles on a longer geodesic in about one random case in a hundred
//! (tests/wrap_oracle.rs): on an elongated ellipsoid the shortest way round
//! may pass far from the scaled great circle.

use std::f64::consts::TAU;

use glam::DVec3;

use super::shooting::Geodesic;
use super::{geodesic, Shape};

/// Points of the horizon circle scanned.
pub const SAMPLES: usize = 36;
/// How many local minima are kept as starts.
pub const KEPT: usize = 3;
/// Scan step, as a fraction of the smallest semi-axis (coarser than the
/// shooting's: the scan only ranks the ways round).
const STEP_REL: f64 = 0.03;
/// Without a known path: a way round longer than this many times the
/// shortest seen so far is not walked to its end.
const CUTOFF: f64 = 1.5;
/// With a known path of length L: a way round is walked only while it is
/// shorter than L + this, and kept only if its sampled length is (the
/// samples are 10° apart on the circle, so a sample may lie above its own
/// minimum; 1 mm covers that on the model's surfaces and on the random
/// ellipsoids of tests/wrap_oracle.rs).
pub const MARGIN_MM: f64 = 1.0;

/// A path already found: its length and where it meets the surface.
#[derive(Debug, Clone, Copy)]
pub struct Known {
    pub length_mm: f64,
    pub start: DVec3,
}

/// The starts for the path from `p` to `q` over the ellipsoid with
/// semi-axes `radii_mm` (both points in its frame). With `known`, only the
/// ways round that may be shorter than it, and of those not already
/// shorter none that starts next to it.
pub fn starts(radii_mm: DVec3, p: DVec3, q: DVec3, known: Option<Known>) -> Vec<Geodesic> {
    let shape = Shape::Ellipsoid { radii_mm };
    let u = p / radii_mm;
    let u2 = u.length_squared();
    if u2 <= 1.0 || shape.level(q) <= 0.0 {
        return Vec::new();
    }
    let axis = u / u2.sqrt();
    let e1 = axis.any_orthonormal_vector();
    let e2 = axis.cross(e1);
    let (centre, rho) = (u / u2, (1.0 - 1.0 / u2).sqrt());
    let at = |th: f64| radii_mm * (centre + (e1 * th.cos() + e2 * th.sin()) * rho);
    let aq = shape.quadric() * q;
    let sees_q = |y: DVec3| y.dot(aq) - 1.0;
    let step = STEP_REL * radii_mm.min_element();
    let mut best = known.map_or(f64::INFINITY, |k| k.length_mm);
    let limit = |best: f64| match known {
        Some(_) => best + MARGIN_MM,
        None => CUTOFF * best,
    };
    let ways: Vec<Option<(f64, Geodesic)>> = (0..SAMPLES)
        .map(|k| {
            let y0 = at(TAU * k as f64 / SAMPLES as f64);
            let dir = (y0 - p).try_normalize()?;
            let leg = (y0 - p).length();
            // Any way on from y is at least |q − y| long.
            let (bound, longest) = (limit(best), shape.longest_arc_mm());
            let give_up =
                |y: DVec3, len: f64| len > longest || leg + len + (q - y).length() > bound;
            let (len, y) = geodesic::walk_until(&shape, y0, dir, step, sees_q, give_up)?;
            let total = leg + len + (q - y).length();
            if known.is_none() {
                best = best.min(total);
            }
            let g = Geodesic {
                start: y0,
                dir,
                length_mm: len,
            };
            Some((total, g))
        })
        .collect();
    // The sample nearest the known path's start is its own way round unless
    // it is already shorter (then it is another way from nearby).
    let own = known.map(|k| {
        let v = k.start / radii_mm - centre;
        let th = v.dot(e2).atan2(v.dot(e1)).rem_euclid(TAU);
        ((th / TAU * SAMPLES as f64).round() as usize) % SAMPLES
    });
    let length = |k: usize| ways[k % SAMPLES].as_ref().map_or(f64::INFINITY, |w| w.0);
    let near_own = |k: usize| {
        own.is_some_and(|o| (k + SAMPLES - o) % SAMPLES <= 1 || (o + SAMPLES - k) % SAMPLES <= 1)
    };
    let mut minima: Vec<(f64, Geodesic)> = (0..SAMPLES)
        .filter_map(|k| {
            let l = length(k);
            let is_min = l.is_finite()
                && l <= length(k + SAMPLES - 1)
                && l <= length(k + 1)
                && l <= limit(best)
                && (l < best || !near_own(k));
            is_min.then_some(ways[k]).flatten()
        })
        .filter(|(_, g)| g.length_mm > 0.0)
        .collect();
    minima.sort_by(|a, b| a.0.total_cmp(&b.0));
    minima.into_iter().take(KEPT).map(|(_, g)| g).collect()
}
