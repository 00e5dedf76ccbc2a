//! Wrapped muscle paths in the built-in model: no path enters its
//! surfaces, lengths and moment arms are continuous, warm and cold starts
//! agree, the statics stay in equilibrium, and straight paths are unchanged.

mod common;

use common::{straight, wrapped, Rng, FORCE_TOL_N, MOMENT_TOL_NMM};
use glam::DVec3;
use neckload::core::wrap::path::{muscle_path, PathCache};
use neckload::core::wrap::{clearance, world_from_surface, PathMode};
use neckload::core::{Angle, Kinematics, Loads, Model, Pose, Solution};

/// The bounds.
const PENETRATION_TOL_MM: f64 = 1e-6;
const MOMENT_ARM_JUMP_MM: f64 = 0.5;
const SWEEP_STEP_DEG: f64 = 0.05;

/// The smallest clearance of any straight leg of muscle `mi`'s path from any
/// of its surfaces, mm (∞ if it has none).
fn worst_clearance(m: &Model, kin: &Kinematics, mi: usize, cache: &mut PathCache) -> f64 {
    let path = muscle_path(
        m,
        kin,
        neckload::core::ids::MuscleId(mi),
        PathMode::Wrapped,
        cache,
    )
    .expect("a path");
    let mut worst = f64::INFINITY;
    for w in &m.muscles[mi].wraps {
        let s = &m.surfaces[w.surface];
        let inv = world_from_surface(&kin.world_from_body[s.body], s).inverse();
        for leg in path.corners_mm.chunks_exact(2) {
            let (a, b) = (inv.transform_point3(leg[0]), inv.transform_point3(leg[1]));
            worst = worst.min(clearance::segment(&s.shape, a, b));
        }
    }
    worst
}

fn grid(m: &Model, n: [usize; 3]) -> Vec<Pose> {
    let vals = |a: Angle, k: usize| {
        let r = m.range(a);
        (0..k)
            .map(move |i| r.min_deg + (r.max_deg - r.min_deg) * i as f64 / (k - 1) as f64)
            .collect::<Vec<f64>>()
    };
    let mut out = Vec::new();
    for b in vals(Angle::Beta, n[0]) {
        for a in vals(Angle::Alpha, n[1]) {
            for g in vals(Angle::Gamma, n[2]) {
                out.push(Pose::from_deg(b, a, g));
            }
        }
    }
    out
}

#[test]
fn the_model_has_every_kind_of_surface_and_they_are_used() {
    let m = wrapped();
    let kinds: Vec<&str> = m.surfaces.iter().map(|s| s.shape.kind_name()).collect();
    for k in ["sphere", "cylinder", "ellipsoid"] {
        assert!(kinds.contains(&k), "no {k} in {kinds:?}");
    }
    assert_eq!(straight().defaults.paths, PathMode::Paper);
    assert_eq!(
        Model::builtin().expect("model").defaults.paths,
        PathMode::Wrapped
    );
}

#[test]
fn no_path_enters_its_surfaces_anywhere_on_a_grid() {
    let m = wrapped();
    let mut cache = PathCache::default();
    let mut wrapped_paths = vec![0usize; m.surfaces.len()];
    let mut edges = 0;
    let mut worst = f64::INFINITY;
    // Range of the contacts along each surface's z-axis, mm.
    let mut axial = vec![(f64::INFINITY, f64::NEG_INFINITY); m.surfaces.len()];
    let poses = grid(&m, [14, 12, 15]);
    for pose in &poses {
        let kin = Kinematics::new(&m, *pose).expect("in range");
        for mi in 0..m.muscles.len() {
            if m.muscles[mi].wraps.is_empty() {
                continue;
            }
            let c = worst_clearance(&m, &kin, mi, &mut cache);
            assert!(
                c >= -PENETRATION_TOL_MM,
                "{} enters a surface by {c} mm at {pose:?}",
                m.muscles[mi].name
            );
            worst = worst.min(c);
            let path = muscle_path(
                &m,
                &kin,
                neckload::core::ids::MuscleId(mi),
                PathMode::Wrapped,
                &mut cache,
            )
            .expect("path");
            for w in &path.wraps {
                let zs = [w.arc.start_local_mm.z, w.arc.end_local_mm.z];
                axial[w.surface].0 = axial[w.surface].0.min(zs[0].min(zs[1]));
                axial[w.surface].1 = axial[w.surface].1.max(zs[0].max(zs[1]));
                wrapped_paths[w.surface] += 1;
                edges += usize::from(w.arc.on_edge);
            }
        }
    }
    println!(
        "{} poses: smallest clearance {worst:.2e} mm; wrapped paths per surface {:?}; edge contacts {edges}",
        poses.len(),
        m.surfaces.iter().map(|s| &s.name).zip(&wrapped_paths).collect::<Vec<_>>()
    );
    println!("contacts along each surface's axis (mm): {axial:?}");
    assert!(
        wrapped_paths.iter().all(|&n| n > 0),
        "a surface is never used: {wrapped_paths:?}"
    );
}

/// Length (mm) of every muscle along a sweep of `angle` at 0.05° steps.
fn sweep_lengths(m: &Model, angle: Angle, base: Pose) -> (Vec<f64>, Vec<Vec<f64>>, Vec<Vec<bool>>) {
    let r = m.range(angle);
    let n = ((r.max_deg - r.min_deg) / SWEEP_STEP_DEG).round() as usize;
    let mut cache = PathCache::default();
    let mut xs = Vec::with_capacity(n + 1);
    let mut lens = vec![Vec::with_capacity(n + 1); m.muscles.len()];
    let mut wraps = vec![Vec::with_capacity(n + 1); m.muscles.len()];
    for k in 0..=n {
        let deg = (r.min_deg + k as f64 * SWEEP_STEP_DEG).min(r.max_deg);
        let pose = base.with(angle, deg.to_radians());
        let kin = Kinematics::new(m, pose).expect("in range");
        xs.push(deg);
        for mi in 0..m.muscles.len() {
            let p = muscle_path(
                m,
                &kin,
                neckload::core::ids::MuscleId(mi),
                m.defaults.paths,
                &mut cache,
            )
            .expect("path");
            lens[mi].push(p.length_mm);
            wraps[mi].push(p.is_wrapped());
        }
    }
    (xs, lens, wraps)
}

#[test]
fn lengths_and_moment_arms_have_no_jumps_along_every_sweep() {
    let m = wrapped();
    let straight = straight();
    let h = SWEEP_STEP_DEG.to_radians();
    let bases = [
        Pose::NEUTRAL,
        Pose::from_deg(20.0, 10.0, 0.0),
        Pose::from_deg(-30.0, 0.0, 30.0),
    ];
    for base in bases {
        for angle in Angle::ALL {
            let (xs, lens, wraps) = sweep_lengths(&m, angle, base);
            let (_, plain, _) = sweep_lengths(&straight, angle, base);
            // The coupling laws are piecewise linear: at their breakpoints
            // (β = 0°, 8°) every moment arm, straight or wrapped, has a kink.
            let kinks: Vec<f64> = m
                .couplings
                .iter()
                .filter(|c| c.driver == angle)
                .flat_map(|c| c.pieces.iter().skip(1).map(|s| s.from))
                .collect();
            let near_kink = |x: f64| kinks.iter().any(|k| (x - k).abs() < 2.5 * SWEEP_STEP_DEG);
            for mi in 0..m.muscles.len() {
                let l = &lens[mi];
                // Moment arm −dL/dθ by central differences, mm.
                let arm: Vec<f64> = (1..l.len() - 1)
                    .map(|k| -(l[k + 1] - l[k - 1]) / (2.0 * h))
                    .collect();
                for k in 1..l.len() {
                    assert!(
                        (l[k] - l[k - 1]).abs() < 0.2,
                        "{} length jumps at {}° {}",
                        m.muscles[mi].name,
                        xs[k],
                        angle.name()
                    );
                }
                let mut largest: f64 = 0.0;
                for k in 1..arm.len() {
                    if near_kink(xs[k + 1]) {
                        continue;
                    }
                    let d = (arm[k] - arm[k - 1]).abs();
                    largest = largest.max(d);
                    assert!(
                        d < MOMENT_ARM_JUMP_MM,
                        "{}: moment arm about {} jumps by {d:.3} mm at {:.2}° (base {base:?})",
                        m.muscles[mi].name,
                        angle.name(),
                        xs[k + 1]
                    );
                }
                // Where wrapping engages, report it and how far the wrapped
                // path is from the straight line.
                let on: Vec<f64> = xs
                    .iter()
                    .zip(&wraps[mi])
                    .filter(|(_, w)| **w)
                    .map(|(x, _)| *x)
                    .collect();
                if let (Some(a), Some(b)) = (on.first(), on.last()) {
                    let extra = l
                        .iter()
                        .zip(&plain[mi])
                        .map(|(w, p)| w - p)
                        .fold(0.0, f64::max);
                    println!(
                        "{:6} {} sweep (base β {:.0} α {:.0} γ {:.0}): wraps {a:.2}…{b:.2}°, up to {extra:.3} mm longer than straight, largest moment-arm step {largest:.4} mm",
                        m.muscles[mi].name,
                        angle.symbol(),
                        base.beta_rad.to_degrees(),
                        base.alpha_rad.to_degrees(),
                        base.gamma_rad.to_degrees()
                    );
                }
                // A wrapped path is never shorter than the straight line.
                for (w, p) in l.iter().zip(&plain[mi]) {
                    assert!(w >= &(p - 1e-9));
                }
            }
        }
    }
}

#[test]
fn warm_and_cold_starts_give_the_same_paths() {
    let m = wrapped();
    let mut warm = PathCache::default();
    let mut worst: f64 = 0.0;
    let r = m.range(Angle::Gamma);
    let mut g = r.min_deg;
    while g <= r.max_deg {
        let kin = Kinematics::new(&m, Pose::from_deg(10.0, 5.0, g)).expect("in range");
        for mi in 0..m.muscles.len() {
            let a = muscle_path(
                &m,
                &kin,
                neckload::core::ids::MuscleId(mi),
                PathMode::Wrapped,
                &mut warm,
            )
            .expect("warm");
            let b = muscle_path(
                &m,
                &kin,
                neckload::core::ids::MuscleId(mi),
                PathMode::Wrapped,
                &mut PathCache::default(),
            )
            .expect("cold");
            assert_eq!(a.corners_mm.len(), b.corners_mm.len());
            for (x, y) in a.corners_mm.iter().zip(&b.corners_mm) {
                worst = worst.max(x.distance(*y));
            }
        }
        g += 0.5;
    }
    assert!(worst < 1e-9, "warm and cold differ by {worst} mm");
}

#[test]
fn equilibrium_holds_with_wrapping_where_paths_bend() {
    let m = wrapped();
    let mut rng = Rng::new(77);
    let mut bent = 0;
    for _ in 0..3000 {
        // Mostly rotated poses, where the surfaces are used.
        let mut pose = rng.pose(&m);
        if rng.below(2) == 0 {
            pose.gamma_rad =
                rng.range(35.0, 98.0).to_radians() * if rng.below(2) == 0 { 1.0 } else { -1.0 };
        }
        let s = Solution::solve(&m, pose, rng.loads()).expect("valid");
        let any_bent = s.paths.iter().any(|p| p.is_wrapped());
        for (si, st) in s.steps.iter().enumerate() {
            if st.is_none() {
                continue;
            }
            let (f, mo) = s.residual(&m, si);
            assert!(
                f.length() < FORCE_TOL_N && mo.length() < MOMENT_TOL_NMM,
                "{f} {mo} at {pose:?}"
            );
        }
        // Wrapping forces are internal: on all bodies plus the ground they
        // cancel for every muscle.
        for (mi, p) in s.paths.iter().enumerate() {
            let sum: DVec3 = p.pulls.iter().map(|u| u.dir).sum::<DVec3>() * s.muscle_n[mi];
            assert!(sum.length() < 1e-9, "{}", m.muscles[mi].name);
        }
        bent += usize::from(any_bent && s.is_ok());
    }
    assert!(bent > 500, "only {bent} solved poses with a wrapped path");
}

#[test]
fn where_nothing_wraps_the_wrapped_model_gives_the_paper_result() {
    let (w, p) = (wrapped(), straight());
    let mut rng = Rng::new(5);
    let mut same = 0;
    for _ in 0..500 {
        let pose = rng.pose(&w);
        let loads = Loads::default_for(&w);
        let sw = Solution::solve(&w, pose, loads).expect("valid");
        if sw.paths.iter().any(|x| x.is_wrapped()) {
            continue;
        }
        let sp = Solution::solve(&p, pose, loads).expect("valid");
        assert_eq!(sw.muscle_n, sp.muscle_n);
        assert_eq!(sw.ligament_n, sp.ligament_n);
        same += 1;
    }
    assert!(same > 100);
}

#[test]
fn an_ellipsoid_with_equal_radii_wraps_like_the_sphere() {
    // The model's C2 sphere replaced by an ellipsoid with the same radius:
    // the iterative method must give the closed form's paths.
    let text = neckload::core::model::BUILTIN_MODEL_TOML.replace(
        "shape = \"sphere\"\nradius_mm = 9.0",
        "shape = \"ellipsoid\"\nradii_mm = [9.0, 9.0, 9.0]",
    );
    assert_ne!(text, neckload::core::model::BUILTIN_MODEL_TOML);
    let e = Model::from_toml(&text, "ellipsoid").expect("valid");
    let s = wrapped();
    let (mut worst, mut n): (f64, usize) = (0.0, 0);
    let mut cache = PathCache::default();
    for g in (-98..=98).map(f64::from) {
        let pose = Pose::from_deg(0.0, 0.0, g);
        let (ks, ke) = (
            Kinematics::new(&s, pose).expect("ok"),
            Kinematics::new(&e, pose).expect("ok"),
        );
        for name in ["FLC1L", "FLC1R"] {
            let mi = s.muscle_id(name).expect("muscle");
            let a = muscle_path(&s, &ks, mi, PathMode::Wrapped, &mut PathCache::default())
                .expect("sphere");
            let b = muscle_path(&e, &ke, mi, PathMode::Wrapped, &mut cache).expect("ellipsoid");
            assert_eq!(a.wraps.len(), b.wraps.len(), "{name} at γ = {g}");
            n += a.wraps.len();
            for (x, y) in a.corners_mm.iter().zip(&b.corners_mm) {
                worst = worst.max(x.distance(*y));
            }
            worst = worst.max((a.length_mm - b.length_mm).abs());
        }
    }
    println!(
        "ellipsoid (iterative) vs sphere (closed form): {n} wrapped paths, worst {worst:.2e} mm"
    );
    assert!(n > 50);
    assert!(worst < 1e-6, "{worst}");
}
