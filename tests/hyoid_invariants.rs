//! Seeded invariant tests of HYOID's statics: the dual Newton box QP
//! against its KKT conditions on random problems, and static optimisation
//! at random poses and loads — every coordinate in balance, every
//! activation within its bounds, and "beyond strength" exactly when the
//! strength programme finds no activations that hold the pose.

use neckload::core::chain::boxqp::BoxQp;
use neckload::core::chain::kinematics::ChainKinematics;
use neckload::core::chain::model::ChainModel;
use neckload::core::chain::statics::{
    solve_chain_with, ChainLoads, ChainOptions, ChainStaticsError,
};
use neckload::core::chain::strength::ChainStrength;
use neckload::core::rng::SplitMix64;

mod common;

use common::tol;

fn random_qp(rng: &mut SplitMix64, rows: usize, n: usize) -> BoxQp {
    let a: Vec<f64> = (0..rows * n).map(|_| rng.unit() * 2.0 - 1.0).collect();
    let lo: Vec<f64> = (0..n).map(|_| rng.unit() * 0.1).collect();
    // b from a point inside the box, so the problem is feasible.
    let inside: Vec<f64> = lo.iter().map(|l| l + rng.unit() * (1.0 - l)).collect();
    let b = (0..rows)
        .map(|r| (0..n).map(|i| a[r * n + i] * inside[i]).sum())
        .collect();
    BoxQp {
        rows,
        n,
        a,
        b,
        w: (0..n).map(|_| 0.5 + rng.unit()).collect(),
        lo,
        hi: vec![1.0; n],
    }
}

#[test]
fn the_box_qp_meets_its_kkt_conditions() {
    let mut rng = SplitMix64::new(2018);
    for case in 0..1000 {
        let (rows, n) = (1 + case % 6, 8 + case % 70);
        let qp = random_qp(&mut rng, rows, n);
        let s = qp
            .solve(1e-10)
            .unwrap_or_else(|e| panic!("case {case}: {e:?}"));
        assert!(s.residual <= 1e-10, "case {case}: residual {}", s.residual);
        for i in 0..n {
            assert!(
                s.x[i] >= qp.lo[i] - 1e-15 && s.x[i] <= qp.hi[i] + 1e-15,
                "case {case}: bound {i}"
            );
            // Stationarity: w x − Aᵀλ is ≥ 0 at the lower bound, ≤ 0 at
            // the upper, 0 between.
            let g = qp.w[i] * s.x[i]
                - (0..rows)
                    .map(|r| qp.a[r * n + i] * s.multipliers[r])
                    .sum::<f64>();
            let tol = 1e-8 * (1.0 + g.abs());
            if s.x[i] > qp.lo[i] + 1e-12 && s.x[i] < qp.hi[i] - 1e-12 {
                assert!(g.abs() < tol, "case {case}: stationarity {i}: {g}");
            } else if s.x[i] <= qp.lo[i] + 1e-12 {
                assert!(g > -tol, "case {case}: lower bound multiplier {i}: {g}");
            } else {
                assert!(g < tol, "case {case}: upper bound multiplier {i}: {g}");
            }
        }
    }
}

#[test]
fn an_infeasible_box_qp_says_so() {
    // x0 + x1 = 3 with both within 0…1.
    let qp = BoxQp {
        rows: 1,
        n: 2,
        a: vec![1.0, 1.0],
        b: vec![3.0],
        w: vec![1.0, 1.0],
        lo: vec![0.0, 0.0],
        hi: vec![1.0, 1.0],
    };
    assert!(qp.solve(1e-9).is_err());
}

#[test]
fn static_optimisation_at_random_poses_and_loads() {
    let m = ChainModel::hyoid12().unwrap_or_else(|e| panic!("{e}"));
    let mut rng = SplitMix64::new(1991);
    let (mut solved, mut beyond) = (0, 0);
    for case in 0..400 {
        let q: Vec<f64> = m
            .coordinates
            .iter()
            .map(|c| c.min_rad + rng.unit() * (c.max_rad - c.min_rad))
            .collect();
        // Every other case with the passive fibre force acting: the
        // balance below is of each muscle's whole tension.
        let loads = ChainLoads {
            acceleration_g: glam::DVec3::new(
                (rng.unit() - 0.5) * 2.0,
                (rng.unit() - 0.5) * 2.0,
                rng.unit() * 9.0,
            ),
            helmet: (case % 4 == 0).then(|| neckload::core::chain::statics::ChainHelmet {
                mass_kg: 2.0 * rng.unit(),
                com_mm: glam::DVec3::new(60.0, 0.0, 200.0),
            }),
        };
        let options = ChainOptions {
            passive_fibres: case % 2 == 1,
            ..ChainOptions::default()
        };
        let kin = ChainKinematics::new(&m, &q).unwrap_or_else(|e| panic!("{e}"));
        let feasible = ChainStrength::new(&m, &kin, &loads, &options)
            .expect("a skull")
            .holds();
        match solve_chain_with(&m, kin, &loads, &options) {
            Ok(s) => {
                assert!(
                    feasible,
                    "case {case}: solved where the LP finds no activations"
                );
                solved += 1;
                for (i, mu) in m.muscles.iter().enumerate() {
                    assert!(
                        s.activation[i] >= mu.minimum_activation - tol::ACTIVATION_BOUND
                            && s.activation[i] <= 1.0 + tol::ACTIVATION_BOUND
                    );
                }
                for k in 0..m.coordinates.len() {
                    let muscles: f64 = (0..m.muscles.len())
                        .map(|i| s.paths.moment_arm_mm[i][k] / 1000.0 * s.force_n[i])
                        .sum();
                    let total = muscles + s.gravity_nm[k] + s.bushing_nm[k];
                    assert!(
                        total.abs() < tol::CHAIN_BALANCE_NM,
                        "case {case}: coordinate {k} off balance by {total} N·m"
                    );
                }
            }
            Err(ChainStaticsError::BeyondStrength { .. }) => {
                assert!(
                    !feasible,
                    "case {case}: beyond strength where the LP finds activations"
                );
                beyond += 1;
            }
        }
    }
    println!("{solved} solved, {beyond} beyond the model's strength");
    assert!(
        solved > 0 && beyond > 0,
        "the cases should include both ({solved}, {beyond})"
    );
}
