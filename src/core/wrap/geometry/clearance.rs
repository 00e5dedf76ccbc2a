//! How far a straight segment stays outside a wrap surface.
//!
//! Behavior: the smallest signed distance from the segment's points to the
//! surface (negative: the segment enters it). Exact for a sphere and a
//! cylinder (caps included); for an ellipsoid the sign is exact and the size
//! is the first-order distance F/|∇F| at the deepest point of the quadric.
//!
//! # Example
//! ```
//! use glam::DVec3;
//! use neckload::core::wrap::{clearance, Shape};
//! let s = Shape::Sphere { radius_mm: 10.0 };
//! let d = clearance::segment(&s, DVec3::new(-20.0, 12.0, 0.0), DVec3::new(20.0, 12.0, 0.0));
//! assert!((d - 2.0).abs() < 1e-12);
//! ```

use glam::DVec3;

use super::Shape;

/// The parameter in [0, 1] where the quadric F(a + t·(b − a)) is smallest.
fn deepest(shape: &Shape, a: DVec3, b: DVec3) -> f64 {
    let q = shape.quadric();
    let d = b - a;
    let dad = d.dot(q * d);
    if dad <= 0.0 {
        return 0.0;
    }
    (-a.dot(q * d) / dad).clamp(0.0, 1.0)
}

/// Signed distance from a point to a capped cylinder (exact).
fn cylinder_sdf(r: f64, h: f64, x: DVec3) -> f64 {
    let dr = x.truncate().length() - r;
    let dz = x.z.abs() - h;
    let outside = DVec3::new(dr.max(0.0), dz.max(0.0), 0.0).length();
    outside + dr.max(dz).min(0.0)
}

/// The smallest signed distance (mm) from the segment `a`–`b` to the
/// surface; negative where it enters.
pub fn segment(shape: &Shape, a: DVec3, b: DVec3) -> f64 {
    match *shape {
        Shape::Sphere { radius_mm: r } => {
            let t = deepest(shape, a, b);
            (a + (b - a) * t).length() - r
        }
        Shape::Cylinder {
            radius_mm: r,
            half_length_mm: h,
        } => {
            // The signed distance of a convex set is convex along a line:
            // golden-section search finds its minimum.
            let f = |t: f64| cylinder_sdf(r, h, a + (b - a) * t);
            let (mut lo, mut hi) = (0.0f64, 1.0f64);
            let g = (5f64.sqrt() - 1.0) / 2.0;
            let (mut m1, mut m2) = (hi - g * (hi - lo), lo + g * (hi - lo));
            let (mut f1, mut f2) = (f(m1), f(m2));
            for _ in 0..70 {
                if f1 < f2 {
                    hi = m2;
                    (m2, f2) = (m1, f1);
                    m1 = hi - g * (hi - lo);
                    f1 = f(m1);
                } else {
                    lo = m1;
                    (m1, f1) = (m2, f2);
                    m2 = lo + g * (hi - lo);
                    f2 = f(m2);
                }
            }
            f1.min(f2).min(f(0.0)).min(f(1.0))
        }
        Shape::Ellipsoid { .. } => {
            let t = deepest(shape, a, b);
            let x = a + (b - a) * t;
            let grad = (shape.quadric() * x * 2.0).length();
            if grad > 0.0 {
                shape.level(x) / grad
            } else {
                -1.0
            }
        }
    }
}

/// Whether the segment enters the surface by more than `tol_mm`.
pub fn enters(shape: &Shape, a: DVec3, b: DVec3, tol_mm: f64) -> bool {
    segment(shape, a, b) < -tol_mm
}
