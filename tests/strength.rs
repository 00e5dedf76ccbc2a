//! Neck strength (docs/validation.md §Strength): the LP's optimum is in
//! equilibrium body by body with every bound held, it is optimal (a dual
//! certificate, and brute force over the vertices of the head's own
//! programme), scales with the muscle stress, and is symmetric in neutral.

mod common;

use common::{shipped, Rng};
use glam::DVec3;
use microlp::{ComparisonOp, OptimizationDirection, Problem};
use neckload::core::options::{PathMode, SolveOptions, Stress};
use neckload::core::statics::ForceKind;
use neckload::core::strength::lp::Lp;
use neckload::core::strength::{sphere, Principal, Push, StrengthSetup};
use neckload::core::{Loads, Model, Pose};

fn options(paths: PathMode, stress: Stress) -> SolveOptions {
    SolveOptions {
        paths,
        stress,
        ..shipped().defaults
    }
}

/// The muscles' push along `u` at the optimum, checked body by body: the
/// reactions from each group's force balance, then every body group's
/// moment balance about the origin, with the push on the head (N·mm).
fn equilibrium_residual_nmm(setup: &StrengthSetup<'_>, u: DVec3, x: &[f64], t: f64) -> f64 {
    let model = setup.model();
    let sol = &setup.sol;
    let n_m = model.muscles.len();
    let head = model.points[model.head_load_point].body;
    let pad = match setup.push {
        Push::Moment => None,
        Push::Pad { head_mm } => Some(sol.kin.world_from_body[head].transform_point3(head_mm)),
    };
    let mut reaction_above = DVec3::ZERO; // on the group above, at its joint
    let mut point_above = DVec3::ZERO;
    let mut worst: f64 = 0.0;
    for (k, step) in model.steps.iter().enumerate() {
        let mut forces: Vec<(DVec3, DVec3)> = Vec::new();
        let mut couple = DVec3::ZERO;
        let mut add = |v: DVec3, p: DVec3| forces.push((v, p));
        for (mi, path) in sol.paths.iter().enumerate() {
            for q in path.pulls.iter().filter(|q| step.bodies.contains(&q.body)) {
                add(q.dir * x[mi], q.point_mm);
            }
        }
        for (ci, l) in model.ligaments.iter().enumerate() {
            let sign = if step.bodies.contains(&l.body) {
                1.0
            } else if step.bodies.contains(&l.other) {
                -1.0
            } else {
                0.0
            };
            let d = sol.ligament_direction(model, ci);
            add(d * x[n_m + ci] * sign, sol.kin.points_mm[l.point]);
        }
        for load in sol
            .forces_on_step(model, k)
            .iter()
            .filter(|a| a.kind == ForceKind::Load)
        {
            add(load.vector_n, load.point_mm);
        }
        if step.bodies.contains(&head) {
            match (pad, setup.pad_force_dir(u)) {
                (Some(p), Some(d)) => add(-d * t, p),
                _ => couple = -u * t * 1000.0,
            }
        }
        if k > 0 {
            add(-reaction_above, point_above);
        }
        let f: DVec3 = forces.iter().map(|(v, _)| *v).sum();
        let mut m: DVec3 = forces.iter().map(|(v, p)| p.cross(*v)).sum::<DVec3>() + couple;
        // This group's reaction balances its forces; its moment is then
        // what is left.
        let j = sol.kin.points_mm[step.reaction.point];
        let own = -f;
        m += j.cross(own);
        worst = worst.max(m.length());
        reaction_above = own;
        point_above = j;
    }
    worst
}

#[test]
fn optimum_is_in_equilibrium_body_by_body_and_holds_every_bound() {
    let model = shipped();
    let mut rng = Rng::new(12);
    let mut checked = 0;
    for case in 0..12 {
        let paths = if case % 2 == 0 {
            PathMode::Paper
        } else {
            PathMode::Wrapped
        };
        let pose = if case < 2 {
            Pose::NEUTRAL
        } else {
            rng.pose(&model)
        };
        let push = if case % 3 == 2 {
            Push::Pad {
                head_mm: DVec3::new(71.0, 0.0, 162.0),
            }
        } else {
            Push::Moment
        };
        let Ok(setup) = StrengthSetup::new(
            &model,
            pose,
            Loads::default_for(&model),
            &options(paths, Stress::Table003),
            push,
        ) else {
            continue; // a pose where a path cannot be wrapped: not this test's
        };
        for u in sphere(26)
            .into_iter()
            .chain(Principal::ALL.map(|p| p.moment_dir()))
        {
            let d = setup.along(u);
            let Ok(hold) = &d.chain else { continue };
            let lp = setup
                .lp(d.direction, &setup.capacity_n)
                .expect("a programme");
            let mut x = hold.muscle_n.clone();
            x.extend(&hold.ligament_n);
            assert!(
                lp.residual(&x, hold.push) < 1e-6,
                "LP rows off by {}",
                lp.residual(&x, hold.push)
            );
            for (j, v) in x.iter().enumerate() {
                assert!(
                    *v >= lp.lower[j] - 1e-9 && *v <= lp.upper[j] * (1.0 + 1e-9) + 1e-9,
                    "bound {j}: {v}"
                );
            }
            let r = equilibrium_residual_nmm(&setup, d.direction, &x, hold.push);
            assert!(
                r < 1e-6,
                "pose {pose:?} u {u}: body balance off by {r} N·mm"
            );
            checked += 1;
        }
    }
    assert!(checked > 150, "only {checked} directions checked");
}

/// Solves the dual of `max t s.t. A x + b t = c, l ≤ x ≤ u, t ≥ 0` (every
/// finite lower bound here is 0):
/// min cᵀy + Σ u_j w_j  s.t.  A_jᵀ y + w_j ≥ 0 (bounded x_j), A_jᵀ y = 0
/// (free x_j), bᵀ y ≥ 1, w ≥ 0. Returns (y, w, objective).
fn dual(lp: &Lp) -> (Vec<f64>, Vec<f64>, f64) {
    let mut p = Problem::new(OptimizationDirection::Minimize);
    let y: Vec<_> =
        lp.c.iter()
            .map(|c| p.add_var(*c, (f64::NEG_INFINITY, f64::INFINITY)))
            .collect();
    let w: Vec<_> = (0..lp.columns())
        .map(|j| {
            let cost = if lp.upper[j].is_finite() {
                lp.upper[j]
            } else {
                0.0
            };
            let max = if lp.upper[j].is_finite() {
                f64::INFINITY
            } else {
                0.0
            };
            p.add_var(cost, (0.0, max))
        })
        .collect();
    for j in 0..lp.columns() {
        let mut e: Vec<_> = y.iter().zip(&lp.a).map(|(v, row)| (*v, row[j])).collect();
        let op = if lp.lower[j].is_finite() {
            e.push((w[j], 1.0));
            ComparisonOp::Ge
        } else {
            ComparisonOp::Eq
        };
        p.add_constraint(&e[..], op, 0.0);
    }
    let e: Vec<_> = y.iter().zip(&lp.b).map(|(v, b)| (*v, *b)).collect();
    p.add_constraint(&e[..], ComparisonOp::Ge, 1.0);
    let s = p
        .solve()
        .expect("dual solvable")
        .into_solution()
        .unwrap_or_else(|_| panic!("interrupted"));
    let yv: Vec<f64> = y.iter().map(|v| s.var_value(*v)).collect();
    let wv: Vec<f64> = w.iter().map(|v| s.var_value(*v)).collect();
    let obj = lp.c.iter().zip(&yv).map(|(c, y)| c * y).sum::<f64>()
        + (0..lp.columns())
            .filter(|j| lp.upper[*j].is_finite())
            .map(|j| lp.upper[j] * wv[j])
            .sum::<f64>();
    (yv, wv, obj)
}

/// Strength set-ups at neutral then seeded random poses (straight lines,
/// pure moment, 0.5 MPa): those whose paths exist.
fn seeded_setups(model: &Model, seed: u64, cases: usize) -> Vec<StrengthSetup<'_>> {
    let mut rng = Rng::new(seed);
    (0..cases)
        .filter_map(|case| {
            let pose = if case == 0 {
                Pose::NEUTRAL
            } else {
                rng.pose(model)
            };
            StrengthSetup::new(
                model,
                pose,
                Loads::default_for(model),
                &options(PathMode::Paper, Stress::Table003),
                Push::Moment,
            )
            .ok()
        })
        .collect()
}

#[test]
fn optimum_has_a_dual_certificate() {
    let model = shipped();
    let mut checked = 0;
    for setup in seeded_setups(&model, 5, 8) {
        for u in sphere(26) {
            let d = setup.along(u);
            let Ok(hold) = &d.chain else { continue };
            let lp = setup
                .lp(d.direction, &setup.capacity_n)
                .expect("a programme");
            let (y, w, obj) = dual(&lp);
            // Dual feasibility, checked here in our own arithmetic.
            let scale = lp.a.iter().flatten().fold(1.0_f64, |m, v| m.max(v.abs()));
            let ymax = y.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
            for j in 0..lp.columns() {
                let aty: f64 = lp.a.iter().zip(&y).map(|(row, y)| row[j] * y).sum();
                if lp.lower[j].is_finite() {
                    assert!(
                        aty + w[j] >= -1e-7 * scale * ymax,
                        "column {j}: {}",
                        aty + w[j]
                    );
                    assert!(w[j] >= -1e-12);
                } else {
                    assert!(aty.abs() <= 1e-7 * scale * ymax, "free column {j}: {aty}");
                }
            }
            let bty: f64 = lp.b.iter().zip(&y).map(|(b, y)| b * y).sum();
            assert!(bty >= 1.0 - 1e-7, "bᵀy = {bty}");
            // Weak duality makes obj an upper bound; equal to the primal's t.
            assert!(
                (obj - hold.push).abs() <= 1e-6 * hold.push.abs().max(1.0),
                "dual {obj} vs primal {}",
                hold.push
            );
            checked += 1;
        }
    }
    assert!(checked > 100, "only {checked} directions checked");
}

/// Every vertex of the head's own programme (three rows): three basic
/// variables solved, the others at a bound; the largest feasible push.
fn brute_force_max(lp: &Lp) -> Option<f64> {
    let n = lp.columns();
    // The columns that act on these rows, then the push (index n).
    let mut vars: Vec<usize> = (0..n)
        .filter(|j| lp.a.iter().any(|r| r[*j] != 0.0))
        .collect();
    vars.push(n);
    let col = |j: usize| -> DVec3 {
        if j == n {
            DVec3::new(lp.b[0], lp.b[1], lp.b[2])
        } else {
            DVec3::new(lp.a[0][j], lp.a[1][j], lp.a[2][j])
        }
    };
    let c = DVec3::new(lp.c[0], lp.c[1], lp.c[2]);
    let bounds = |j: usize| {
        if j == n {
            (0.0, f64::INFINITY)
        } else {
            (lp.lower[j], lp.upper[j])
        }
    };
    let mut best: Option<f64> = None;
    let k = vars.len();
    for a in 0..k {
        for b in a + 1..k {
            for cc in b + 1..k {
                let basic = [vars[a], vars[b], vars[cc]];
                let others: Vec<usize> = vars
                    .iter()
                    .copied()
                    .filter(|v| !basic.contains(v))
                    .collect();
                for mask in 0..(1u32 << others.len()) {
                    let mut rhs = c;
                    let mut t = 0.0;
                    let mut ok = true;
                    for (i, &j) in others.iter().enumerate() {
                        let (lo, hi) = bounds(j);
                        let v = if mask & (1 << i) == 0 { lo } else { hi };
                        if !v.is_finite() {
                            ok = false;
                            break;
                        }
                        rhs -= col(j) * v;
                        if j == n {
                            t = v;
                        }
                    }
                    let m = glam::DMat3::from_cols(col(basic[0]), col(basic[1]), col(basic[2]));
                    if !ok || m.determinant().abs() < 1e-9 {
                        continue;
                    }
                    let sol = m.inverse() * rhs;
                    let feasible = basic.iter().zip(sol.to_array()).all(|(&j, v)| {
                        let (lo, hi) = bounds(j);
                        v >= lo - 1e-9 && v <= hi + 1e-9 * hi.abs().max(1.0)
                    });
                    if feasible {
                        for (&j, v) in basic.iter().zip(sol.to_array()) {
                            if j == n {
                                t = v;
                            }
                        }
                        best = Some(best.map_or(t, |b: f64| b.max(t)));
                    }
                }
            }
        }
    }
    best
}

#[test]
fn the_heads_own_programme_matches_brute_force_over_its_vertices() {
    let model = shipped();
    let mut checked = 0;
    for setup in seeded_setups(&model, 9, 6) {
        for u in sphere(12) {
            let lp = setup
                .lp(u, &setup.capacity_n)
                .expect("a programme")
                .rows(0..3);
            let simplex = lp.solve().ok().map(|s| s.t);
            let brute = brute_force_max(&lp);
            match (simplex, brute) {
                (Some(a), Some(b)) => assert!(
                    (a - b).abs() <= 1e-6 * b.abs().max(1.0),
                    "simplex {a} vs vertices {b}"
                ),
                (None, None) => {}
                other => panic!("simplex and brute force disagree on feasibility: {other:?}"),
            }
            checked += 1;
        }
    }
    assert!(checked >= 30);
}

#[test]
fn strength_without_loads_scales_with_the_muscle_stress() {
    let model = shipped();
    let mut loads = Loads::default_for(&model);
    loads.acceleration_g = DVec3::ZERO;
    for paths in [PathMode::Paper, PathMode::Wrapped] {
        let s50 = StrengthSetup::new(
            &model,
            Pose::from_deg(10.0, 5.0, -20.0),
            loads,
            &options(paths, Stress::Table003),
            Push::Moment,
        )
        .expect("valid");
        let s46 = StrengthSetup::new(
            &model,
            Pose::from_deg(10.0, 5.0, -20.0),
            loads,
            &options(paths, Stress::Specific002),
            Push::Moment,
        )
        .expect("valid");
        for u in sphere(26) {
            let (a, b) = (s50.along(u), s46.along(u));
            let a = a.chain_nm().unwrap_or_else(|| panic!("{u}: {:?}", a.chain));
            let b = b.chain_nm().unwrap_or_else(|| panic!("{u}: {:?}", b.chain));
            assert!((b / a - 46.0 / 50.0).abs() < 1e-7, "{a} × 0.92 ≠ {b}");
        }
    }
}

#[test]
fn mirror_directions_are_equally_strong_in_neutral() {
    let model = shipped();
    for paths in [PathMode::Paper, PathMode::Wrapped] {
        let s = StrengthSetup::new(
            &model,
            Pose::NEUTRAL,
            Loads::default_for(&model),
            &options(paths, Stress::Table003),
            Push::Moment,
        )
        .expect("valid");
        let v = |p| s.principal(p).chain_nm().expect("holds in neutral");
        for (l, r) in [
            (Principal::LeftBending, Principal::RightBending),
            (Principal::LeftRotation, Principal::RightRotation),
        ] {
            assert!(
                (v(l) - v(r)).abs() < 1e-9 * v(l),
                "{l:?} {} vs {r:?} {}",
                v(l),
                v(r)
            );
        }
        // A direction and its mirror image (y → −y turns a moment (x, y, z)
        // into (−x, y, −z)) over the sphere.
        for u in sphere(26) {
            let m = DVec3::new(-u.x, u.y, -u.z);
            let (a, b) = (s.along(u).chain_nm(), s.along(m).chain_nm());
            match (a, b) {
                (Some(a), Some(b)) => assert!((a - b).abs() < 1e-7 * a.max(1.0), "{u}: {a} vs {b}"),
                (a, b) => assert_eq!(a.is_some(), b.is_some()),
            }
        }
    }
}
