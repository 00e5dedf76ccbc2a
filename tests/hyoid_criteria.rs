//! HYOID's load-sharing criteria: each one's own optimality against the
//! others' solutions at seeded poses, balance and bounds, and the command
//! line's choice.

use neckload::core::chain::criterion::ChainCriterion;
use neckload::core::chain::kinematics::ChainKinematics;
use neckload::core::chain::statics::{solve_chain_with, ChainLoads, ChainOptions, ChainSolution};

mod common;

use common::{hyoid, neckload, tol, worst_imbalance_nm};

/// A small seeded generator (the tests' own, so that the poses are fixed).
struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn max_activation(s: &ChainSolution) -> f64 {
    s.activation.iter().copied().fold(0.0, f64::max)
}

/// Σ w a² with the stress criterion's weights.
fn stress_objective(m: &neckload::core::chain::model::ChainModel, s: &ChainSolution) -> f64 {
    let max: Vec<f64> = m
        .muscles
        .iter()
        .map(|mu| mu.max_isometric_force_n)
        .collect();
    let w = ChainCriterion::Stress2.weights(&s.full_force_n, &max);
    s.activation.iter().zip(&w).map(|(a, w)| w * a * a).sum()
}

fn sum_squares(s: &ChainSolution) -> f64 {
    s.activation.iter().map(|a| a * a).sum()
}

#[test]
fn each_criterion_is_best_by_its_own_measure_and_balances() {
    let m = hyoid();
    let mut rng = Rng(2018);
    let mut compared = 0;
    for case in 0..60 {
        let q: Vec<f64> = m
            .coordinates
            .iter()
            .map(|c| 0.6 * (c.min_rad + rng.unit() * (c.max_rad - c.min_rad)))
            .collect();
        let loads = ChainLoads::gz(1.0 + 3.0 * rng.unit());
        let passive_fibres = case % 3 == 0;
        let solve = |criterion| {
            let options = ChainOptions {
                criterion,
                passive_fibres,
                ..ChainOptions::default()
            };
            solve_chain_with(
                &m,
                ChainKinematics::new(&m, &q).expect("kin"),
                &loads,
                &options,
            )
        };
        let (Ok(a2), Ok(s2), Ok(mm)) = (
            solve(ChainCriterion::Activation2),
            solve(ChainCriterion::Stress2),
            solve(ChainCriterion::MinMaxActivation),
        ) else {
            continue;
        };
        compared += 1;
        for s in [&a2, &s2, &mm] {
            let (k, total) = worst_imbalance_nm(s);
            assert!(
                total.abs() < tol::CHAIN_CRITERION_BALANCE_NM,
                "case {case} {:?}: coordinate {k} off by {total}",
                s.options.criterion
            );
            for (i, mu) in m.muscles.iter().enumerate() {
                assert!(
                    s.activation[i] >= mu.minimum_activation - tol::ACTIVATION_BOUND_LP
                        && s.activation[i] <= 1.0 + tol::ACTIVATION_BOUND_LP
                );
            }
        }
        let tol = 1e-7;
        assert!(
            max_activation(&mm) <= max_activation(&a2) + tol,
            "case {case}: min/max"
        );
        assert!(
            max_activation(&mm) <= max_activation(&s2) + tol,
            "case {case}: min/max"
        );
        assert!(
            sum_squares(&a2) <= sum_squares(&s2) + tol
                && sum_squares(&a2) <= sum_squares(&mm) + tol,
            "case {case}: Σa²"
        );
        assert!(
            stress_objective(&m, &s2) <= stress_objective(&m, &a2) + tol,
            "case {case}: Σ stress²"
        );
    }
    println!("{compared} of 60 poses solved by all three criteria");
    assert!(compared > 30, "{compared}");
}

#[test]
fn a_helmets_generalised_force_is_the_slope_of_its_potential_energy() {
    // τ_k = −∂V/∂q_k with V = −m g·p(q): checked by central differences of
    // the helmet's place through the kinematics, independent of the twists.
    use neckload::core::chain::statics::{gravity_generalised_nm, ChainHelmet};
    let m = hyoid();
    let skull = m.body("skull").expect("skull");
    let helmet = ChainHelmet {
        mass_kg: 1.5,
        com_mm: glam::DVec3::new(70.0, 10.0, 210.0),
    };
    let with = ChainLoads {
        acceleration_g: glam::DVec3::new(0.5, -0.3, 4.0),
        helmet: Some(helmet),
    };
    let without = ChainLoads {
        helmet: None,
        ..with
    };
    let q = [0.1, -0.05, 0.2, -0.1, 0.04, 0.3];
    let kin = ChainKinematics::new(&m, &q).expect("kin");
    let tau: Vec<f64> = gravity_generalised_nm(&m, &kin, &with)
        .iter()
        .zip(gravity_generalised_nm(&m, &kin, &without))
        .map(|(a, b)| a - b)
        .collect();
    let g = -9.80665 * with.acceleration_g;
    let mut worst = 0.0f64;
    for k in 0..6 {
        let h = 1e-6;
        let at = |d: f64| {
            let mut qq = q;
            qq[k] += d;
            ChainKinematics::new(&m, &qq)
                .expect("kin")
                .point_mm(skull, helmet.com_mm)
        };
        let dp = (at(h) - at(-h)) / (2.0 * h) / 1000.0;
        let want = helmet.mass_kg * g.dot(dp);
        worst = worst.max((tau[k] - want).abs());
    }
    println!("helmet generalised force against −dV/dq: worst {worst:.2e} N·m");
    assert!(worst < tol::CENTRAL_DIFFERENCE_NM, "{worst:e}");
}

#[test]
fn the_command_line_chooses_hyoids_criterion_or_says_which_it_takes() {
    let (code, out, err) = neckload(&[
        "--model-name",
        "hyoid12",
        "--criterion",
        "min-max-activation",
        "solve",
        "--beta",
        "20",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    assert_eq!(v["criterion"], "min-max-activation");
    let (code, _, e) = neckload(&["--model-name", "hyoid12", "--criterion", "paper", "solve"]);
    assert_eq!(code, 2);
    assert!(
        e.contains("min-stress2") && e.contains("min-max-activation"),
        "{e}"
    );
}
