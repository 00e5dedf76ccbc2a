//! Muscle capacity: cross-sections from 003 Table B3, maximum stress,
//! Thelen's force–length curve or 003 Table B2's (optimum and passive
//! element), and the every-line moment about C7–T1.

mod common;

use common::{straight, wrapped};
use neckload::core::capacity::{
    active_force_length, capacities, max_moments_c7t1_nm, neutral_lengths_mm, Stress,
};
use neckload::core::{Loads, Pose, Solution};

#[test]
fn thelen_curve_is_one_at_the_optimum_and_falls_off_symmetrically() {
    assert_eq!(active_force_length(1.0), 1.0);
    for d in [0.05, 0.1, 0.3, 0.5] {
        let (a, b) = (active_force_length(1.0 - d), active_force_length(1.0 + d));
        assert!((a - b).abs() < 1e-15 && a < 1.0);
    }
    // 002 eq. 3.1 with γ = 0.45: exp(−0.25/0.45) at ±50 %.
    assert!((active_force_length(1.5) - (-0.25f64 / 0.45).exp()).abs() < 1e-15);
}

#[test]
fn every_muscle_has_a_cross_section_and_full_capacity_in_neutral() {
    for m in [straight(), wrapped()] {
        let l0 = neutral_lengths_mm(&m, m.defaults.paths);
        let s = Solution::solve(&m, Pose::NEUTRAL, Loads::default_for(&m)).expect("valid");
        for (mi, c) in capacities(&m, &s, l0, Stress::Table003).iter().enumerate() {
            let c = c.expect("a cross-section for every line");
            let pcsa = m.muscles[mi].pcsa_cm2.expect("pcsa");
            assert!((c.isometric_n - pcsa * 50.0).abs() < 1e-9);
            assert!((c.length_norm - 1.0).abs() < 1e-12 && (c.force_length - 1.0).abs() < 1e-12);
        }
        // 46 N/cm² scales every capacity by 46/50.
        let a = capacities(&m, &s, l0, Stress::Table003);
        let b = capacities(&m, &s, l0, Stress::Specific002);
        for (x, y) in a.iter().zip(&b) {
            let (x, y) = (x.expect("cap"), y.expect("cap"));
            assert!((y.capacity_n / x.capacity_n - 0.92).abs() < 1e-12);
        }
    }
}

#[test]
fn a_muscle_stretched_or_shortened_has_less_capacity() {
    let m = wrapped();
    let l0 = neutral_lengths_mm(&m, m.defaults.paths);
    let s =
        Solution::solve(&m, Pose::from_deg(40.0, 0.0, 0.0), Loads::default_for(&m)).expect("ok");
    let caps = capacities(&m, &s, l0, Stress::Table003);
    let tr = m.muscle_id("FTRL").expect("FTRL");
    let c = caps[tr].expect("cap");
    // In flexion the trapezius is stretched: longer, and weaker.
    assert!(c.length_norm > 1.02, "{}", c.length_norm);
    assert!(c.force_length < 1.0 && (c.capacity_n - c.isometric_n * c.force_length).abs() < 1e-9);
    assert!((c.force_length - active_force_length(c.length_norm)).abs() < 1e-15);
}

#[test]
fn every_line_at_capacity_about_c7_t1_is_the_strengths_c7_t1_ceiling() {
    // Two computations of one number: the sum of every line's moment about
    // O at full capacity (no load) is the C7–T1 ceiling of the strength LP
    // (docs/validation.md §Strength), in extension and in flexion.
    use neckload::core::strength::{Principal, Push, StrengthSetup};
    for m in [straight(), wrapped()] {
        for stress in Stress::ALL {
            let (ext, flex) = max_moments_c7t1_nm(&m, stress).expect("neutral solves");
            let mut loads = neckload::core::Loads::default_for(&m);
            loads.acceleration_g = glam::DVec3::ZERO;
            let options = neckload::core::SolveOptions {
                stress,
                ..m.defaults
            };
            let s = StrengthSetup::new(
                &m,
                neckload::core::Pose::NEUTRAL,
                loads,
                &options,
                Push::Moment,
            )
            .expect("valid");
            let ceiling = |p| {
                *s.principal(p)
                    .ceilings
                    .last()
                    .expect("FR")
                    .as_ref()
                    .expect("bounded")
            };
            println!(
                "{} paths, {}: extension {ext:.1} N·m, flexion {flex:.1} N·m",
                m.defaults.paths.name(),
                stress.label()
            );
            assert!(
                (ceiling(Principal::Extension) - ext).abs() < 1e-6 * ext,
                "{ext}"
            );
            assert!(
                (ceiling(Principal::Flexion) - flex).abs() < 1e-6 * flex,
                "{flex}"
            );
            assert!(ext > flex, "extension {ext} ≤ flexion {flex}");
        }
    }
}

#[test]
fn the_003_curve_is_optimal_at_1_05_and_adds_the_passive_force() {
    use neckload::core::muscle::{capacity_factors, passive_force_length_003};
    use neckload::core::options::ForceLength;
    // 003 Table B2: Lopt = 1.05 rest lengths, Ksh = 3, Lmax = 0.6.
    let (a, p) = capacity_factors(ForceLength::Table003, 1.05);
    assert!((a - 1.0).abs() < 1e-12);
    assert!((p - ((0.25f64).exp() - 1.0) / (3f64.exp() - 1.0)).abs() < 1e-12);
    assert_eq!(passive_force_length_003(1.0), 0.0);
    assert_eq!(passive_force_length_003(0.8), 0.0);
    // At Lmax beyond rest the passive element gives the full isometric force.
    assert!((passive_force_length_003(1.6) - 1.0).abs() < 1e-12);
    // Thelen's curve has no passive part.
    assert_eq!(capacity_factors(ForceLength::Thelen, 1.3).1, 0.0);
    // In a solution: capacity = isometric × (active + passive), and the JSON
    // names the curve.
    let m = wrapped();
    let mut options = m.defaults;
    options.force_length = ForceLength::Table003;
    let sol = Solution::solve_with(
        &m,
        Pose::from_deg(40.0, 0.0, 0.0),
        Loads::default_for(&m),
        &options,
        &mut Default::default(),
    )
    .expect("valid");
    let caps = capacities(
        &m,
        &sol,
        neutral_lengths_mm(&m, options.paths),
        options.stress,
    );
    let ftrl = caps[m.muscle_id("FTRL").expect("FTRL").index()].expect("capacity");
    assert!(ftrl.length_norm > 1.2 && ftrl.passive > 0.1, "{ftrl:?}");
    assert!((ftrl.capacity_n - ftrl.isometric_n * (ftrl.force_length + ftrl.passive)).abs() < 1e-9);
    let json = serde_json::to_value(neckload::core::report::to_json(&m, &sol)).expect("json");
    assert_eq!(json["muscle_curve"], "003");
    assert!(json["capacity"][0]["passive"].as_f64().expect("passive") > 0.1);
}
