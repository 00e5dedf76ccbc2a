//! The iterative method: geodesic shooting with Newton's method, for a path
//! over one ellipsoid or over several surfaces in a row (after Scholz et al.
//! 2015, "A fast multi-obstacle muscle wrapping method using natural
//! geodesic variations").
//!
//! Behavior: each surface the path touches contributes four unknowns: where
//! the geodesic starts (two, as a step in the tangent plane projected back
//! onto the surface), its direction there (one angle) and its length (one).
//! The four conditions per surface are that the straight leg arriving at the
//! start and the one leaving the end are tangent to the surface and aligned
//! with the geodesic there (their components along the normal and the
//! binormal vanish). Newton's method with a finite-difference Jacobian and
//! a halving line search solves them; the caller gives the start (the last
//! pose's solution, or a closed-form guess).
//!
//! Returns: the converged geodesics, or [`WrapError::NoConvergence`].
//! [`shortest`] runs it from several starts and keeps the shortest path on
//! the side of a reference.

use glam::{DAffine3, DVec3};

use super::{geodesic, Arc, Shape, WrapError};
use crate::core::linalg::solve_dense;

/// A surface in a chain, placed in the world.
#[derive(Debug, Clone, Copy)]
pub struct Placed {
    pub shape: Shape,
    pub world_from_surface: DAffine3,
}

/// The unknowns of one geodesic, in the surface's own frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Geodesic {
    pub start: DVec3,
    pub dir: DVec3,
    pub length_mm: f64,
}

impl Geodesic {
    pub fn from_arc(c: &Arc) -> Geodesic {
        Geodesic {
            start: c.start_local_mm,
            dir: c.start_dir,
            length_mm: c.length_mm,
        }
    }

    pub fn arc(&self, shape: &Shape) -> Arc {
        Arc::along_geodesic(shape, self.start, self.dir, self.length_mm)
    }

    /// This geodesic moved by `d` = (along, across, turn, lengthen).
    fn stepped(&self, shape: &Shape, d: [f64; 4]) -> Geodesic {
        let n = shape.normal(self.start);
        let b = n.cross(self.dir);
        let moved = self.start + self.dir * d[0] + b * d[1];
        let start = shape.project_along(moved, n);
        let n2 = shape.normal(start);
        let (s, c) = d[2].sin_cos();
        let t = self.dir * c + b * s;
        let dir = (t - n2 * t.dot(n2)).try_normalize().unwrap_or(self.dir);
        Geodesic {
            start,
            dir,
            length_mm: self.length_mm + d[3],
        }
    }
}

/// Residual tolerance (sines of angles) for convergence.
const CONVERGED: f64 = 1e-13;
/// Accepted at the end if Newton stalls below this.
const ACCEPTABLE: f64 = 1e-10;
const MAX_ITER: usize = 60;
/// Finite-difference steps: mm for positions and lengths, rad for the turn.
const FD_MM: f64 = 1e-6;
const FD_RAD: f64 = 1e-7;

/// The 4·n conditions for the chain from `p` to `q` (world coordinates).
fn residuals(chain: &[Placed], p: DVec3, q: DVec3, g: &[Geodesic], out: &mut [f64]) {
    let n = chain.len();
    let ends: Vec<(DVec3, DVec3, DVec3, DVec3, DVec3, DVec3)> = chain
        .iter()
        .zip(g)
        .map(|(pl, gi)| {
            let m = &pl.world_from_surface;
            let (y, w) = geodesic::walk(&pl.shape, gi.start, gi.dir, gi.length_mm);
            (
                m.transform_point3(gi.start),
                m.transform_vector3(gi.dir),
                m.transform_vector3(pl.shape.normal(gi.start)),
                m.transform_point3(y),
                m.transform_vector3(w),
                m.transform_vector3(pl.shape.normal(y)),
            )
        })
        .collect();
    for i in 0..n {
        let (x, t, nx, y, w, ny) = ends[i];
        let prev = if i == 0 { p } else { ends[i - 1].3 };
        let next = if i + 1 == n { q } else { ends[i + 1].0 };
        let din = (x - prev).try_normalize().unwrap_or(t);
        let dout = (next - y).try_normalize().unwrap_or(w);
        out[4 * i] = din.dot(nx);
        out[4 * i + 1] = din.dot(nx.cross(t));
        out[4 * i + 2] = dout.dot(ny);
        out[4 * i + 3] = dout.dot(ny.cross(w));
    }
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |m, x| {
        if x.is_finite() {
            m.max(x.abs())
        } else {
            f64::INFINITY
        }
    })
}

/// Newton's method from `start` for the chain `chain` between `p` and `q`.
pub fn solve(
    chain: &[Placed],
    p: DVec3,
    q: DVec3,
    start: &[Geodesic],
) -> Result<Vec<Geodesic>, WrapError> {
    let n = chain.len();
    let m = 4 * n;
    if n == 0 || start.len() != n {
        return Err(WrapError::NoConvergence);
    }
    let mut g = start.to_vec();
    let mut r = vec![0.0; m];
    residuals(chain, p, q, &g, &mut r);
    let mut norm = max_abs(&r);
    let mut jac = vec![0.0; m * m];
    let mut rp = vec![0.0; m];
    for _ in 0..MAX_ITER {
        if norm < CONVERGED {
            break;
        }
        // Forward-difference Jacobian, one unknown at a time.
        for j in 0..m {
            let (leg, k) = (j / 4, j % 4);
            let mut d = [0.0; 4];
            let h = if k == 2 { FD_RAD } else { FD_MM };
            d[k] = h;
            let saved = g[leg];
            g[leg] = saved.stepped(&chain[leg].shape, d);
            residuals(chain, p, q, &g, &mut rp);
            g[leg] = saved;
            for i in 0..m {
                jac[i * m + j] = (rp[i] - r[i]) / h;
            }
        }
        let mut b: Vec<f64> = r.iter().map(|v| -v).collect();
        let mut a = jac.clone();
        let Some(delta) = solve_dense(&mut a, &mut b, m, 0.0) else {
            break;
        };
        let mut lambda = 1.0;
        let mut accepted = false;
        for _ in 0..30 {
            let trial: Vec<Geodesic> = g
                .iter()
                .enumerate()
                .map(|(leg, gi)| {
                    let d = [0, 1, 2, 3].map(|k| delta[4 * leg + k] * lambda);
                    gi.stepped(&chain[leg].shape, d)
                })
                .collect();
            let too_long = trial
                .iter()
                .zip(chain)
                .any(|(gi, pl)| gi.length_mm.abs() > pl.shape.longest_arc_mm());
            if too_long {
                lambda *= 0.5;
                continue;
            }
            residuals(chain, p, q, &trial, &mut rp);
            let tn = max_abs(&rp);
            if tn < norm {
                g = trial;
                r.copy_from_slice(&rp);
                norm = tn;
                accepted = true;
                break;
            }
            lambda *= 0.5;
        }
        if !accepted {
            break;
        }
    }
    if norm < ACCEPTABLE {
        Ok(g)
    } else {
        Err(WrapError::NoConvergence)
    }
}

/// The length of the path from `p` over the chain's geodesics `g` to `q`
/// (legs and arcs, mm).
pub fn path_length(chain: &[Placed], p: DVec3, q: DVec3, g: &[Geodesic]) -> f64 {
    let mut prev = p;
    let mut total = 0.0;
    for (pl, gi) in chain.iter().zip(g) {
        let (end, _) = geodesic::walk(&pl.shape, gi.start, gi.dir, gi.length_mm);
        let m = &pl.world_from_surface;
        total += (m.transform_point3(gi.start) - prev).length() + gi.length_mm;
        prev = m.transform_point3(end);
    }
    total + (q - prev).length()
}

/// Each geodesic's normal at its mid-point (the side it lies on).
fn mid_normals(chain: &[Placed], g: &[Geodesic]) -> Vec<DVec3> {
    chain
        .iter()
        .zip(g)
        .map(|(pl, x)| {
            let (y, _) = geodesic::walk(&pl.shape, x.start, x.dir, x.length_mm / 2.0);
            pl.shape.normal(y)
        })
        .collect()
}

/// Whether each geodesic of `g` lies on the same side of its surface as
/// `reference` (their mid-point normals point the same way).
pub fn same_side(chain: &[Placed], g: &[Geodesic], reference: &[Geodesic]) -> bool {
    on_side(&mid_normals(chain, g), &mid_normals(chain, reference))
}

fn on_side(normals: &[DVec3], reference: &[DVec3]) -> bool {
    normals.iter().zip(reference).all(|(a, b)| a.dot(*b) > 0.0)
}

/// Whether every leg runs on in the direction of the geodesics it joins.
/// The tangency conditions only ask the legs to be parallel to them: a
/// root where a leg turns back (a cusp, the path doubling back over its
/// own arc) satisfies them too, and is no path a muscle takes.
pub fn runs_on(chain: &[Placed], p: DVec3, q: DVec3, g: &[Geodesic]) -> bool {
    length_if_it_runs_on(chain, p, q, g).is_some()
}

/// The path's length ([`path_length`]) if it runs on ([`runs_on`]); each
/// geodesic walked once.
fn length_if_it_runs_on(chain: &[Placed], p: DVec3, q: DVec3, g: &[Geodesic]) -> Option<f64> {
    let mut prev = p;
    let mut total = 0.0;
    for (i, (pl, gi)) in chain.iter().zip(g).enumerate() {
        let m = &pl.world_from_surface;
        let (end, end_dir) = geodesic::walk(&pl.shape, gi.start, gi.dir, gi.length_mm);
        let start = m.transform_point3(gi.start);
        let end = m.transform_point3(end);
        let next = match g.get(i + 1) {
            Some(gn) => chain[i + 1].world_from_surface.transform_point3(gn.start),
            None => q,
        };
        let arrives = (start - prev).dot(m.transform_vector3(gi.dir));
        let leaves = (next - end).dot(m.transform_vector3(end_dir));
        if arrives < 0.0 || leaves < 0.0 {
            return None;
        }
        total += (start - prev).length() + gi.length_mm;
        prev = end;
    }
    Some(total + (q - prev).length())
}

/// Newton's method from each of `starts`; of the converged paths on the
/// side of `reference` ([`same_side`]) that run on ([`runs_on`]), the
/// shortest whose geodesics all have a positive length (else the first converged one, whose lifted-off
/// geodesic the caller drops).
///
/// Behavior: a geodesic path is only stationary, so from one start Newton
/// may settle on a longer geodesic or on a saddle of the length; several
/// starts and the shortest result make it the shortest path on that side
/// that any start reaches (tests/wrap_oracle.rs measures it against an
/// independent minimiser).
pub fn shortest(
    chain: &[Placed],
    p: DVec3,
    q: DVec3,
    starts: &[Vec<Geodesic>],
    reference: &[Geodesic],
) -> Result<Vec<Geodesic>, WrapError> {
    let side = mid_normals(chain, reference);
    let mut first: Option<Vec<Geodesic>> = None;
    let mut best: Option<(f64, Vec<Geodesic>)> = None;
    for start in starts {
        let Ok(g) = solve(chain, p, q, start) else {
            continue;
        };
        if !on_side(&mid_normals(chain, &g), &side) {
            continue;
        }
        let Some(len) = length_if_it_runs_on(chain, p, q, &g) else {
            continue;
        };
        if g.iter().all(|gi| gi.length_mm > 0.0) {
            if best.as_ref().is_none_or(|(l, _)| len < *l) {
                best = Some((len, g));
            }
        } else if first.is_none() {
            first = Some(g);
        }
    }
    best.map(|(_, g)| g)
        .or(first)
        .ok_or(WrapError::NoConvergence)
}
