//! Signed distance fields for the procedural bones: a few primitives and a
//! smooth union, evaluated on a grid by [`super::mesher`].
//!
//! Distances are in millimetres; negative inside. The ellipsoid distance is
//! the usual first-order approximation (exact on the surface, a bound away
//! from it), which is all the mesher needs.

use glam::{Mat3, Vec3};

/// One primitive solid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Prim {
    /// An ellipsoid with centre and semi-axes along the rotated x, y, z.
    Ellipsoid {
        centre: Vec3,
        radii: Vec3,
        rot: Mat3,
    },
    /// A capsule whose radius goes linearly from `ra` at `a` to `rb` at `b`
    /// (a "round cone", approximated).
    Capsule { a: Vec3, b: Vec3, ra: f32, rb: f32 },
    /// A box with rounded edges: centre, half-extents, edge radius, rotation.
    RoundBox {
        centre: Vec3,
        half: Vec3,
        round: f32,
        rot: Mat3,
    },
}

impl Prim {
    /// An axis-aligned ellipsoid.
    pub fn ellipsoid(centre: Vec3, radii: Vec3) -> Prim {
        Prim::Ellipsoid {
            centre,
            radii,
            rot: Mat3::IDENTITY,
        }
    }

    /// A capsule of constant radius.
    pub fn capsule(a: Vec3, b: Vec3, r: f32) -> Prim {
        Prim::Capsule { a, b, ra: r, rb: r }
    }

    /// The signed distance from `p` (approximate away from the surface).
    pub fn distance(&self, p: Vec3) -> f32 {
        match *self {
            Prim::Ellipsoid { centre, radii, rot } => {
                let q = rot.transpose() * (p - centre);
                let k0 = (q / radii).length();
                let k1 = (q / (radii * radii)).length();
                if k1 < 1e-9 {
                    -radii.min_element()
                } else {
                    k0 * (k0 - 1.0) / k1
                }
            }
            Prim::Capsule { a, b, ra, rb } => {
                let ab = b - a;
                let len2 = ab.length_squared();
                let t = if len2 > 0.0 {
                    ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                (p - (a + ab * t)).length() - (ra + (rb - ra) * t)
            }
            Prim::RoundBox {
                centre,
                half,
                round,
                rot,
            } => {
                let q = (rot.transpose() * (p - centre)).abs() - (half - Vec3::splat(round));
                q.max(Vec3::ZERO).length() + q.max_element().min(0.0) - round
            }
        }
    }

    /// An axis-aligned box that contains the primitive.
    pub fn bounds(&self) -> (Vec3, Vec3) {
        match *self {
            Prim::Ellipsoid { centre, radii, .. } => {
                let r = Vec3::splat(radii.max_element());
                (centre - r, centre + r)
            }
            Prim::Capsule { a, b, ra, rb } => {
                let r = Vec3::splat(ra.max(rb));
                (a.min(b) - r, a.max(b) + r)
            }
            Prim::RoundBox { centre, half, .. } => {
                let r = Vec3::splat(half.length());
                (centre - r, centre + r)
            }
        }
    }
}

/// How a primitive joins the shape built so far.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Op {
    /// Smooth union with blend radius (mm).
    Add(f32),
    /// Smooth subtraction with blend radius (mm).
    Cut(f32),
}

/// A solid made of primitives, combined in order.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Shape {
    pub parts: Vec<(Prim, Op)>,
}

impl Shape {
    /// Adds a primitive by smooth union with blend radius `k` (mm).
    pub fn add(&mut self, p: Prim, k: f32) -> &mut Self {
        self.parts.push((p, Op::Add(k)));
        self
    }

    /// Cuts a primitive away with blend radius `k` (mm).
    pub fn cut(&mut self, p: Prim, k: f32) -> &mut Self {
        self.parts.push((p, Op::Cut(k)));
        self
    }

    /// The signed distance of the whole shape at `p`.
    ///
    /// Behavior: primitives whose bounding box is farther from `p` than
    /// the current distance plus their blend radius cannot change the result
    /// and are skipped.
    pub fn distance(&self, p: Vec3) -> f32 {
        let mut d = f32::INFINITY;
        for (prim, op) in &self.parts {
            let (lo, hi) = prim.bounds();
            let outside = (lo - p).max(p - hi).max(Vec3::ZERO).length();
            d = match *op {
                Op::Add(k) => {
                    if outside > d + k {
                        continue;
                    }
                    smooth_min(d, prim.distance(p), k)
                }
                Op::Cut(k) => {
                    // A cut changes the distance only within |d| + k of the
                    // cutting solid (and not at all outside it when p is
                    // outside the shape).
                    if outside > (-d).max(0.0) + k {
                        continue;
                    }
                    -smooth_min(-d, prim.distance(p), k)
                }
            };
        }
        d
    }

    /// A box containing every added primitive, grown by `margin`.
    pub fn bounds(&self, margin: f32) -> (Vec3, Vec3) {
        let mut lo = Vec3::splat(f32::INFINITY);
        let mut hi = Vec3::splat(f32::NEG_INFINITY);
        for (p, op) in &self.parts {
            if let Op::Add(_) = op {
                let (a, b) = p.bounds();
                lo = lo.min(a);
                hi = hi.max(b);
            }
        }
        (lo - Vec3::splat(margin), hi + Vec3::splat(margin))
    }
}

/// Polynomial smooth minimum with blend radius `k`.
pub fn smooth_min(a: f32, b: f32, k: f32) -> f32 {
    if !a.is_finite() {
        return b;
    }
    if k <= 0.0 {
        return a.min(b);
    }
    let h = (k - (a - b).abs()).max(0.0) / k;
    a.min(b) - h * h * k * 0.25
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn primitives_are_zero_on_their_surface() {
        let e = Prim::ellipsoid(Vec3::ZERO, Vec3::new(10.0, 5.0, 2.0));
        assert!(e.distance(Vec3::new(10.0, 0.0, 0.0)).abs() < 1e-4);
        assert!(e.distance(Vec3::new(0.0, 0.0, 2.0)).abs() < 1e-4);
        assert!(e.distance(Vec3::ZERO) < 0.0);
        let c = Prim::capsule(Vec3::ZERO, Vec3::new(0.0, 0.0, 10.0), 2.0);
        assert!((c.distance(Vec3::new(5.0, 0.0, 5.0)) - 3.0).abs() < 1e-5);
        let b = Prim::RoundBox {
            centre: Vec3::ZERO,
            half: Vec3::splat(4.0),
            round: 1.0,
            rot: Mat3::IDENTITY,
        };
        assert!((b.distance(Vec3::new(6.0, 0.0, 0.0)) - 2.0).abs() < 1e-5);
    }

    #[test]
    fn union_and_cut() {
        let mut s = Shape::default();
        s.add(Prim::ellipsoid(Vec3::ZERO, Vec3::splat(5.0)), 0.0);
        s.cut(Prim::ellipsoid(Vec3::ZERO, Vec3::splat(2.0)), 0.0);
        assert!(s.distance(Vec3::ZERO) > 0.0, "hollow");
        assert!(s.distance(Vec3::new(3.5, 0.0, 0.0)) < 0.0, "shell");
    }
}
