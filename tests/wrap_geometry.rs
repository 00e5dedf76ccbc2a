//! Wrap geometry: closed forms against their definitions, the iterative
//! method against the closed forms and against exact planar cases.

mod common;

use glam::{DAffine3, DVec3};
use neckload::core::wrap::shooting::{self, Geodesic, Placed};
use neckload::core::wrap::{clearance, cylinder, geodesic, path::cold_start, sphere, Arc, Shape};

use common::Rng;

/// Agreement of two methods on the same path, mm.
const AGREE_MM: f64 = 1e-9;

fn placed(shape: Shape, at: DAffine3) -> Placed {
    Placed {
        shape,
        world_from_surface: at,
    }
}

/// The side of the shortest path: towards the segment's closest point to
/// the centre.
fn nearest_side(p: DVec3, q: DVec3) -> DVec3 {
    let d = q - p;
    let t = (-p.dot(d) / d.length_squared()).clamp(0.0, 1.0);
    p + d * t
}

/// A random point in the cube of half-side `half` (mm).
fn point(rng: &mut Rng, half: f64) -> DVec3 {
    DVec3::new(
        rng.range(-half, half),
        rng.range(-half, half),
        rng.range(-half, half),
    )
}

/// The legs point along the path's directions where it meets and leaves the
/// surface (the path is tangent and its direction continuous).
fn assert_legs_aligned(p: DVec3, c: &Arc, q: DVec3) {
    let din = (c.start_local_mm - p).normalize_or_zero();
    let dout = (q - c.end_local_mm).normalize_or_zero();
    assert!((din - c.start_dir).length() < 1e-9, "{din} {}", c.start_dir);
    assert!((dout - c.end_dir).length() < 1e-9, "{dout} {}", c.end_dir);
}

fn length(p: DVec3, c: &Arc, q: DVec3) -> f64 {
    (c.start_local_mm - p).length() + c.length_mm + (q - c.end_local_mm).length()
}

fn shoot(shape: Shape, p: DVec3, q: DVec3, start: Geodesic) -> Arc {
    let chain = [placed(shape, DAffine3::IDENTITY)];
    let g = shooting::solve(&chain, p, q, &[start]).expect("converges");
    g[0].arc(&shape)
}

/// A rough start: the closed form's contact moved and turned a little.
fn rough(shape: &Shape, c: &Arc) -> Geodesic {
    let n = shape.normal(c.start_local_mm);
    let moved = shape.project_along(
        c.start_local_mm + n.cross(c.start_dir) * 0.3 + c.start_dir * 0.2,
        n,
    );
    let n2 = shape.normal(moved);
    let t = c.start_dir + n.cross(c.start_dir) * 0.05;
    Geodesic {
        start: moved,
        dir: (t - n2 * t.dot(n2)).normalize_or_zero(),
        length_mm: c.length_mm * 0.9,
    }
}

#[test]
fn sphere_closed_form_is_tangent_and_matches_the_formula() {
    let mut rng = Rng::new(11);
    let mut checked = 0;
    for _ in 0..2000 {
        let r = rng.range(5.0, 30.0);
        let p = point(&mut rng, 80.0);
        let q = point(&mut rng, 80.0);
        let Ok(res) = sphere::wrap(r, p, q, nearest_side(p, q)) else {
            assert!(p.length() <= r || q.length() <= r);
            continue;
        };
        let shape = Shape::Sphere { radius_mm: r };
        match res {
            None => assert!(clearance::segment(&shape, p, q) >= -1e-9),
            Some(c) => {
                checked += 1;
                assert!(clearance::segment(&shape, p, q) < 1e-9);
                // On the sphere, legs tangent, directions continuous.
                assert!(
                    (c.start_local_mm.length() - r).abs() < 1e-9
                        && (c.end_local_mm.length() - r).abs() < 1e-9
                );
                assert!((c.start_local_mm - p).dot(c.start_local_mm).abs() < 1e-9 * r * r);
                assert!((q - c.end_local_mm).dot(c.end_local_mm).abs() < 1e-9 * r * r);
                assert_legs_aligned(p, &c, q);
                // Length: tangents plus the great-circle arc between them.
                let (dp, dq) = (p.length(), q.length());
                let angle = p.angle_between(q);
                let arc = angle - (r / dp).acos() - (r / dq).acos();
                let expect = (dp * dp - r * r).sqrt() + (dq * dq - r * r).sqrt() + r * arc;
                assert!(
                    (length(p, &c, q) - expect).abs() < AGREE_MM,
                    "{} vs {expect}",
                    length(p, &c, q)
                );
                // Both legs stay outside.
                assert!(clearance::segment(&shape, p, c.start_local_mm) >= -1e-9);
                assert!(clearance::segment(&shape, c.end_local_mm, q) >= -1e-9);
            }
        }
    }
    assert!(checked > 100, "only {checked} wrapped cases");
}

#[test]
fn cylinder_closed_form_unrolls_to_a_straight_line() {
    let mut rng = Rng::new(12);
    let mut checked = 0;
    for _ in 0..2000 {
        let r = rng.range(5.0, 20.0);
        let h = 1000.0;
        let p = point(&mut rng, 60.0);
        let q = point(&mut rng, 60.0);
        let side = nearest_side(p.with_z(0.0), q.with_z(0.0));
        let Ok(Some(c)) = cylinder::wrap(r, h, p, q, side) else {
            continue;
        };
        checked += 1;
        let (p2, q2) = (p.truncate(), q.truncate());
        let angle = p2.angle_to(q2).abs();
        let arc = angle - (r / p2.length()).acos() - (r / q2.length()).acos();
        let flat =
            (p2.length_squared() - r * r).sqrt() + (q2.length_squared() - r * r).sqrt() + r * arc;
        let expect = (flat * flat + (q.z - p.z).powi(2)).sqrt();
        assert!((length(p, &c, q) - expect).abs() < AGREE_MM);
        assert_legs_aligned(p, &c, q);
    }
    assert!(checked > 200, "only {checked} wrapped cases");
}

#[test]
fn iterative_method_agrees_with_the_sphere_and_cylinder_closed_forms() {
    let mut rng = Rng::new(13);
    let mut worst: f64 = 0.0;
    let mut n = 0;
    while n < 300 {
        let r = rng.range(5.0, 20.0);
        let p = DVec3::new(
            rng.range(-60.0, -25.0),
            rng.range(-10.0, 10.0),
            rng.range(-30.0, 30.0),
        );
        let q = DVec3::new(
            rng.range(25.0, 60.0),
            rng.range(-10.0, 10.0),
            rng.range(-30.0, 30.0),
        );
        for shape in [
            Shape::Sphere { radius_mm: r },
            Shape::Cylinder {
                radius_mm: r,
                half_length_mm: 1000.0,
            },
            Shape::Ellipsoid {
                radii_mm: DVec3::splat(r),
            },
        ] {
            let closed = match shape {
                Shape::Cylinder { .. } => cylinder::wrap(r, 1000.0, p, q, DVec3::X),
                _ => sphere::wrap(r, p, q, DVec3::X),
            };
            // (Either side: the iterative method is started near it.)
            let Ok(Some(c)) = closed else { continue };
            if c.length_mm < 1.0 {
                continue;
            }
            let it = shoot(shape, p, q, rough(&shape, &c));
            let d = (it.start_local_mm - c.start_local_mm)
                .length()
                .max((it.end_local_mm - c.end_local_mm).length());
            let dl = (length(p, &it, q) - length(p, &c, q)).abs();
            let tol = if matches!(shape, Shape::Ellipsoid { .. }) {
                1e-6
            } else {
                AGREE_MM
            };
            assert!(
                d < tol && dl < tol,
                "{shape:?}: points {d} mm, length {dl} mm"
            );
            if !matches!(shape, Shape::Ellipsoid { .. }) {
                worst = worst.max(d).max(dl);
            }
            n += 1;
        }
    }
    println!("iterative vs closed form: worst {worst:.2e} mm over {n} paths");
}

/// The tangent points from `p` (in the x–z plane) to the ellipse
/// x²/a² + z²/c² = 1: the polar line p·A·x = 1 meets the ellipse.
fn ellipse_tangents(a: f64, c: f64, p: DVec3) -> [DVec3; 2] {
    // Parametrise x = (a cos t, 0, c sin t): (p.x/a) cos t + (p.z/c) sin t = 1.
    let (u, v) = (p.x / a, p.z / c);
    let rho = (u * u + v * v).sqrt();
    let phi = v.atan2(u);
    let d = (1.0 / rho).acos();
    [phi + d, phi - d].map(|t| DVec3::new(a * t.cos(), 0.0, c * t.sin()))
}

fn ellipse_arc(a: f64, c: f64, t0: f64, t1: f64) -> f64 {
    // Composite Simpson on the speed |x'(t)|.
    let n = 20_000;
    let h = (t1 - t0) / n as f64;
    let f = |t: f64| ((a * t.sin()).powi(2) + (c * t.cos()).powi(2)).sqrt();
    let mut s = f(t0) + f(t1);
    for k in 1..n {
        s += f(t0 + k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
    }
    (s * h / 3.0).abs()
}

#[test]
fn ellipsoid_path_in_a_principal_plane_matches_the_ellipse() {
    // p and q in the x–z plane: by symmetry the path stays there and is the
    // tangent–arc–tangent path round the ellipse x²/a² + z²/c² = 1.
    let (a, b, c) = (12.0, 20.0, 30.0);
    let shape = Shape::Ellipsoid {
        radii_mm: DVec3::new(a, b, c),
    };
    let mut rng = Rng::new(14);
    for _ in 0..40 {
        let p = DVec3::new(rng.range(2.0, 10.0), 0.0, rng.range(-70.0, -45.0));
        let q = DVec3::new(rng.range(2.0, 10.0), 0.0, rng.range(45.0, 70.0));
        assert!(clearance::segment(&shape, p, q) < 0.0);
        let guess = cold_start(&[placed(shape, DAffine3::IDENTITY)], p, q, &[DVec3::X]);
        let it = shoot(shape, p, q, guess[0]);
        // Exact: the tangent points on the +x side.
        let tp = ellipse_tangents(a, c, p)
            .into_iter()
            .max_by(|u, v| u.x.total_cmp(&v.x))
            .expect("two");
        let tq = ellipse_tangents(a, c, q)
            .into_iter()
            .max_by(|u, v| u.x.total_cmp(&v.x))
            .expect("two");
        let t0 = (tp.z / c).atan2(tp.x / a);
        let t1 = (tq.z / c).atan2(tq.x / a);
        let exact = (tp - p).length() + ellipse_arc(a, c, t0, t1) + (q - tq).length();
        assert!(
            (it.start_local_mm - tp).length() < 1e-6,
            "start {} vs {tp}",
            it.start_local_mm
        );
        assert!(
            (it.end_local_mm - tq).length() < 1e-6,
            "end {} vs {tq}",
            it.end_local_mm
        );
        assert!(
            (length(p, &it, q) - exact).abs() < 1e-6,
            "{} vs {exact}",
            length(p, &it, q)
        );
    }
}

#[test]
fn two_spheres_in_a_row_match_the_planar_belt() {
    // Two equal spheres on the x-axis; p and q low on either side: the path
    // goes over both tops with a straight leg at height r between them.
    let r = 10.0;
    let (c1, c2) = (DVec3::new(-30.0, 0.0, 0.0), DVec3::new(30.0, 0.0, 0.0));
    let chain = [
        placed(
            Shape::Sphere { radius_mm: r },
            DAffine3::from_translation(c1),
        ),
        placed(
            Shape::Sphere { radius_mm: r },
            DAffine3::from_translation(c2),
        ),
    ];
    let p = DVec3::new(-60.0, 5.0, 0.0);
    let q = DVec3::new(60.0, 5.0, 0.0);
    let side = [DVec3::Y, DVec3::Y];
    let g = shooting::solve(&chain, p, q, &cold_start(&chain, p, q, &side)).expect("converges");
    // Exact: tangent from p to circle 1 on top, arc to its top (−30, 10).
    let pl = p - c1;
    let d = pl.length();
    let a1 = (r / d).acos();
    let e1 = pl / d;
    let e2 = DVec3::Z.cross(e1) * -1.0; // clockwise over the top
    let t1 = c1 + (e1 * a1.cos() + e2 * a1.sin()) * r;
    let top1 = c1 + DVec3::Y * r;
    let top2 = c2 + DVec3::Y * r;
    assert!((chain[0].world_from_surface.transform_point3(g[0].start) - t1).length() < AGREE_MM);
    let (end1, _) = geodesic::walk(&chain[0].shape, g[0].start, g[0].dir, g[0].length_mm);
    assert!((chain[0].world_from_surface.transform_point3(end1) - top1).length() < AGREE_MM);
    assert!((chain[1].world_from_surface.transform_point3(g[1].start) - top2).length() < AGREE_MM);
    let arc1 = r * (t1 - c1).angle_between(top1 - c1);
    assert!(
        (g[0].length_mm - arc1).abs() < AGREE_MM,
        "{} vs {arc1}",
        g[0].length_mm
    );
    assert!((g[0].length_mm - g[1].length_mm).abs() < AGREE_MM);
}

#[test]
fn geodesic_walk_stays_on_the_surface() {
    let shapes = [
        Shape::Sphere { radius_mm: 9.0 },
        Shape::Cylinder {
            radius_mm: 9.0,
            half_length_mm: 100.0,
        },
        Shape::Ellipsoid {
            radii_mm: DVec3::new(9.0, 14.0, 22.0),
        },
    ];
    let mut rng = Rng::new(15);
    for shape in shapes {
        for _ in 0..50 {
            let dir = DVec3::new(
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
            );
            let x = shape.project_along(
                DVec3::ZERO + dir.with_z(dir.z * 0.1),
                dir.normalize_or_zero(),
            );
            let n = shape.normal(x);
            let t = n.any_orthonormal_vector();
            let (y, w) = geodesic::walk(&shape, x, t, rng.range(0.0, 40.0));
            assert!(
                shape.level(y).abs() < 1e-9,
                "{shape:?}: F = {}",
                shape.level(y)
            );
            assert!(w.dot(shape.normal(y)).abs() < 1e-9);
            assert!((w.length() - 1.0).abs() < 1e-9);
        }
    }
}

#[test]
fn a_line_swept_through_the_centre_stays_on_its_side_without_jumps() {
    // The unconstrained shortest path flips sides when the straight line
    // crosses the centre; with the side fixed, length and its derivative
    // stay continuous all the way through and out of the other side. (On a
    // sphere the side acts within the plane of the end points and the
    // centre, so the sweep keeps `side` in that plane.)
    let r = 10.0;
    for shape in ["sphere", "cylinder"] {
        let dz = if shape == "sphere" { 0.0 } else { 8.0 };
        let mut last: Option<(f64, f64)> = None;
        let n = 4000;
        for k in 0..=n {
            let y = -20.0 + 40.0 * k as f64 / n as f64;
            let p = DVec3::new(-40.0, y, -dz);
            let q = DVec3::new(40.0, y, dz);
            let c = match shape {
                "sphere" => sphere::wrap(r, p, q, DVec3::Y),
                _ => cylinder::wrap(r, 500.0, p, q, DVec3::Y),
            }
            .expect("ends outside");
            let len = c.map_or((q - p).length(), |c| length(p, &c, q));
            if y < 10.0 {
                assert!(c.is_some(), "{shape}: a line at y = {y} must wrap round +y");
            }
            if let Some(c) = c {
                assert!(
                    c.start_local_mm.y > -1e-9 && c.end_local_mm.y > -1e-9,
                    "{shape}: wrong side at y = {y}"
                );
            }
            if let Some((l0, d0)) = last {
                let h = 40.0 / n as f64;
                let d = (len - l0) / h;
                assert!((len - l0).abs() < 0.05, "{shape}: length jumps at y = {y}");
                if k > 1 {
                    assert!(
                        (d - d0).abs() < 0.05,
                        "{shape}: dL/dy jumps at y = {y}: {d0} → {d}"
                    );
                }
                last = Some((len, d));
            } else {
                last = Some((len, 0.0));
            }
        }
    }
}
