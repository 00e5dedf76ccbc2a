//! Walking along a geodesic of a wrap surface.
//!
//! Behavior: from a point on the surface along a unit tangent, for a given
//! arc length. On a sphere the geodesic is a great circle and on a cylinder a
//! helix (both exact); on an ellipsoid the geodesic equation
//! x'' = −(x'ᵀ·A·x' / |A·x|²)·A·x (the acceleration is normal to the
//! surface) is integrated with fourth-order Runge–Kutta and the result put
//! back on the surface.
//!
//! Returns: the end point and the unit tangent there.
//!
//! # Example
//! ```
//! use glam::DVec3;
//! use neckload::core::wrap::{geodesic, Shape};
//! let s = Shape::Sphere { radius_mm: 10.0 };
//! // A quarter of a great circle.
//! let (end, dir) = geodesic::walk(&s, DVec3::new(10.0, 0.0, 0.0), DVec3::Y, 10.0 * std::f64::consts::FRAC_PI_2);
//! assert!((end - DVec3::new(0.0, 10.0, 0.0)).length() < 1e-12);
//! assert!((dir + DVec3::X).length() < 1e-12);
//! ```

use glam::DVec3;

use super::Shape;

/// Largest RK4 step on an ellipsoid, as a fraction of its smallest semi-axis.
const RK4_STEP_REL: f64 = 0.01;

/// The end point and unit tangent after walking `length_mm` (may be
/// negative: backwards) from `x` along the unit tangent `t`.
pub fn walk(shape: &Shape, x: DVec3, t: DVec3, length_mm: f64) -> (DVec3, DVec3) {
    match *shape {
        Shape::Sphere { radius_mm: r } => {
            let phi = length_mm / r;
            let (s, c) = phi.sin_cos();
            (x * c + t * (r * s), -x * (s / r) + t * c)
        }
        Shape::Cylinder { radius_mm: r, .. } => {
            let e_r = DVec3::new(x.x, x.y, 0.0) / r;
            let e_th = DVec3::Z.cross(e_r);
            let a = t.dot(e_th);
            let b = t.z;
            let th = a * length_mm / r;
            let (s, c) = th.sin_cos();
            let end = (e_r * c + e_th * s) * r + DVec3::Z * (x.z + b * length_mm);
            let dir = (-e_r * s + e_th * c) * a + DVec3::Z * b;
            (end, dir)
        }
        Shape::Ellipsoid { radii_mm } => {
            let h_max = RK4_STEP_REL * radii_mm.min_element();
            let n = ((length_mm.abs() / h_max).ceil() as usize).clamp(4, 100_000);
            let h = length_mm / n as f64;
            let (mut x, mut v) = (x, t);
            for _ in 0..n {
                (x, v) = rk4_step(shape, x, v, h);
            }
            let x = shape.project_along(x, shape.normal(x));
            let n = shape.normal(x);
            let v = (v - n * v.dot(n)).try_normalize().unwrap_or(t);
            (x, v)
        }
    }
}

/// One fourth-order Runge–Kutta step of length `h` of the geodesic
/// equation on a quadric (not put back on the surface).
fn rk4_step(shape: &Shape, x: DVec3, v: DVec3, h: f64) -> (DVec3, DVec3) {
    let a = shape.quadric();
    let acc = |x: DVec3, v: DVec3| {
        let ax = a * x;
        -ax * (v.dot(a * v) / ax.length_squared())
    };
    let k1x = v;
    let k1v = acc(x, v);
    let k2x = v + k1v * (h / 2.0);
    let k2v = acc(x + k1x * (h / 2.0), k2x);
    let k3x = v + k2v * (h / 2.0);
    let k3v = acc(x + k2x * (h / 2.0), k3x);
    let k4x = v + k3v * h;
    let k4v = acc(x + k3x * h, k4x);
    (
        x + (k1x + k2x * 2.0 + k3x * 2.0 + k4x) * (h / 6.0),
        v + (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (h / 6.0),
    )
}

/// Walks the geodesic from `x` along the unit tangent `t` in steps of
/// `step_mm` until `stop` (a function of the point) turns from negative to
/// zero or positive, giving up once `give_up(point, length so far)`.
///
/// Returns: the length at the crossing (linear between the two steps) and
/// the point reached there, or `None` if it gave up first.
pub fn walk_until(
    shape: &Shape,
    x: DVec3,
    t: DVec3,
    step_mm: f64,
    stop: impl Fn(DVec3) -> f64,
    give_up: impl Fn(DVec3, f64) -> bool,
) -> Option<(f64, DVec3)> {
    let (mut x, mut v, mut len) = (x, t, 0.0);
    let mut f = stop(x);
    if f >= 0.0 {
        return Some((0.0, x));
    }
    while !give_up(x, len) {
        let (x2, v2) = match shape {
            Shape::Ellipsoid { .. } => rk4_step(shape, x, v, step_mm),
            _ => walk(shape, x, v, step_mm),
        };
        let f2 = stop(x2);
        if f2 >= 0.0 {
            let s = f / (f - f2);
            return Some((len + step_mm * s, x + (x2 - x) * s));
        }
        (x, v, f, len) = (x2, v2, f2, len + step_mm);
    }
    None
}

/// `n + 1` points along the geodesic, both ends included (for drawing).
pub fn trace(shape: &Shape, x: DVec3, t: DVec3, length_mm: f64, n: usize) -> Vec<DVec3> {
    let n = n.max(1);
    match shape {
        Shape::Ellipsoid { .. } => {
            // Walk piecewise so that the integration is done once.
            let mut out = Vec::with_capacity(n + 1);
            let (mut p, mut d) = (x, t);
            out.push(p);
            for _ in 0..n {
                (p, d) = walk(shape, p, d, length_mm / n as f64);
                out.push(p);
            }
            out
        }
        _ => (0..=n)
            .map(|k| walk(shape, x, t, length_mm * k as f64 / n as f64).0)
            .collect(),
    }
}
