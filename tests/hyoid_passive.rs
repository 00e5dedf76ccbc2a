//! HYOID 1.2's passive fibre force against OpenSim 4.6: the curve, and each
//! muscle's passive force along its tendon at the static-optimisation
//! poses with a rigid tendon (tests/reference/hyoid/passive.json, written
//! by tests/reference/hyoid/make_reference.py); and the statics with it.

use neckload::core::chain::kinematics::ChainKinematics;
use neckload::core::chain::millard::FiberForceLength;
use neckload::core::chain::paths::chain_paths;
use neckload::core::chain::statics::{
    passive_force_n, solve_chain, solve_chain_with, ChainLoads, ChainOptions,
};
use serde_json::Value;

mod common;

use common::{hyoid, hyoid_q as q_of, tol};

/// The OpenSim 4.6 reference these tests read.
fn reference() -> Value {
    common::hyoid_reference("passive.json")
}

use common::num as f;

#[test]
fn the_passive_fibre_force_length_curve_is_opensims() {
    let r = reference();
    let c = FiberForceLength::opensim_default();
    let xs = r["fiber_force_length"]["x"].as_array().expect("x");
    let ys = r["fiber_force_length"]["y"].as_array().expect("y");
    let worst = xs
        .iter()
        .zip(ys)
        .map(|(x, y)| (c.value(f(x)) - f(y)).abs())
        .fold(0.0, f64::max);
    println!("passive curve: worst {worst:.2e} at {} lengths", xs.len());
    // Measured: 2.2e-14.
    assert!(worst < tol::OPENSIM_PASSIVE, "{worst:e}");
}

#[test]
fn passive_forces_match_opensim_with_a_rigid_tendon() {
    let (m, r) = (hyoid(), reference());
    let (mut worst, mut largest) = (0.0f64, 0.0f64);
    for pose in r["poses"].as_array().expect("poses") {
        let kin = ChainKinematics::new(&m, &q_of(&m, pose)).unwrap_or_else(|e| panic!("{e}"));
        let paths = chain_paths(&m, &kin);
        for (i, mu) in m.muscles.iter().enumerate() {
            let ours = passive_force_n(mu, paths.length_mm[i]);
            let want = f(&pose["passive_fiber_force_along_tendon_n"][&mu.name]);
            worst = worst.max((ours - want).abs() / mu.max_isometric_force_n);
            largest = largest.max(want);
        }
    }
    println!("passive force along the tendon: worst {worst:.3e} of the maximum isometric force (largest {largest:.1} N)");
    assert!(largest > 10.0, "the poses stretch some muscle");
    // Measured: 2.9e-15.
    assert!(worst < tol::OPENSIM_PASSIVE, "{worst:e}");
}

#[test]
fn with_the_passive_force_the_pose_still_balances_and_the_active_part_shrinks() {
    let (m, r) = (hyoid(), reference());
    // The extended pose, where the hyoid group is stretched.
    let pose = &r["poses"][2];
    let q = q_of(&m, pose);
    let loads = ChainLoads::default();
    let on = ChainOptions {
        passive_fibres: true,
        ..ChainOptions::default()
    };
    let a = solve_chain(&m, ChainKinematics::new(&m, &q).expect("kin"), &loads).expect("solves");
    let b = solve_chain_with(&m, ChainKinematics::new(&m, &q).expect("kin"), &loads, &on)
        .expect("solves");
    assert!(a.passive_force_n.iter().all(|p| *p == 0.0));
    let passive: f64 = b.passive_force_n.iter().sum();
    assert!(passive > 50.0, "{passive} N of passive force");
    let (k, total) = common::worst_imbalance_nm(&b);
    assert!(
        total.abs() < tol::CHAIN_BALANCE_NM,
        "coordinate {k} off by {total} N·m"
    );
    for i in 0..m.muscles.len() {
        let t = b.activation[i] * b.full_force_n[i] + b.passive_force_n[i];
        assert!((b.force_n[i] - t).abs() < 1e-9);
    }
    let active = |s: &neckload::core::chain::statics::ChainSolution| -> f64 {
        s.activation
            .iter()
            .zip(&s.full_force_n)
            .map(|(a, f)| a * f)
            .sum()
    };
    println!(
        "extended pose: {passive:.1} N passive; active total {:.1} N without it, {:.1} N with it",
        active(&a),
        active(&b)
    );
    assert!(
        active(&b) < active(&a),
        "the stretched muscles' passive pull relieves the active"
    );
}
