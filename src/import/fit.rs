//! Fitting a similarity (scale, rotation, translation) that maps mesh
//! landmarks to model points: weighted Umeyama (1991) for given pairs, and
//! an iterated closest-point fit for model points that must lie on (or in)
//! the bone without a named counterpart on the mesh.

use glam::{DMat3, DVec3};

/// `model = scale · rotation · mesh + translation`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Similarity {
    pub scale: f64,
    pub rotation: DMat3,
    pub translation_mm: DVec3,
}

impl Similarity {
    pub const IDENTITY: Similarity = Similarity {
        scale: 1.0,
        rotation: DMat3::IDENTITY,
        translation_mm: DVec3::ZERO,
    };

    pub fn apply(&self, p: DVec3) -> DVec3 {
        self.scale * (self.rotation * p) + self.translation_mm
    }

    /// The rotation's angle, degrees.
    pub fn angle_deg(&self) -> f64 {
        let r = self.rotation;
        ((r.x_axis.x + r.y_axis.y + r.z_axis.z - 1.0) * 0.5)
            .clamp(-1.0, 1.0)
            .acos()
            .to_degrees()
    }
}

/// The weighted least-squares similarity taking `from[i]` to `to[i]`.
///
/// Behavior: Umeyama's closed form from the weighted cross-covariance's
/// singular value decomposition (via the polar decomposition of a 3 × 3
/// matrix by Newton iteration); a reflection is never returned.
///
/// Returns: the identity shifted onto the centroid when fewer than three
/// pairs or collinear points leave the rotation undetermined.
pub fn umeyama(from: &[DVec3], to: &[DVec3], w: &[f64]) -> Similarity {
    let wsum: f64 = w.iter().sum();
    if from.is_empty() || wsum <= 0.0 {
        return Similarity::IDENTITY;
    }
    let mean = |v: &[DVec3]| v.iter().zip(w).map(|(p, &wi)| *p * wi).sum::<DVec3>() / wsum;
    let (mf, mt) = (mean(from), mean(to));
    let mut cov = DMat3::ZERO;
    let mut var = 0.0;
    for ((f, t), &wi) in from.iter().zip(to).zip(w) {
        let (a, b) = (*f - mf, *t - mt);
        cov += outer(b, a) * (wi / wsum);
        var += wi / wsum * a.length_squared();
    }
    let Some(r) = nearest_rotation(cov) else {
        return Similarity {
            translation_mm: mt - mf,
            ..Similarity::IDENTITY
        };
    };
    // trace(Σ D) = trace(Rᵀ cov) for the optimal R.
    let s = (r.transpose() * cov)
        .to_cols_array()
        .iter()
        .step_by(4)
        .sum::<f64>()
        / var;
    Similarity {
        scale: s,
        rotation: r,
        translation_mm: mt - s * (r * mf),
    }
}

/// The best translation for a given rotation and scale.
fn with_scale(from: &[DVec3], to: &[DVec3], w: &[f64], rotation: DMat3, scale: f64) -> Similarity {
    let wsum: f64 = w.iter().sum::<f64>().max(f64::MIN_POSITIVE);
    let mean = |v: &[DVec3]| v.iter().zip(w).map(|(p, &wi)| *p * wi).sum::<DVec3>() / wsum;
    Similarity {
        scale,
        rotation,
        translation_mm: mean(to) - scale * (rotation * mean(from)),
    }
}

fn outer(a: DVec3, b: DVec3) -> DMat3 {
    DMat3::from_cols(a * b.x, a * b.y, a * b.z)
}

/// The rotation nearest to `m` (the orthogonal factor of its polar
/// decomposition, with the sign of the smallest singular direction flipped
/// when `m` reflects).
fn nearest_rotation(m: DMat3) -> Option<DMat3> {
    // Eigen-decompose mᵀm by Jacobi sweeps: m = U Σ Vᵀ.
    let (v, sig2) = jacobi_eigen(m.transpose() * m);
    let sig: Vec<f64> = sig2.iter().map(|x| x.max(0.0).sqrt()).collect();
    let mut order = [0usize, 1, 2];
    order.sort_by(|&a, &b| sig[b].total_cmp(&sig[a]));
    if sig[order[1]] < 1e-12 * sig[order[0]].max(1e-300) {
        return None;
    }
    let vc = |i: usize| v.col(i);
    let (v0, v1) = (vc(order[0]), vc(order[1]));
    let (u0, u1) = ((m * v0) / sig[order[0]], (m * v1) / sig[order[1]]);
    let u1 = (u1 - u0 * u0.dot(u1)).try_normalize()?;
    // The third columns complete right-handed frames: det(R) = +1.
    let (v2, u2) = (v0.cross(v1), u0.cross(u1));
    let u = DMat3::from_cols(u0, u1, u2);
    let vm = DMat3::from_cols(v0, v1, v2);
    Some(u * vm.transpose())
}

/// Eigenvectors (columns) and eigenvalues of a symmetric 3 × 3 matrix.
fn jacobi_eigen(a: DMat3) -> (DMat3, [f64; 3]) {
    let mut a = a.to_cols_array_2d();
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for _ in 0..50 {
        let off = a[0][1].powi(2) + a[0][2].powi(2) + a[1][2].powi(2);
        if off < 1e-30 {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][q].abs() < 1e-300 {
                continue;
            }
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let t = if theta == 0.0 { 1.0 } else { t };
            let (c, s) = (1.0 / (t * t + 1.0).sqrt(), t / (t * t + 1.0).sqrt());
            for row in a.iter_mut() {
                let (akp, akq) = (row[p], row[q]);
                row[p] = c * akp - s * akq;
                row[q] = s * akp + c * akq;
            }
            let (rp, rq) = (a[p], a[q]);
            a[p] = std::array::from_fn(|k| c * rp[k] - s * rq[k]);
            a[q] = std::array::from_fn(|k| s * rp[k] + c * rq[k]);
            for row in &mut v {
                let (vp, vq) = (row[p], row[q]);
                row[p] = c * vp - s * vq;
                row[q] = s * vp + c * vq;
            }
        }
    }
    // `v` is row-major here: v[row][col]; columns are eigenvectors.
    let m = DMat3::from_cols(
        DVec3::new(v[0][0], v[1][0], v[2][0]),
        DVec3::new(v[0][1], v[1][1], v[2][1]),
        DVec3::new(v[0][2], v[1][2], v[2][2]),
    );
    (m, [a[0][0], a[1][1], a[2][2]])
}

/// The closest point of triangle `t` to `p` (Ericson, Real-Time Collision
/// Detection §5.1.5).
pub fn closest_on_triangle(p: DVec3, t: [DVec3; 3]) -> DVec3 {
    let [a, b, c] = t;
    let (ab, ac, ap) = (b - a, c - a, p - a);
    let (d1, d2) = (ab.dot(ap), ac.dot(ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return a;
    }
    let bp = p - b;
    let (d3, d4) = (ab.dot(bp), ac.dot(bp));
    if d3 >= 0.0 && d4 <= d3 {
        return b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return a + ab * (d1 / (d1 - d3));
    }
    let cp = p - c;
    let (d5, d6) = (ab.dot(cp), ac.dot(cp));
    if d6 >= 0.0 && d5 <= d6 {
        return c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return a + ac * (d2 / (d2 - d6));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    }
    let denom = 1.0 / (va + vb + vc);
    a + ab * (vb * denom) + ac * (vc * denom)
}

/// A surface to measure against: triangles in model millimetres.
#[derive(Debug, Clone, Default)]
pub struct Surface {
    pub triangles: Vec<[DVec3; 3]>,
}

impl Surface {
    /// The triangles of a drawing mesh, placed by `world_from_mesh`.
    pub fn from_mesh(m: &crate::scene::mesh::Mesh, world_from_mesh: &glam::DAffine3) -> Surface {
        let at = |i: u32| {
            world_from_mesh
                .transform_point3(DVec3::from_array(m.positions[i as usize].map(f64::from)))
        };
        Surface {
            triangles: m.triangles().into_iter().map(|t| t.map(at)).collect(),
        }
    }

    /// The closest surface point to `p`.
    pub fn closest(&self, p: DVec3) -> Option<DVec3> {
        self.triangles
            .iter()
            .map(|t| closest_on_triangle(p, *t))
            .min_by(|a, b| a.distance_squared(p).total_cmp(&b.distance_squared(p)))
    }

    /// The distance from `p` to the surface, mm (infinite for no surface).
    pub fn distance_mm(&self, p: DVec3) -> f64 {
        self.closest(p).map_or(f64::INFINITY, |c| c.distance(p))
    }

    /// The generalised winding number of the surface about `p` (1 inside
    /// a closed, outward-oriented surface, 0 outside; between for open
    /// ones): Σ solid angles / 4π (Van Oosterom and Strackee 1983).
    pub fn winding(&self, p: DVec3) -> f64 {
        let mut sum = 0.0;
        for t in &self.triangles {
            let [a, b, c] = t.map(|v| v - p);
            let (la, lb, lc) = (a.length(), b.length(), c.length());
            let num = a.dot(b.cross(c));
            let den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
            sum += 2.0 * num.atan2(den);
        }
        sum / (4.0 * std::f64::consts::PI)
    }

    /// Whether `p` is inside (winding number above one half).
    pub fn contains(&self, p: DVec3) -> bool {
        self.winding(p) > 0.5
    }
}

/// What a model point asks of the fit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Target {
    /// This mesh point (mesh frame) is the model point.
    Pair { mesh: DVec3, weight: f64 },
    /// The model point lies on the bone's surface.
    OnSurface,
    /// The model point lies within the bone (pulled to the surface only
    /// while it is outside).
    Inside,
}

/// Fits the similarity that best places `mesh` (mesh frame) for `targets`
/// (each with its model point), by iterated closest points.
///
/// Behavior: starts from the pairs alone (translation only when fewer than
/// three), then alternates closest points on the placed surface for the
/// surface and inside targets with a weighted Umeyama fit of every pair,
/// 200 times or until the placement moves by less than 1e-9 mm.
pub fn fit(mesh: &Surface, targets: &[(DVec3, Target)]) -> Similarity {
    fit_scaled(mesh, targets, None)
}

/// [`fit`] with the scale held at `scale` when given (rotation and
/// translation fitted).
pub fn fit_scaled(mesh: &Surface, targets: &[(DVec3, Target)], scale: Option<f64>) -> Similarity {
    let pairs: Vec<(DVec3, DVec3, f64)> = targets
        .iter()
        .filter_map(|(m, t)| match t {
            Target::Pair { mesh, weight } => Some((*mesh, *m, *weight)),
            _ => None,
        })
        .collect();
    let solve = |extra: &[(DVec3, DVec3, f64)]| {
        let all: Vec<_> = pairs.iter().chain(extra).copied().collect();
        let (f, t, w): (Vec<_>, Vec<_>, Vec<_>) =
            all.into_iter()
                .fold((vec![], vec![], vec![]), |mut acc, (a, b, c)| {
                    acc.0.push(a);
                    acc.1.push(b);
                    acc.2.push(c);
                    acc
                });
        let free = umeyama(&f, &t, &w);
        match scale {
            None => free,
            Some(s) => with_scale(&f, &t, &w, free.rotation, s),
        }
    };
    let mut sim = solve(&[]);
    for _ in 0..200 {
        let placed = Surface {
            triangles: mesh
                .triangles
                .iter()
                .map(|t| t.map(|v| sim.apply(v)))
                .collect(),
        };
        let inverse = |p: DVec3| sim.rotation.transpose() * (p - sim.translation_mm) / sim.scale;
        let extra: Vec<_> = targets
            .iter()
            .filter(|(m, t)| match t {
                Target::OnSurface => true,
                Target::Inside => !placed.contains(*m),
                Target::Pair { .. } => false,
            })
            .filter_map(|(m, _)| placed.closest(*m).map(|c| (inverse(c), *m, 1.0)))
            .collect();
        let next = solve(&extra);
        let moved = mesh
            .triangles
            .first()
            .map_or(0.0, |t| next.apply(t[0]).distance(sim.apply(t[0])));
        sim = next;
        if moved < 1e-9 {
            break;
        }
    }
    sim
}
