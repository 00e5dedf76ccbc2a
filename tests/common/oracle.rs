//! An independent minimiser of a wrapped path's length (issue 12 §6): the
//! path over one surface is a polyline of N + 1 points on the surface
//! between two straight legs, and its length is minimised directly, by
//! Newton's method on the points, without geodesics or tangency conditions.
//!
//! The objective is |p − y₀| + √(N·Σ|yᵢ₊₁ − yᵢ|²) + |y_N − q|. By
//! Cauchy–Schwarz the middle term is at least the polyline's length, with
//! equality when the points are equally spaced, so its minimum is the
//! shortest equally spaced polyline (the plain sum of lengths would let the
//! points bunch up and cut through the surface). Its chords lie inside the
//! surface, so it is shorter than the smooth path by O(h²); two resolutions
//! and Richardson's extrapolation remove that.
//!
//! Each point moves in its tangent plane and is scaled back onto the
//! surface (radially for a sphere or ellipsoid, in the cross-section for a
//! cylinder). The Hessian in those coordinates is exact: block tridiagonal
//! (2 × 2 blocks), plus the retraction's curvature on the diagonal, plus one
//! rank-one term from the square root (Sherman–Morrison). Steps are damped
//! (Levenberg) until they descend, then a halving line search.
#![allow(dead_code)]

use glam::DVec3;
use neckload::core::wrap::Shape;

#[path = "band.rs"]
mod band;

use band::{tridiagonal, M2};

/// A converged polyline: its length and its points on the surface.
#[derive(Debug, Clone)]
pub struct Minimum {
    /// Richardson-extrapolated length of the whole path (legs included), mm.
    pub length_mm: f64,
    /// The finer polyline's points (surface frame).
    pub points: Vec<DVec3>,
    /// Largest tangential gradient at the end (dimensionless).
    pub gradient: f64,
}

/// The part of `x` that the retraction scales.
fn radial(shape: &Shape, x: DVec3) -> DVec3 {
    match shape {
        Shape::Cylinder { .. } => DVec3::new(x.x, x.y, 0.0),
        _ => x,
    }
}

/// `x` put back on the surface.
fn retract(shape: &Shape, x: DVec3) -> DVec3 {
    let r = radial(shape, x);
    let s = 1.0 / r.dot(shape.quadric() * r).sqrt();
    match shape {
        Shape::Cylinder { .. } => DVec3::new(x.x * s, x.y * s, x.z),
        _ => x * s,
    }
}

/// The objective (see the module documentation).
pub fn objective(p: DVec3, q: DVec3, y: &[DVec3]) -> f64 {
    let n = (y.len() - 1) as f64;
    let e: f64 = y.windows(2).map(|w| (w[1] - w[0]).length_squared()).sum();
    (y[0] - p).length() + (n * e).sqrt() + (q - y[y.len() - 1]).length()
}

/// Where an end of the arc may lie: on the horizon of the leg's outer
/// point (the points of the surface whose tangent plane holds it), so the
/// leg touches the surface without entering it. Without this the objective
/// only has an inflection at the true path (moving a contact past the
/// horizon shortens it at third order, the leg cutting through).
#[derive(Debug, Clone, Copy)]
enum Horizon {
    /// Sphere or ellipsoid: in the space scaled to the unit sphere the
    /// horizon of p′ is the circle u·p′ = 1, i.e. centre p′/|p′|², radius
    /// √(1 − 1/|p′|²), perpendicular to p′.
    Circle {
        radii: DVec3,
        centre: DVec3,
        e1: DVec3,
        e2: DVec3,
        rho: f64,
    },
    /// Cylinder: the line along the axis through a tangent point of the
    /// cross-section (the one nearer the start).
    Line { base: DVec3 },
}

impl Horizon {
    fn new(shape: &Shape, outer: DVec3, near: DVec3) -> Horizon {
        match *shape {
            Shape::Cylinder { radius_mm: r, .. } => {
                let d = outer.truncate().length();
                let phi = outer.y.atan2(outer.x);
                let alpha = (r / d).clamp(-1.0, 1.0).acos();
                let base = [phi + alpha, phi - alpha]
                    .map(|a| DVec3::new(r * a.cos(), r * a.sin(), 0.0))
                    .into_iter()
                    .min_by(|a, b| {
                        let da = (a.truncate() - near.truncate()).length();
                        let db = (b.truncate() - near.truncate()).length();
                        da.total_cmp(&db)
                    })
                    .unwrap_or(DVec3::X * r);
                Horizon::Line { base }
            }
            _ => {
                let radii = DVec3::ONE / shape.quadric().map(f64::sqrt);
                let u = outer / radii;
                let axis = u.normalize_or_zero();
                let e1 = axis.any_orthonormal_vector();
                Horizon::Circle {
                    radii,
                    centre: u / u.length_squared(),
                    e1,
                    e2: axis.cross(e1),
                    rho: (1.0 - 1.0 / u.length_squared()).sqrt(),
                }
            }
        }
    }

    /// The point at parameter `th`, and its first and second derivatives.
    fn at(&self, th: f64) -> [DVec3; 3] {
        match *self {
            Horizon::Circle {
                radii,
                centre,
                e1,
                e2,
                rho,
            } => {
                let (s, c) = th.sin_cos();
                [
                    radii * (centre + (e1 * c + e2 * s) * rho),
                    radii * (e2 * c - e1 * s) * rho,
                    -radii * (e1 * c + e2 * s) * rho,
                ]
            }
            Horizon::Line { base } => [base + DVec3::Z * th, DVec3::Z, DVec3::ZERO],
        }
    }

    /// The parameter of the horizon point nearest `y`.
    fn param(&self, y: DVec3) -> f64 {
        match *self {
            Horizon::Circle {
                radii,
                centre,
                e1,
                e2,
                ..
            } => {
                let u = y / radii - centre;
                u.dot(e2).atan2(u.dot(e1))
            }
            Horizon::Line { .. } => y.z,
        }
    }
}

/// A polyline over the surface: the two ends on their horizons (one
/// parameter each), the points between on the surface.
#[derive(Debug, Clone)]
struct Polyline {
    ends: [Horizon; 2],
    th: [f64; 2],
    inner: Vec<DVec3>,
}

impl Polyline {
    fn points(&self) -> Vec<DVec3> {
        let mut y = Vec::with_capacity(self.inner.len() + 2);
        y.push(self.ends[0].at(self.th[0])[0]);
        y.extend_from_slice(&self.inner);
        y.push(self.ends[1].at(self.th[1])[0]);
        y
    }
}

/// One Newton system: each point's basis (an end: its horizon's
/// derivative and nothing), the gradient in it, the banded Hessian and its
/// rank-one term (coefficient, vector).
struct System {
    basis: Vec<[DVec3; 2]>,
    grad: Vec<[f64; 2]>,
    diag: Vec<M2>,
    upper: Vec<M2>,
    rank_one: (f64, Vec<[f64; 2]>),
}

fn project(h: &glam::DMat3, e: &[DVec3; 2]) -> M2 {
    let mut out = [[0.0; 2]; 2];
    for a in 0..2 {
        for b in 0..2 {
            out[a][b] = e[a].dot(*h * e[b]);
        }
    }
    out
}

/// The 3-D gradient and Hessian of the objective at point `i` (its own
/// terms only) and the half-energy gradient there.
fn local_terms(p: DVec3, q: DVec3, y: &[DVec3], k: f64, i: usize) -> (DVec3, glam::DMat3, DVec3) {
    let m = y.len();
    let back = if i > 0 { y[i] - y[i - 1] } else { DVec3::ZERO };
    let fwd = if i + 1 < m {
        y[i + 1] - y[i]
    } else {
        DVec3::ZERO
    };
    let half_e = back - fwd;
    let adjacent = if i == 0 || i + 1 == m { 1.0 } else { 2.0 };
    let mut g3 = half_e * k;
    let mut h3 = glam::DMat3::IDENTITY * (k * adjacent);
    for (end, outer) in [(0, p), (m - 1, q)] {
        if i == end {
            let (d, len) = ((y[i] - outer).normalize_or_zero(), (y[i] - outer).length());
            g3 += d;
            h3 += (glam::DMat3::IDENTITY - glam::DMat3::from_cols(d * d.x, d * d.y, d * d.z)) / len;
        }
    }
    (g3, h3, half_e)
}

fn system(shape: &Shape, p: DVec3, q: DVec3, path: &Polyline) -> System {
    let y = path.points();
    let m = y.len();
    let n = (m - 1) as f64;
    let e: f64 = y.windows(2).map(|w| (w[1] - w[0]).length_squared()).sum();
    let s = (n * e).sqrt();
    let k = n / s;
    let a = glam::DMat3::from_diagonal(shape.quadric());
    let (mut basis, mut grad, mut diag, mut v) = (vec![], vec![], vec![], vec![]);
    for i in 0..m {
        let (g3, h3, half_e) = local_terms(p, q, &y, k, i);
        let end = (i == 0).then_some(0).or((i + 1 == m).then_some(1));
        let (eb, mut h) = match end {
            Some(j) => {
                let [_, d1, d2] = path.ends[j].at(path.th[j]);
                let eb = [d1, DVec3::ZERO];
                let mut h = project(&h3, &eb);
                h[0][0] += g3.dot(d2);
                h[1][1] = 1.0;
                (eb, h)
            }
            None => {
                let nrm = shape.normal(y[i]);
                let e1 = nrm.any_orthonormal_vector();
                let eb = [e1, nrm.cross(e1)];
                let mut h = project(&h3, &eb);
                let curl = project(&a, &eb);
                let r = g3.dot(radial(shape, y[i]));
                for (row, crow) in h.iter_mut().zip(curl) {
                    for (x, c) in row.iter_mut().zip(crow) {
                        *x -= r * c;
                    }
                }
                (eb, h)
            }
        };
        if end.is_some() && h[0][0].abs() < 1e-300 {
            h[0][0] = 1.0;
        }
        grad.push([g3.dot(eb[0]), g3.dot(eb[1])]);
        v.push([half_e.dot(eb[0]), half_e.dot(eb[1])]);
        diag.push(h);
        basis.push(eb);
    }
    let upper = basis
        .windows(2)
        .map(|w| {
            let (a, b) = (&w[0], &w[1]);
            [
                [-k * a[0].dot(b[0]), -k * a[0].dot(b[1])],
                [-k * a[1].dot(b[0]), -k * a[1].dot(b[1])],
            ]
        })
        .collect();
    System {
        basis,
        grad,
        diag,
        upper,
        rank_one: (-n * n / (s * s * s), v),
    }
}

fn dot2(a: &[[f64; 2]], b: &[[f64; 2]]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| x[0] * y[0] + x[1] * y[1])
        .sum()
}

/// The damped Newton step −(H + μI)⁻¹·g, or `None` if singular.
fn step(sys: &System, mu: f64) -> Option<Vec<[f64; 2]>> {
    let d: Vec<M2> = sys
        .diag
        .iter()
        .map(|h| [[h[0][0] + mu, h[0][1]], [h[1][0], h[1][1] + mu]])
        .collect();
    let minus_g: Vec<[f64; 2]> = sys.grad.iter().map(|g| [-g[0], -g[1]]).collect();
    let x = tridiagonal(&d, &sys.upper, &minus_g)?;
    let (c, v) = (&sys.rank_one.0, &sys.rank_one.1);
    let z = tridiagonal(&d, &sys.upper, v)?;
    let denom = 1.0 + c * dot2(v, &z);
    if denom.abs() < 1e-300 {
        return None;
    }
    let f = c * dot2(v, &x) / denom;
    Some(
        x.iter()
            .zip(&z)
            .map(|(a, b)| [a[0] - f * b[0], a[1] - f * b[1]])
            .collect(),
    )
}

fn moved(shape: &Shape, path: &Polyline, sys: &System, delta: &[[f64; 2]], t: f64) -> Polyline {
    let m = delta.len();
    let inner = path
        .inner
        .iter()
        .enumerate()
        .map(|(j, &x)| {
            let (e, d) = (&sys.basis[j + 1], delta[j + 1]);
            retract(shape, x + e[0] * (d[0] * t) + e[1] * (d[1] * t))
        })
        .collect();
    Polyline {
        ends: path.ends,
        th: [
            path.th[0] + delta[0][0] * t,
            path.th[1] + delta[m - 1][0] * t,
        ],
        inner,
    }
}

fn max_grad(sys: &System) -> f64 {
    sys.grad
        .iter()
        .fold(0.0f64, |m, g| m.max(g[0].abs()).max(g[1].abs()))
}

/// What the Newton iteration looks for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// A local minimum of the length: damped until each step descends, a
    /// step kept only if it shortens the path.
    Minimise,
    /// Any stationary path (a minimum or a saddle, as the long way round a
    /// surface is): plain Newton, a step kept if it shrinks |gradient|².
    Stationary,
}

/// Newton's method from `path`; the polyline and the largest gradient
/// left.
fn descend(shape: &Shape, p: DVec3, q: DVec3, mut path: Polyline, mode: Mode) -> (Polyline, f64) {
    let max_move_mm = 0.5;
    let merit = |sys: &System, path: &Polyline| match mode {
        Mode::Minimise => objective(p, q, &path.points()),
        Mode::Stationary => dot2(&sys.grad, &sys.grad),
    };
    let mut sys = system(shape, p, q, &path);
    let mut f = merit(&sys, &path);
    let mut mu = 0.0f64;
    for _ in 0..100 {
        if max_grad(&sys) < 1e-12 {
            break;
        }
        let descends = |d: &Vec<[f64; 2]>| mode == Mode::Stationary || dot2(&sys.grad, d) < 0.0;
        let Some(delta) = step(&sys, mu).filter(descends) else {
            mu = (mu * 10.0).max(1e-8);
            continue;
        };
        // A stationary path is looked for near the start: no step moves a
        // point by more than `max_move_mm` (a long geodesic's Hessian is
        // nearly singular, and a full step would jump to another one).
        let largest = delta.iter().zip(&sys.basis).fold(0.0f64, |m, (d, e)| {
            m.max((e[0] * d[0] + e[1] * d[1]).length())
        });
        let mut t = match mode {
            Mode::Stationary if largest > max_move_mm => max_move_mm / largest,
            _ => 1.0,
        };
        let mut accepted = false;
        for _ in 0..40 {
            let trial = moved(shape, &path, &sys, &delta, t);
            let trial_sys = system(shape, p, q, &trial);
            let ft = merit(&trial_sys, &trial);
            if ft < f {
                (path, sys, f, accepted) = (trial, trial_sys, ft, true);
                break;
            }
            t *= 0.5;
        }
        if !accepted {
            break;
        }
        mu = if t == 1.0 {
            mu * 0.1
        } else {
            (mu * 10.0).max(1e-8)
        };
        if mu < 1e-12 {
            mu = 0.0;
        }
    }
    let g = max_grad(&sys);
    (path, g)
}

/// `count` points along the polyline `pts`, equally spaced by length.
pub fn resample(pts: &[DVec3], count: usize) -> Vec<DVec3> {
    let mut cum = vec![0.0];
    for w in pts.windows(2) {
        let l = cum[cum.len() - 1] + (w[1] - w[0]).length();
        cum.push(l);
    }
    let total = cum[cum.len() - 1];
    let mut out = Vec::with_capacity(count);
    let mut j = 0;
    for i in 0..count {
        let s = total * i as f64 / (count - 1).max(1) as f64;
        while j + 2 < pts.len() && cum[j + 1] < s {
            j += 1;
        }
        let seg = cum[j + 1] - cum[j];
        let t = if seg > 0.0 {
            ((s - cum[j]) / seg).clamp(0.0, 1.0)
        } else {
            0.0
        };
        out.push(pts[j] + (pts[j + 1] - pts[j]) * t);
    }
    out
}

/// A polyline of `count` points started from `start` (points along the
/// arc, on or near the surface).
fn started(shape: &Shape, p: DVec3, q: DVec3, start: &[DVec3], count: usize) -> Polyline {
    let pts = resample(start, count);
    let ends = [
        Horizon::new(shape, p, pts[0]),
        Horizon::new(shape, q, pts[count - 1]),
    ];
    Polyline {
        th: [ends[0].param(pts[0]), ends[1].param(pts[count - 1])],
        ends,
        inner: pts[1..count - 1]
            .iter()
            .map(|&x| retract(shape, x))
            .collect(),
    }
}

/// The shortest (or, with [`Mode::Stationary`], a stationary) path over
/// `shape` from `p` to `q` near `start` (points along the arc, on or near
/// the surface): solved with `n` and `2n` segments, extrapolated to zero
/// spacing.
pub fn shortest(
    shape: &Shape,
    p: DVec3,
    q: DVec3,
    start: &[DVec3],
    n: usize,
    mode: Mode,
) -> Minimum {
    let (coarse, g1) = descend(shape, p, q, started(shape, p, q, start, n + 1), mode);
    let coarse_pts = coarse.points();
    let (fine, g2) = descend(
        shape,
        p,
        q,
        started(shape, p, q, &coarse_pts, 2 * n + 1),
        mode,
    );
    let fine_pts = fine.points();
    let (l1, l2) = (objective(p, q, &coarse_pts), objective(p, q, &fine_pts));
    Minimum {
        length_mm: l2 + (l2 - l1) / 3.0,
        points: fine_pts,
        gradient: g1.max(g2),
    }
}
