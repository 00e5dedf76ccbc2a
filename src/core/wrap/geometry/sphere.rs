//! The shortest path over a sphere, in closed form.
//!
//! Behavior: the path lies in the plane through the two end points and the
//! centre and passes the sphere on the side of `side` (a direction from the
//! centre: the muscle's side, docs/model.md §Wrap surfaces). If the straight
//! segment passes on that side outside the sphere, the path is straight;
//! otherwise it runs from `p` to the tangent point, along the great circle,
//! and from the second tangent point to `q`. Keeping the side fixed is what
//! removes the jump of an unconstrained shortest path, which flips to the
//! other side when the straight line crosses the centre. When `p`, `q` and
//! the centre are collinear the plane is the one that holds `side`.
//!
//! Returns: `Ok(None)` for a straight path, the contact otherwise, and
//! [`WrapError::EndInside`] if an end point is inside the sphere.
//!
//! # Example
//! ```
//! use glam::DVec3;
//! use neckload::core::wrap::sphere;
//! let c = sphere::wrap(10.0, DVec3::new(-20.0, 5.0, 0.0), DVec3::new(20.0, 5.0, 0.0), DVec3::Y)
//!     .expect("ends outside")
//!     .expect("the segment passes 5 mm from the centre");
//! assert!((c.start_local_mm.length() - 10.0).abs() < 1e-12);
//! ```

use glam::DVec3;

use super::{Arc, Shape, WrapError};

/// A tangent path round a circle of radius `r` in the plane with unit normal
/// `nrm` through the origin, from `p` to `q` (both in that plane), on the
/// side of `side`: of the two ways round, the one whose arc from `p` to `q`
/// does not pass the direction −side (if `side` has no part in the plane,
/// the shorter way).
///
/// Returns: the first tangent point's angle from `p`'s direction, the wrapped
/// angle (≤ 0: the straight line already passes on `side`'s side) and the
/// in-plane basis (e1 towards p, e2 the way round).
pub(crate) fn circle(
    r: f64,
    p: DVec3,
    q: DVec3,
    nrm: DVec3,
    side: DVec3,
) -> (f64, f64, DVec3, DVec3) {
    use std::f64::consts::TAU;
    let dp = p.length();
    let dq = q.length();
    let e1 = p / dp;
    let mut e2 = nrm.cross(e1);
    let angle = |v: DVec3, e2: DVec3| v.dot(e2).atan2(v.dot(e1)).rem_euclid(TAU);
    let mut theta_q = angle(q, e2);
    let s_in = side - nrm * side.dot(nrm);
    if s_in.length() > 1e-9 * side.length().max(1e-300) {
        if angle(-s_in, e2) < theta_q {
            e2 = -e2;
            theta_q = TAU - theta_q;
        }
    } else if theta_q > std::f64::consts::PI {
        e2 = -e2;
        theta_q = TAU - theta_q;
    }
    let a1 = (r / dp).clamp(-1.0, 1.0).acos();
    let a2 = (r / dq).clamp(-1.0, 1.0).acos();
    (a1, theta_q - a1 - a2, e1, e2)
}

/// A unit vector perpendicular to `v`, towards `side` where possible.
pub(crate) fn perpendicular_towards(v: DVec3, side: DVec3) -> DVec3 {
    let s = side - v * side.dot(v) / v.length_squared();
    s.try_normalize()
        .unwrap_or_else(|| v.any_orthonormal_vector())
}

/// The shortest path from `p` to `q` outside a sphere of radius `radius_mm`
/// at the origin (see the module documentation).
pub fn wrap(radius_mm: f64, p: DVec3, q: DVec3, side: DVec3) -> Result<Option<Arc>, WrapError> {
    let r = radius_mm;
    let (dp, dq) = (p.length(), q.length());
    if dp <= r || dq <= r {
        return Err(WrapError::EndInside);
    }
    let cross = p.cross(q);
    let nrm = if cross.length() > 1e-12 * dp * dq {
        cross / cross.length()
    } else {
        // Collinear with the centre: bend towards `side`.
        p.cross(perpendicular_towards(q - p, side))
            .try_normalize()
            .unwrap_or(DVec3::Z)
    };
    let (a1, arc, e1, e2) = circle(r, p, q, nrm, side);
    if arc <= 0.0 {
        return Ok(None);
    }
    let (s1, c1) = a1.sin_cos();
    let start = (e1 * c1 + e2 * s1) * r;
    let start_dir = -e1 * s1 + e2 * c1;
    Ok(Some(Arc::along_geodesic(
        &Shape::Sphere { radius_mm: r },
        start,
        start_dir,
        r * arc,
    )))
}
