//! The wrapped path against an independent minimiser (issue 12 §6;
//! `common/oracle.rs`): over thousands of seeded cases on spheres,
//! cylinders and ellipsoids of every proportion, both ways round, and over
//! random poses of the model (its three surfaces, both sides, and a
//! thorax-fixed ellipsoid), the path neckload takes is a stationary path
//! of the length and no path on the muscle's side that the minimiser finds
//! is shorter.

mod common;
#[path = "common/oracle.rs"]
mod oracle;

use common::Rng;
use glam::{DAffine3, DVec3};
use neckload::core::kinematics::{Kinematics, Pose};
use neckload::core::model::{Model, MuscleId};
use neckload::core::wrap::path::{muscle_path, shortest, PathCache};
use neckload::core::wrap::shooting::Placed;
use neckload::core::wrap::{cylinder, geodesic, sphere, world_from_surface, Arc, PathMode, Shape};
use oracle::Mode;

/// Largest |oracle − neckload| for neckload's own path (mm): it is a
/// stationary path of the length. (The oracle's own error, after
/// Richardson's extrapolation with at most 320 segments, reaches a few
/// 1e-5 mm on arcs over 100 mm round a 12 mm semi-axis.)
const STATIONARY_MM: f64 = 1e-4;
/// How much longer than the shortest the oracle finds on the muscle's side
/// neckload's path may be (mm; the issue asked for < 1e-3).
const SHORTEST_MM: f64 = 1e-4;

fn random_dir(rng: &mut Rng) -> DVec3 {
    loop {
        let v = DVec3::new(
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
            rng.range(-1.0, 1.0),
        );
        if v.length() > 0.1 && v.length() < 1.0 {
            return v.normalize_or_zero();
        }
    }
}

fn total(p: DVec3, c: &Arc, q: DVec3) -> f64 {
    (c.start_local_mm - p).length() + c.length_mm + (q - c.end_local_mm).length()
}

/// The semi-axes of a sphere or ellipsoid (scaling them to the unit sphere).
fn radii(shape: &Shape) -> Option<DVec3> {
    match *shape {
        Shape::Sphere { radius_mm } => Some(DVec3::splat(radius_mm)),
        Shape::Ellipsoid { radii_mm } => Some(radii_mm),
        Shape::Cylinder { .. } => None,
    }
}

/// The side's reference path and whether `side` sends it the long way
/// round: for a sphere or ellipsoid the great circle of the unit sphere it
/// scales to (mapped back), for a cylinder its closed form.
fn reference(shape: &Shape, p: DVec3, q: DVec3, side: DVec3) -> Option<(Vec<DVec3>, bool)> {
    let nearest = |a: DVec3, b: DVec3| {
        let d = b - a;
        a + d * (-a.dot(d) / d.length_squared()).clamp(0.0, 1.0)
    };
    match (*shape, radii(shape)) {
        (_, Some(r)) => {
            let (ps, qs) = (p / r, q / r);
            let c = sphere::wrap(1.0, ps, qs, side / r).ok().flatten()?;
            let short = sphere::wrap(1.0, ps, qs, nearest(ps, qs)).ok().flatten();
            let long = short.is_none_or(|s| s.length_mm < c.length_mm - 1e-9);
            let unit = Shape::Sphere { radius_mm: 1.0 };
            let pts = geodesic::trace(&unit, c.start_local_mm, c.start_dir, c.length_mm, 64);
            Some((pts.into_iter().map(|x| x * r).collect(), long))
        }
        (Shape::Cylinder { radius_mm, .. }, None) => {
            let c = cylinder::wrap(radius_mm, f64::INFINITY, p, q, side)
                .ok()
                .flatten()?;
            let near = nearest(p.with_z(0.0), q.with_z(0.0));
            let short = cylinder::wrap(radius_mm, f64::INFINITY, p, q, near)
                .ok()
                .flatten();
            let long = short.is_none_or(|s| s.length_mm < c.length_mm - 1e-9);
            let pts = geodesic::trace(shape, c.start_local_mm, c.start_dir, c.length_mm, 64);
            Some((pts, long))
        }
        _ => None,
    }
}

/// `pts` bent by up to `amp_mm` across the path (a half sine), put back on
/// the surface by the oracle's start.
fn bent(shape: &Shape, pts: &[DVec3], amp_mm: f64) -> Vec<DVec3> {
    let n = pts.len() - 1;
    (0..=n)
        .map(|i| {
            let t = if i < n {
                pts[i + 1] - pts[i]
            } else {
                pts[i] - pts[i - 1]
            };
            let across = shape.normal(pts[i]).cross(t).normalize_or_zero();
            let s = (std::f64::consts::PI * i as f64 / n as f64).sin();
            pts[i] + across * (amp_mm * s)
        })
        .collect()
}

/// What the oracle says of one wrapped path.
#[derive(Debug, Clone, Copy)]
struct Verdict {
    /// |oracle from neckload's path − neckload's length| (mm), or `None`
    /// if the oracle did not settle there (a long way round an ellipsoid
    /// whose stationary path is nearly degenerate, where the polyline's
    /// Newton iteration stalls).
    stationary_mm: Option<f64>,
    /// neckload's length − the shortest on-side path the oracle found, mm.
    longer_mm: f64,
    long_way: bool,
}

/// Oracle paths at most this gradient count as converged.
const CONVERGED: f64 = 1e-8;

/// The oracle's paths from the side's reference: minimised (the short way)
/// and stationary (either way), and from `ours` bent, minimised.
fn oracle_paths(
    shape: &Shape,
    p: DVec3,
    q: DVec3,
    reference: &[DVec3],
    long_way: bool,
    ours: Option<&[DVec3]>,
    n: usize,
) -> Vec<oracle::Minimum> {
    let mut found = vec![oracle::shortest(
        shape,
        p,
        q,
        reference,
        n,
        Mode::Stationary,
    )];
    if !long_way {
        // The long way round is a saddle, which a minimiser leaves.
        let size = radii(shape).map_or(10.0, |r| r.min_element());
        found.push(oracle::shortest(shape, p, q, reference, n, Mode::Minimise));
        if let Some(ours) = ours {
            let start = bent(shape, ours, 0.05 * size);
            found.push(oracle::shortest(shape, p, q, &start, n, Mode::Minimise));
        }
    }
    found
}

/// The shortest converged oracle path on the side of `reference`.
fn shortest_on_side(shape: &Shape, reference: &[DVec3], found: &[oracle::Minimum]) -> Option<f64> {
    let mid = |pts: &[DVec3]| shape.normal(pts[pts.len() / 2]);
    found
        .iter()
        .filter(|m| m.gradient < CONVERGED && mid(&m.points).dot(mid(reference)) > 0.0)
        .map(|m| m.length_mm)
        .reduce(f64::min)
}

fn segments(arc_mm: f64) -> usize {
    ((arc_mm.max(1.0) / 0.5).ceil() as usize).clamp(16, 160)
}

/// The oracle's verdict on the path `arc` from `p` to `q` over `shape` on
/// `side` (all in the surface's frame); `None` if the side has no wrapped
/// reference (nothing to compare).
fn verdict(shape: &Shape, p: DVec3, q: DVec3, side: DVec3, arc: &Arc) -> Option<Verdict> {
    let (reference, long_way) = reference(shape, p, q, side)?;
    let ours = total(p, arc, q);
    let ours_pts = geodesic::trace(shape, arc.start_local_mm, arc.start_dir, arc.length_mm, 64);
    let n = segments(arc.length_mm);
    let stationary = oracle::shortest(shape, p, q, &ours_pts, n, Mode::Stationary);
    let found = oracle_paths(shape, p, q, &reference, long_way, Some(&ours_pts), n);
    let best = shortest_on_side(shape, &reference, &found);
    Some(Verdict {
        stationary_mm: (stationary.gradient < CONVERGED)
            .then(|| (stationary.length_mm - ours).abs()),
        longer_mm: best.map_or(0.0, |b| ours - b),
        long_way,
    })
}

/// Whether the oracle finds a path on the side where neckload found none.
fn missed(shape: &Shape, p: DVec3, q: DVec3, side: DVec3) -> Option<bool> {
    let (reference, long_way) = reference(shape, p, q, side)?;
    let n = segments(reference.windows(2).map(|w| (w[1] - w[0]).length()).sum());
    let found = oracle_paths(shape, p, q, &reference, long_way, None, n);
    shortest_on_side(shape, &reference, &found).map(|_| long_way)
}

/// Worst verdicts by class (short way, long way), printed as one line.
#[derive(Debug, Default)]
struct Tally {
    counts: [usize; 2],
    unverified: [usize; 2],
    missed: [usize; 2],
    stationary_mm: f64,
    longer_mm: f64,
}

impl Tally {
    fn add(&mut self, v: Verdict, what: &str) {
        let class = usize::from(v.long_way);
        self.counts[class] += 1;
        match v.stationary_mm {
            Some(d) => {
                self.stationary_mm = self.stationary_mm.max(d);
                assert!(d < STATIONARY_MM, "{what}: not stationary by {d:.2e} mm");
            }
            None => self.unverified[class] += 1,
        }
        self.longer_mm = self.longer_mm.max(v.longer_mm);
        assert!(
            v.longer_mm < SHORTEST_MM,
            "{what}: {:.2e} mm longer than the oracle's path",
            v.longer_mm
        );
    }

    fn print(&self, name: &str) {
        println!(
            "{name}: {} short way, {} long way round ({} and {} the oracle did not settle at, {} and {} where only the oracle found a path); worst |oracle − ours| at our path {:.1e} mm, ours longer than the oracle's by at most {:.1e} mm",
            self.counts[0],
            self.counts[1],
            self.unverified[0],
            self.unverified[1],
            self.missed[0],
            self.missed[1],
            self.stationary_mm,
            self.longer_mm
        );
    }

    /// The short way round is always verified and never missed; the long
    /// way round an ellipsoid at most rarely unverified.
    fn assert_sound(&self, name: &str) {
        assert_eq!(self.unverified[0], 0, "{name}");
        assert_eq!(self.missed[0], 0, "{name}");
        let long = self.counts[1].max(1) as f64;
        assert!(
            (self.unverified[1] + self.missed[1]) as f64 <= 0.02 * long,
            "{name}: {self:?}"
        );
    }
}

/// A random surface and two points outside it, in its frame.
fn random_case(rng: &mut Rng, kind: usize) -> (Shape, DVec3, DVec3) {
    match kind {
        0 => {
            let r = rng.range(5.0, 30.0);
            let pt = |rng: &mut Rng| random_dir(rng) * r * rng.range(1.1, 4.0);
            (Shape::Sphere { radius_mm: r }, pt(rng), pt(rng))
        }
        1 => {
            let r = rng.range(5.0, 20.0);
            let pt = |rng: &mut Rng| {
                let a = rng.range(0.0, std::f64::consts::TAU);
                let rho = r * rng.range(1.1, 4.0);
                DVec3::new(rho * a.cos(), rho * a.sin(), rng.range(-60.0, 60.0))
            };
            let shape = Shape::Cylinder {
                radius_mm: r,
                half_length_mm: 1e4,
            };
            (shape, pt(rng), pt(rng))
        }
        _ => {
            let r = DVec3::new(
                rng.range(10.0, 50.0),
                rng.range(10.0, 50.0),
                rng.range(10.0, 50.0),
            );
            let pt = |rng: &mut Rng| {
                let d = random_dir(rng);
                d * (rng.range(1.1, 3.0) / (d / r).length())
            };
            (Shape::Ellipsoid { radii_mm: r }, pt(rng), pt(rng))
        }
    }
}

/// neckload's path over one surface in its own frame: the closed forms,
/// and for an ellipsoid the shooting from every start.
fn ours(shape: &Shape, p: DVec3, q: DVec3, side: DVec3) -> Option<Arc> {
    match *shape {
        Shape::Sphere { radius_mm } => sphere::wrap(radius_mm, p, q, side).ok().flatten(),
        Shape::Cylinder {
            radius_mm,
            half_length_mm,
        } => cylinder::wrap(radius_mm, half_length_mm, p, q, side)
            .ok()
            .flatten(),
        Shape::Ellipsoid { radii_mm } => {
            // Engaged as the model decides: the scaled sphere wraps.
            sphere::wrap(1.0, p / radii_mm, q / radii_mm, side / radii_mm)
                .ok()
                .flatten()?;
            let chain = [Placed {
                shape: *shape,
                world_from_surface: DAffine3::IDENTITY,
            }];
            let g = shortest(&chain, p, q, &[side], None).ok()?;
            Some(g[0].arc(shape)).filter(|c| c.length_mm > 0.0)
        }
    }
}

#[test]
fn every_shape_both_ways_round_is_the_shortest_path_on_its_side() {
    let mut rng = Rng::new(0x0612);
    let mut tallies: [Tally; 3] = Default::default();
    let mut case = 0;
    while tallies
        .iter()
        .map(|t| t.counts[0] + t.counts[1])
        .sum::<usize>()
        < 3000
    {
        case += 1;
        let kind = case % 3;
        let (shape, p, q) = random_case(&mut rng, kind);
        // Half the sides bend the way the straight line passes, half anywhere.
        let r = radii(&shape).unwrap_or(DVec3::ONE);
        let d = q / r - p / r;
        let near = p / r + d * (-(p / r).dot(d) / d.length_squared()).clamp(0.0, 1.0);
        let side = if case % 2 == 0 {
            random_dir(&mut rng)
        } else {
            ((near.normalize_or_zero() + random_dir(&mut rng) * 0.5) * r).normalize_or_zero()
        };
        let Some(arc) = ours(&shape, p, q, side) else {
            if let Some(long) = missed(&shape, p, q, side) {
                tallies[kind].missed[usize::from(long)] += 1;
            }
            continue;
        };
        if let Some(v) = verdict(&shape, p, q, side, &arc) {
            tallies[kind].add(
                v,
                &format!("case {case}: {shape:?} p {p} q {q} side {side}"),
            );
        }
    }
    for (t, name) in tallies.iter().zip(["spheres", "cylinders", "ellipsoids"]) {
        t.print(name);
        t.assert_sound(name);
        assert!(t.counts[0] > 100, "{name}: {:?}", t.counts);
    }
    assert!(
        tallies[2].counts[1] > 50,
        "ellipsoids the long way: {:?}",
        tallies[2].counts
    );
}

/// The model with its occiput ellipsoid fixed to the thorax instead, larger
/// and turned, so that the trapezius lines sweep over a fixed ellipsoid.
fn thorax_fixed() -> Model {
    let text = neckload::core::model::BUILTIN_MODEL_TOML.replace(
        "body = \"C0\"\nshape = \"ellipsoid\"\nradii_mm = [30.0, 45.0, 25.0]\ncentre_mm = [-15.0, 0.0, 165.0]\naxis = [0.0, 0.0, 1.0]",
        "body = \"thorax\"\nshape = \"ellipsoid\"\nradii_mm = [22.0, 38.0, 55.0]\ncentre_mm = [-18.0, 0.0, 85.0]\naxis = [0.25, 0.0, 0.968]",
    );
    assert_ne!(text, neckload::core::model::BUILTIN_MODEL_TOML);
    Model::from_toml(&text, "thorax-fixed").expect("valid")
}

/// Each wrapped path of the model's wrapping muscles at `poses` (one path
/// cache through them all, so warm starts come from a random other pose).
fn model_paths(model: &Model, poses: &[Pose], tallies: &mut [Tally; 3]) {
    let mut cache = PathCache::default();
    let wrapping: Vec<MuscleId> = (0..model.muscles.len())
        .map(MuscleId)
        .filter(|&mi| !model.muscles[mi].wraps.is_empty())
        .collect();
    for (k, &pose) in poses.iter().enumerate() {
        let Ok(kin) = Kinematics::new(model, pose) else {
            continue;
        };
        for &mi in &wrapping {
            let m = &model.muscles[mi];
            let Ok(path) = muscle_path(model, &kin, mi, PathMode::Wrapped, &mut cache) else {
                continue;
            };
            let [w] = &path.wraps[..] else {
                continue;
            };
            let s = &model.surfaces[w.surface];
            let from = world_from_surface(&kin.world_from_body[s.body], s).inverse();
            let (p, q) = (
                from.transform_point3(path.corners_mm[0]),
                from.transform_point3(path.corners_mm[3]),
            );
            let side = m.wraps[0].side;
            if w.arc.on_edge || w.arc.length_mm <= 0.0 {
                continue;
            }
            let kind = match s.shape {
                Shape::Sphere { .. } => 0,
                Shape::Cylinder { .. } => 1,
                Shape::Ellipsoid { .. } => 2,
            };
            if let Some(v) = verdict(&s.shape, p, q, side, &w.arc) {
                tallies[kind].add(v, &format!("{} at pose {k} {pose:?}", m.name));
            }
        }
    }
}

#[test]
fn the_models_paths_are_the_shortest_on_their_side_at_random_poses() {
    let mut rng = Rng::new(0x0613);
    for (model, name) in [
        (common::wrapped(), "built-in"),
        (thorax_fixed(), "thorax-fixed ellipsoid"),
    ] {
        let poses: Vec<Pose> = (0..1500).map(|_| rng.pose(&model)).collect();
        let mut tallies: [Tally; 3] = Default::default();
        model_paths(&model, &poses, &mut tallies);
        for (t, shape) in tallies.iter().zip(["sphere", "cylinder", "ellipsoid"]) {
            let name = format!("{name} model, {shape}");
            t.print(&name);
            t.assert_sound(&name);
        }
        assert!(
            tallies[2].counts[0] > 100,
            "{name}: {:?}",
            tallies[2].counts
        );
    }
}
