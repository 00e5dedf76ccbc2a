//! The criteria that share a body's load (docs/model.md §Criteria): the QP
//! solver against brute force and the KKT conditions, and every criterion's
//! solutions in equilibrium and optimal.

#![allow(clippy::needless_range_loop)]

mod common;

use common::{straight, wrapped, Rng, FORCE_TOL_N, MOMENT_TOL_NMM};
use neckload::core::criterion::Criterion;
use neckload::core::qp::{kkt_residual, kkt_residual_at, solve, Qp};
use neckload::core::{Pose, Solution};

/// The criteria that are optimisation problems (all but the paper's).
const OPTIMISING: [Criterion; 3] = [
    Criterion::MinJointForce,
    Criterion::MinStress2,
    Criterion::MinMaxActivation,
];

/// A random strictly convex QP with `m` equalities that has a feasible
/// point with some bounded variables at zero, and that point.
fn random_qp(rng: &mut Rng, n: usize, m: usize) -> (Qp, Vec<f64>) {
    // H = LLᵀ + 0.1 I.
    let l: Vec<f64> = (0..n * n).map(|_| rng.range(-1.0, 1.0)).collect();
    let mut h = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..n {
            h[i * n + j] = (0..n).map(|k| l[i * n + k] * l[j * n + k]).sum::<f64>();
        }
        h[i * n + i] += 0.1;
    }
    let c: Vec<f64> = (0..n).map(|_| rng.range(-3.0, 3.0)).collect();
    let a: Vec<f64> = (0..m * n).map(|_| rng.range(-1.0, 1.0)).collect();
    let bounded: Vec<bool> = (0..n).map(|i| i < n - 1 || rng.below(2) == 0).collect();
    // A vertex-like start: only m variables non-zero, positive.
    let mut x0 = vec![0.0; n];
    for v in x0.iter_mut().take(m) {
        *v = rng.range(0.5, 2.0);
    }
    let b: Vec<f64> = (0..m)
        .map(|r| (0..n).map(|j| a[r * n + j] * x0[j]).sum())
        .collect();
    (
        Qp {
            n,
            h,
            c,
            a,
            b,
            bounded,
        },
        x0,
    )
}

/// The exact minimiser by brute force: for every set of bounded variables
/// held at zero, solve the equality-constrained problem and keep the best
/// feasible point.
fn brute_force(qp: &Qp) -> Option<(Vec<f64>, f64)> {
    let n = qp.n;
    let m = qp.b.len();
    let bounded: Vec<usize> = (0..n).filter(|&i| qp.bounded[i]).collect();
    let mut best: Option<(Vec<f64>, f64)> = None;
    for mask in 0u32..(1 << bounded.len()) {
        let zero: Vec<usize> = bounded
            .iter()
            .enumerate()
            .filter(|(k, _)| mask & (1 << k) != 0)
            .map(|(_, &i)| i)
            .collect();
        let free: Vec<usize> = (0..n).filter(|i| !zero.contains(i)).collect();
        let k = free.len();
        if k < m {
            continue;
        }
        // [H_FF A_Fᵀ; A_F 0] [x_F; λ] = [−c_F; b]
        let size = k + m;
        let mut mat = vec![0.0; size * size];
        let mut rhs = vec![0.0; size];
        for (r, &i) in free.iter().enumerate() {
            for (cc, &j) in free.iter().enumerate() {
                mat[r * size + cc] = qp.h[i * n + j];
            }
            for e in 0..m {
                mat[r * size + k + e] = qp.a[e * n + i];
                mat[(k + e) * size + r] = qp.a[e * n + i];
            }
            rhs[r] = -qp.c[i];
        }
        rhs[k..k + m].copy_from_slice(&qp.b);
        let Some(sol) = gauss(mat, rhs, size) else {
            continue;
        };
        let mut x = vec![0.0; n];
        for (r, &i) in free.iter().enumerate() {
            x[i] = sol[r];
        }
        if (0..n).any(|i| qp.bounded[i] && x[i] < -1e-10) {
            continue;
        }
        let f = qp.objective(&x);
        if best.as_ref().is_none_or(|(_, fb)| f < *fb) {
            best = Some((x, f));
        }
    }
    best
}

fn gauss(mut a: Vec<f64>, mut b: Vec<f64>, n: usize) -> Option<Vec<f64>> {
    for c in 0..n {
        let p = (c..n).max_by(|&i, &j| a[i * n + c].abs().total_cmp(&a[j * n + c].abs()))?;
        if a[p * n + c].abs() < 1e-12 {
            return None;
        }
        for j in 0..n {
            a.swap(c * n + j, p * n + j);
        }
        b.swap(c, p);
        for r in c + 1..n {
            let f = a[r * n + c] / a[c * n + c];
            for j in c..n {
                a[r * n + j] -= f * a[c * n + j];
            }
            b[r] -= f * b[c];
        }
    }
    let mut x = vec![0.0; n];
    for r in (0..n).rev() {
        let s: f64 = (r + 1..n).map(|j| a[r * n + j] * x[j]).sum();
        x[r] = (b[r] - s) / a[r * n + r];
    }
    Some(x)
}

#[test]
fn qp_solver_matches_brute_force_and_satisfies_kkt_on_random_problems() {
    let mut rng = Rng::new(7);
    let mut worst_kkt = 0.0f64;
    let mut worst_gap = 0.0f64;
    for case in 0..600 {
        let n = 3 + rng.below(6);
        let m = 1 + rng.below(3.min(n - 1));
        let (qp, x0) = random_qp(&mut rng, n, m);
        let s = solve(&qp, &x0).unwrap_or_else(|e| panic!("case {case}: {e}"));
        let kkt = kkt_residual(&qp, &s);
        worst_kkt = worst_kkt.max(kkt);
        assert!(kkt < 1e-8, "case {case}: KKT residual {kkt}");
        // The independent check (multipliers refitted) agrees.
        let kkt2 = kkt_residual_at(&qp, &s.x, 1e-12);
        assert!(kkt2 < 1e-7, "case {case}: refitted KKT residual {kkt2}");
        let (xb, fb) = brute_force(&qp).expect("feasible by construction");
        let f = qp.objective(&s.x);
        let gap = (f - fb).abs() / (1.0 + fb.abs());
        worst_gap = worst_gap.max(gap);
        assert!(gap < 1e-9, "case {case}: objective {f} vs brute force {fb}");
        for (a, b) in s.x.iter().zip(&xb) {
            assert!((a - b).abs() < 1e-6, "case {case}: x {:?} vs {:?}", s.x, xb);
        }
    }
    println!("QP: worst KKT residual {worst_kkt:.1e}, worst objective gap {worst_gap:.1e} over 600 problems");
}

#[test]
fn qp_rejects_an_infeasible_start_and_bad_shapes() {
    let qp = Qp {
        n: 2,
        h: vec![2.0, 0.0, 0.0, 2.0],
        c: vec![0.0, 0.0],
        a: vec![1.0, 1.0],
        b: vec![1.0],
        bounded: vec![true, true],
    };
    assert!(solve(&qp, &[2.0, 2.0]).is_err(), "breaks A x = b");
    assert!(solve(&qp, &[1.5, -0.5]).is_err(), "breaks x ≥ 0");
    assert!(solve(&qp, &[1.0]).is_err(), "wrong length");
    assert!(solve(&qp, &[f64::NAN, 1.0]).is_err(), "NaN");
    let s = solve(&qp, &[1.0, 0.0]).expect("feasible");
    assert!((s.x[0] - 0.5).abs() < 1e-12 && (s.x[1] - 0.5).abs() < 1e-12);
}

/// Every criterion at random poses and loads: each solved body in
/// equilibrium to 1e-6, muscles pulling, the step's KKT conditions met, the
/// solver never falling back; and each criterion at least as good as the
/// paper's subset by its own measure on the head (whose loads do not depend
/// on the criterion).
#[test]
fn every_criterion_is_in_equilibrium_and_optimal_at_random_poses() {
    for base in [straight(), wrapped()] {
        for criterion in OPTIMISING {
            let m = base.clone().with_criterion(criterion);
            let paper = base.clone();
            let mut rng = Rng::new(99);
            let mut solved = 0;
            let mut worst_kkt = 0.0f64;
            for _ in 0..700 {
                let pose = rng.pose(&m);
                let loads = rng.loads();
                let s = Solution::solve(&m, pose, loads).expect("valid input");
                let p = Solution::solve(&paper, pose, loads).expect("valid input");
                // The head's feasibility does not depend on the criterion
                // (later steps' loads do).
                assert_eq!(
                    s.steps[0].is_some(),
                    p.steps[0].is_some(),
                    "{criterion:?} at {pose:?}"
                );
                for (si, st) in s.steps.iter().enumerate() {
                    let Some(st) = st else { continue };
                    assert!(
                        !st.criterion_fallback,
                        "{criterion:?}: fallback at {pose:?}"
                    );
                    let (f, mo) = s.residual(&m, si);
                    assert!(f.length() < FORCE_TOL_N, "{criterion:?} step {si}: {f}");
                    assert!(
                        mo.length() < MOMENT_TOL_NMM,
                        "{criterion:?} step {si}: {mo}"
                    );
                    let (problem, values) = s.step_problem(&m, si, criterion).expect("solved");
                    if problem.scale_n == 0.0 {
                        continue;
                    }
                    let qp = problem.qp();
                    let x = problem.variables(&values);
                    // Relative to the size of the variables (scaled
                    // magnitudes; co-contraction can make them ≫ 1).
                    let size = 1.0 + x.iter().fold(0.0f64, |a, v| a.max(v.abs()));
                    let kkt = kkt_residual_at(&qp, &x, 1e-9) / size;
                    worst_kkt = worst_kkt.max(kkt);
                    assert!(kkt < 1e-5, "{criterion:?} step {si} at {pose:?}: KKT {kkt}");
                }
                assert!(s.muscle_n.iter().all(|v| v.is_finite() && *v >= -1e-9));
                if s.is_ok() {
                    solved += 1;
                }
                // The head: the same loads under both criteria.
                if s.steps[0].is_some() && p.steps[0].is_some() {
                    let measure = |sol: &Solution| {
                        let (problem, values) = sol.step_problem(&m, 0, criterion).expect("solved");
                        problem.qp().objective(&problem.variables(&values))
                    };
                    let (fa, fb) = (measure(&s), measure(&p));
                    assert!(
                        fa <= fb + 1e-6 * (1.0 + fb.abs()),
                        "{criterion:?} at {pose:?}: {fa} worse than the paper's subset {fb}"
                    );
                }
            }
            assert!(solved > 300, "{criterion:?}: only {solved} solved");
            println!(
                "{criterion:?} ({}): {solved}/700 solved, worst KKT residual {worst_kkt:.1e}",
                base.defaults.paths.name()
            );
        }
    }
}

#[test]
fn min_joint_force_is_never_above_the_papers_head_reaction() {
    let m = straight().with_criterion(Criterion::MinJointForce);
    let mut rng = Rng::new(5);
    let mut lower = 0;
    for _ in 0..1000 {
        let pose = rng.pose(&m);
        let loads = rng.loads();
        let a = Solution::solve(&m, pose, loads).expect("valid");
        let b = Solution::solve(&straight(), pose, loads).expect("valid");
        if let (Some(x), Some(y)) = (a.steps[0], b.steps[0]) {
            let (fx, fy) = (x.reaction_n.length(), y.reaction_n.length());
            assert!(fx <= fy * (1.0 + 1e-6) + 1e-9, "{fx} > {fy} at {pose:?}");
            if fx < fy * 0.999 {
                lower += 1;
            }
        }
    }
    println!("min-joint-force: FN lower than the paper's in {lower} of 1000 poses");
}

#[test]
fn min_max_activation_spreads_the_load_and_min_stress_uses_more_muscles() {
    // β 40°: the paper loads the trapezius pair only; the other criteria
    // share the head's load among more lines.
    let pose = Pose::from_deg(40.0, 10.0, 20.0);
    let loads = neckload::core::Loads::default_for(&straight());
    let paper = Solution::solve(&straight(), pose, loads).expect("valid");
    for c in [Criterion::MinStress2, Criterion::MinMaxActivation] {
        let s = Solution::solve(&straight().with_criterion(c), pose, loads).expect("valid");
        let n_paper: usize = paper.steps.iter().flatten().map(|r| r.chosen.len()).sum();
        let n: usize = s.steps.iter().flatten().map(|r| r.chosen.len()).sum();
        assert!(
            n >= n_paper,
            "{c:?}: {n} active unknowns vs paper {n_paper}"
        );
        assert_eq!(s.criterion, c);
    }
    for name in [
        "paper",
        "min-joint-force",
        "min-stress2",
        "min-stress²",
        "min-max-activation",
    ] {
        assert!(Criterion::parse(name).is_some(), "{name}");
    }
    assert!(Criterion::parse("max-fun").is_none());
}

#[test]
fn a_criterion_that_needs_a_missing_cross_section_says_which_muscle() {
    // The first muscle's (FTRL's) cross-section line taken out.
    let full = neckload::core::model::BUILTIN_MODEL_TOML;
    let start = full.find("\npcsa = {").expect("a pcsa line") + 1;
    let end = start + full[start..].find('\n').expect("its end") + 1;
    let text = format!("{}{}", &full[..start], &full[end..]);
    assert_ne!(
        text,
        neckload::core::model::BUILTIN_MODEL_TOML,
        "removed one cross-section"
    );
    let m = neckload::core::Model::from_toml(&text, "no-pcsa.toml").expect("still valid");
    let loads = neckload::core::Loads::default_for(&m);
    // The paper's criterion and min-joint-force need no cross-section.
    for c in [Criterion::Paper, Criterion::MinJointForce] {
        assert!(Solution::solve(&m.clone().with_criterion(c), Pose::NEUTRAL, loads).is_ok());
    }
    for c in [Criterion::MinStress2, Criterion::MinMaxActivation] {
        let e = Solution::solve(&m.clone().with_criterion(c), Pose::NEUTRAL, loads)
            .expect_err("needs every cross-section")
            .to_string();
        assert!(
            e.contains("FTRL") && e.contains(c.name()) && e.contains("pcsa"),
            "{e}"
        );
    }
}

/// Sweeps every angle at 0.25° in both path modes. The poses of a sweep lie
/// in planes (β alone is sagittal: every moment is about y), where the
/// active muscles' moments span fewer than three directions. The polish
/// once inverted a near-singular matrix there and gave FSC2L 192 N out of
/// equilibrium at β = −85.15° (min-joint-force).
#[test]
fn sweeps_in_planes_stay_in_equilibrium_optimal_and_continuous() {
    use neckload::core::statics::Loads;
    use neckload::core::Angle;
    for base in [straight(), wrapped()] {
        for criterion in OPTIMISING {
            let m = base.clone().with_criterion(criterion);
            let loads = Loads::default_for(&m);
            let mut worst_jump = (0.0f64, 0.0f64);
            for angle in Angle::ALL {
                let r = m.range(angle);
                let n = ((r.max_deg - r.min_deg) / 0.25).round() as usize;
                let sols: Vec<(f64, Solution)> = (0..=n)
                    .map(|i| {
                        let x = r.min_deg + 0.25 * i as f64;
                        let mut deg = [0.0; 3];
                        deg[angle.index()] = x;
                        let pose = Pose::from_deg(deg[0], deg[1], deg[2]);
                        (x, Solution::solve(&m, pose, loads).expect("valid"))
                    })
                    .collect();
                for (x, s) in &sols {
                    for (si, st) in s.steps.iter().enumerate() {
                        let Some(st) = st else { continue };
                        assert!(
                            !st.criterion_fallback,
                            "{criterion:?} {angle:?} {x}: fallback"
                        );
                        let (f, mo) = s.residual(&m, si);
                        assert!(
                            f.length() < FORCE_TOL_N && mo.length() < MOMENT_TOL_NMM,
                            "{criterion:?} {angle:?} = {x}° step {si}: {f} N, {mo} N·mm"
                        );
                        let (problem, values) = s.step_problem(&m, si, criterion).expect("solved");
                        let x_vars = problem.variables(&values);
                        let size = 1.0 + x_vars.iter().fold(0.0f64, |a, v| a.max(v.abs()));
                        let kkt = kkt_residual_at(&problem.qp(), &x_vars, 1e-9) / size;
                        assert!(
                            kkt < 1e-5,
                            "{criterion:?} {angle:?} = {x}° step {si}: KKT {kkt}"
                        );
                    }
                }
                // Continuity: the largest change of FR between solved
                // neighbours, bisected 12 times: a steep slope shrinks with
                // the interval, a jump does not. Poses within 5° of one
                // without equilibrium are left out: there the forces grow
                // without bound.
                let fr = |s: &Solution| s.steps[2].map(|r| r.reaction_n.length());
                let ok: Vec<bool> = sols.iter().map(|(_, s)| s.is_ok()).collect();
                let mut big = (0.0f64, 0.0, 0.0);
                for (i, w) in sols.windows(2).enumerate() {
                    if (i.saturating_sub(20)..(i + 22).min(sols.len())).any(|j| !ok[j]) {
                        continue;
                    }
                    if let (Some(a), Some(b)) = (fr(&w[0].1), fr(&w[1].1)) {
                        if (b - a).abs() > big.0 {
                            big = ((b - a).abs(), w[0].0, w[1].0);
                        }
                    }
                }
                let at = |x: f64| {
                    let mut deg = [0.0; 3];
                    deg[angle.index()] = x;
                    let s = Solution::solve(&m, Pose::from_deg(deg[0], deg[1], deg[2]), loads)
                        .expect("valid");
                    fr(&s)
                };
                let (mut lo, mut hi) = (big.1, big.2);
                for _ in 0..12 {
                    let mid = 0.5 * (lo + hi);
                    let (a, b, c) = (at(lo), at(mid), at(hi));
                    let d = |p: Option<f64>, q: Option<f64>| match (p, q) {
                        (Some(p), Some(q)) => (p - q).abs(),
                        _ => f64::INFINITY,
                    };
                    if d(a, b) >= d(b, c) {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                let left = match (at(lo), at(hi)) {
                    (Some(a), Some(b)) => (a - b).abs(),
                    _ => f64::INFINITY,
                };
                if left > worst_jump.0 {
                    worst_jump = (left, lo);
                }
            }
            println!(
                "{criterion:?} ({}): largest FR change left over 0.25°/4096 {:.2e} N at {:.4}°",
                base.defaults.paths.name(),
                worst_jump.0,
                worst_jump.1
            );
            // min/max's optimum is not unique (docs/model.md §Criteria): its
            // tie-break may jump where the optimal face changes.
            if criterion != Criterion::MinMaxActivation {
                assert!(
                    worst_jump.0 < 0.05,
                    "{criterion:?}: FR jumps {worst_jump:?}"
                );
            }
        }
    }
}
