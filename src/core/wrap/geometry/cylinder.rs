//! The shortest path over a finite cylinder, in closed form.
//!
//! Behavior: the cylinder's side unrolls into a plane, so the path is found
//! in the cross-section (a circle problem, as for the sphere, on the side of
//! `side`) and the axial coordinate grows in proportion to the length along
//! the cross-section: straight legs and a helix between the tangent points.
//! If the straight segment passes on `side`'s side outside, or entirely
//! beyond a cap, the path is straight. If the helix would leave the
//! cylinder past a cap, the path goes over the cap's rim instead: the point
//! on the rim circle that makes the two straight legs shortest (an edge
//! contact, flagged [`Arc::on_edge`]).
//!
//! Returns: `Ok(None)` for a straight path, the contact otherwise, and
//! [`WrapError::EndInside`] if an end point is inside the cylinder.
//!
//! # Example
//! ```
//! use glam::DVec3;
//! use neckload::core::wrap::cylinder;
//! let c = cylinder::wrap(10.0, 50.0, DVec3::new(-20.0, 5.0, -10.0), DVec3::new(20.0, 5.0, 10.0), DVec3::Y)
//!     .expect("ends outside")
//!     .expect("the segment passes 5 mm from the axis");
//! assert!((c.start_local_mm.truncate().length() - 10.0).abs() < 1e-12);
//! ```

use glam::DVec3;

use super::sphere::circle;
use super::{clearance, Arc, Shape, WrapError};

/// The shortest path from `p` to `q` outside a cylinder of radius
/// `radius_mm` about the z-axis, from z = −half_length_mm to +half_length_mm.
pub fn wrap(
    radius_mm: f64,
    half_length_mm: f64,
    p: DVec3,
    q: DVec3,
    side: DVec3,
) -> Result<Option<Arc>, WrapError> {
    let (r, h) = (radius_mm, half_length_mm);
    let shape = Shape::Cylinder {
        radius_mm: r,
        half_length_mm: h,
    };
    let inside = |x: DVec3| x.truncate().length() < r && x.z.abs() < h;
    if inside(p) || inside(q) {
        return Err(WrapError::EndInside);
    }
    let (p2, q2) = (p.with_z(0.0), q.with_z(0.0));
    if p2.length() <= r || q2.length() <= r {
        if clearance::segment(&shape, p, q) >= 0.0 {
            return Ok(None);
        }
        // An end above or below a cap: the path crosses that cap's rim.
        let z = if p2.length() <= r { p.z } else { q.z };
        return checked(&shape, over_rim(r, h.copysign(z), p, q), p, q);
    }
    let (a1, arc, e1, e2) = circle(r, p2, q2, DVec3::Z, side.with_z(0.0));
    if arc <= 0.0 {
        return Ok(None);
    }
    if z_beyond_caps(r, h, p, q, p2, q2, arc) && clearance::segment(&shape, p, q) >= 0.0 {
        // Round the side only beyond the caps: the straight line passes
        // above or below the cylinder.
        return Ok(None);
    }
    let l1 = (p2.length_squared() - r * r).sqrt();
    let l2 = (q2.length_squared() - r * r).sqrt();
    let total = l1 + r * arc + l2;
    let dz = q.z - p.z;
    let z1 = p.z + dz * l1 / total;
    let z2 = p.z + dz * (l1 + r * arc) / total;
    if z1.abs() > h || z2.abs() > h {
        let z = if z1.abs() > z2.abs() { z1 } else { z2 };
        return checked(&shape, over_rim(r, h.copysign(z), p, q), p, q);
    }
    let (s1, c1) = a1.sin_cos();
    let start = (e1 * c1 + e2 * s1) * r + DVec3::Z * z1;
    let along = (-e1 * s1 + e2 * c1) * (r * arc) + DVec3::Z * (z2 - z1);
    let length = along.length();
    Ok(Some(Arc::along_geodesic(
        &shape,
        start,
        along / length,
        length,
    )))
}

/// Whether the helix of the infinite cylinder touches it only beyond the caps.
fn z_beyond_caps(r: f64, h: f64, p: DVec3, q: DVec3, p2: DVec3, q2: DVec3, arc: f64) -> bool {
    let l1 = (p2.length_squared() - r * r).sqrt();
    let l2 = (q2.length_squared() - r * r).sqrt();
    let total = l1 + r * arc + l2;
    let z1 = p.z + (q.z - p.z) * l1 / total;
    let z2 = p.z + (q.z - p.z) * (l1 + r * arc) / total;
    (z1 > h && z2 > h) || (z1 < -h && z2 < -h)
}

/// A rim path whose legs stay outside; otherwise the shortest path would
/// also wrap the side, which this closed form does not cover.
fn checked(shape: &Shape, c: Arc, p: DVec3, q: DVec3) -> Result<Option<Arc>, WrapError> {
    const LEG_TOL_MM: f64 = 1e-6;
    if clearance::enters(shape, p, c.start_local_mm, LEG_TOL_MM)
        || clearance::enters(shape, c.end_local_mm, q, LEG_TOL_MM)
    {
        Err(WrapError::RimAndSide)
    } else {
        Ok(Some(c))
    }
}

/// The path over the rim of the cap at z = `zc`: the rim point minimising
/// |p − x| + |x − q| (golden-section search on the rim angle, started from
/// the best of 64 samples).
fn over_rim(r: f64, zc: f64, p: DVec3, q: DVec3) -> Arc {
    let rim = |phi: f64| DVec3::new(r * phi.cos(), r * phi.sin(), zc);
    let f = |phi: f64| (rim(phi) - p).length() + (q - rim(phi)).length();
    let n = 64;
    let step = std::f64::consts::TAU / n as f64;
    let best = (0..n)
        .map(|k| k as f64 * step)
        .min_by(|a, b| f(*a).total_cmp(&f(*b)))
        .unwrap_or(0.0);
    let (mut lo, mut hi) = (best - step, best + step);
    let g = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..80 {
        let m1 = hi - g * (hi - lo);
        let m2 = lo + g * (hi - lo);
        if f(m1) < f(m2) {
            hi = m2;
        } else {
            lo = m1;
        }
    }
    let x = rim((lo + hi) / 2.0);
    let din = (x - p).try_normalize().unwrap_or(DVec3::Z);
    let dout = (q - x).try_normalize().unwrap_or(DVec3::Z);
    Arc {
        start_local_mm: x,
        start_dir: din,
        length_mm: 0.0,
        end_local_mm: x,
        end_dir: dout,
        on_edge: true,
    }
}
