//! The paper's results: Table 1 and the qualitative claims of §3–§5 that the
//! reading of docs/model.md reproduces. Run with `--nocapture` to see the
//! comparison table.

mod common;

use common::straight;
use neckload::core::sweep::{self, SweepSpec};
use neckload::core::table1::{self, Table1Row};
use neckload::core::{Angle, Loads, Model, Pose, Solution};

fn sweep(m: &Model, angle: Angle, from: f64, to: f64, step: f64) -> Vec<Solution> {
    let spec = SweepSpec {
        angle,
        from_deg: from,
        to_deg: to,
        step_deg: step,
    };
    let sols = sweep::run(m, &m.defaults, Pose::NEUTRAL, Loads::default_for(m), spec)
        .expect("valid sweep");
    assert!(
        sols.iter().all(Solution::is_ok),
        "every single-angle pose solves"
    );
    sols
}

fn muscle(m: &Model, s: &Solution, name: &str) -> f64 {
    s.muscle_by_name(m, name).expect("muscle exists")
}

fn reaction(m: &Model, s: &Solution, name: &str) -> f64 {
    s.reaction_n(m, name).expect("solved").length()
}

fn argmin(sols: &[Solution], angle: Angle, f: impl Fn(&Solution) -> f64) -> f64 {
    let best = sols
        .iter()
        .min_by(|a, b| f(a).total_cmp(&f(b)))
        .expect("non-empty");
    best.kin.pose.deg(angle)
}

#[test]
fn table1_fr_within_20_percent_each_and_10_on_average_fk_20_on_average() {
    let m = straight();
    let rows = table1::compare(&m, &m.defaults).expect("Table 1 poses are valid");
    println!("{}", neckload::core::report::markdown::table1(&rows));
    for r in &rows {
        let d = r.fr_rel_diff().expect("solved");
        assert!(
            d.abs() < 0.20,
            "{}: FR off by {:.1} %",
            r.case.label,
            d * 100.0
        );
    }
    let fr = table1::mean_abs(&rows, Table1Row::fr_rel_diff);
    let fk = table1::mean_abs(&rows, Table1Row::fk_rel_diff);
    assert!(fr < 0.10, "mean |ΔFR| = {:.1} %", fr * 100.0);
    assert!(fk < 0.20, "mean |ΔFK| = {:.1} %", fk * 100.0);
    // The neutral pose, the reference of docs/model.md, to the newton.
    assert!((rows[0].fk_n.unwrap_or(0.0) - 71.4).abs() < 0.05);
    assert!((rows[0].fr_n.unwrap_or(0.0) - 129.6).abs() < 0.05);
}

#[test]
fn mean_fk_to_fr_ratio_is_about_one_to_two_point_two() {
    let m = straight();
    let rows = table1::compare(&m, &m.defaults).expect("valid");
    let ours = table1::mean_ratio(&rows, |r| r.fk_n.zip(r.fr_n));
    // Paper: 1:2.4 (Table 1 and §4); disc areas 1:2.5.
    assert!((2.0..2.4).contains(&ours), "mean FR/FK = {ours}");
}

#[test]
fn no_muscle_force_on_the_atlas_in_neutral_or_anywhere_in_flexion_extension() {
    let m = straight();
    let atlas = ["FSC1L", "FSC1R", "FLC1L", "FLC1R"];
    for s in sweep(&m, Angle::Beta, -89.0, 45.0, 0.5) {
        for n in atlas {
            assert!(
                muscle(&m, &s, n).abs() < 1e-9,
                "{n} = {} at β = {}",
                muscle(&m, &s, n),
                s.kin.pose.deg(Angle::Beta)
            );
        }
        // "The forces FK and FT are sufficient to equilibrate the load FN."
        assert!(s.ligament_by_name(&m, "FT").is_some());
    }
}

#[test]
fn trapezius_sum_is_26_n_in_neutral() {
    let m = straight();
    let s = Solution::solve(&m, Pose::NEUTRAL, Loads::default_for(&m)).expect("valid");
    let sum = muscle(&m, &s, "FTRL") + muscle(&m, &s, "FTRR");
    assert!(
        (sum - 26.0).abs() < 0.5,
        "FTRL + FTRR = {sum} (paper 26 N, §4)"
    );
}

#[test]
fn fr_is_smallest_near_30_degrees_of_extension() {
    let m = straight();
    let sols = sweep(&m, Angle::Beta, -89.0, 45.0, 0.5);
    let at = argmin(&sols, Angle::Beta, |s| reaction(&m, s, "FR"));
    // Paper §3, §5: β ≈ −30°; this reading: −33.5°.
    assert!((-36.0..=-28.0).contains(&at), "FR smallest at β = {at}");
}

#[test]
fn ft_is_smallest_in_moderate_flexion() {
    let m = straight();
    let sols = sweep(&m, Angle::Beta, -89.0, 45.0, 0.5);
    let at = argmin(&sols, Angle::Beta, |s| {
        s.ligament_by_name(&m, "FT").unwrap_or(0.0).abs()
    });
    assert!(
        (5.0..=25.0).contains(&at),
        "|FT| smallest at β = {at} (paper: moderate flexion)"
    );
    // And FT grows in flexion beyond it and in extension.
    let ft = |b: f64| {
        sols.iter()
            .find(|s| (s.kin.pose.deg(Angle::Beta) - b).abs() < 1e-6)
            .map(|s| s.ligament_by_name(&m, "FT").unwrap_or(0.0).abs())
            .expect("pose")
    };
    assert!(ft(45.0) > ft(at) + 5.0 && ft(-40.0) > ft(at) + 5.0);
}

#[test]
fn right_sternocleidomastoid_enters_from_about_30_degrees_of_rotation_and_forces_then_rise() {
    let m = straight();
    let sols = sweep(&m, Angle::Gamma, 0.0, 98.0, 0.5);
    let onset = sols
        .iter()
        .find(|s| muscle(&m, s, "FSCMR") > 1e-6)
        .map(|s| s.kin.pose.deg(Angle::Gamma))
        .expect("FSCMR enters");
    assert!(
        (25.0..=35.0).contains(&onset),
        "FSCMR enters at γ = {onset}"
    );
    // Forces then rise fast: FN from 25° to 45° rises far more than from 0° to 25°.
    let fn_at = |g: f64| {
        sols.iter()
            .find(|s| (s.kin.pose.deg(Angle::Gamma) - g).abs() < 1e-6)
            .map(|s| reaction(&m, s, "FN"))
            .expect("pose")
    };
    assert!(fn_at(45.0) - fn_at(25.0) > 5.0 * (fn_at(25.0) - fn_at(0.0)).abs());
}

#[test]
fn below_35_degrees_of_rotation_the_trapezii_trade_force_with_a_nearly_constant_sum() {
    let m = straight();
    let sols = sweep(&m, Angle::Gamma, 0.0, 25.0, 0.5);
    let sum0 = muscle(&m, &sols[0], "FTRL") + muscle(&m, &sols[0], "FTRR");
    for w in sols.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        assert!(muscle(&m, b, "FTRR") > muscle(&m, a, "FTRR"), "FTRR rises");
        assert!(muscle(&m, b, "FTRL") < muscle(&m, a, "FTRL"), "FTRL falls");
        let sum = muscle(&m, b, "FTRL") + muscle(&m, b, "FTRR");
        assert!(
            (sum - sum0).abs() < 0.1 * sum0,
            "sum {sum} vs {sum0} at γ = {}",
            b.kin.pose.deg(Angle::Gamma)
        );
    }
}

#[test]
fn rectus_capitis_is_never_needed_in_axial_rotation() {
    let m = straight();
    for s in sweep(&m, Angle::Gamma, -98.0, 98.0, 0.5) {
        assert!(
            muscle(&m, &s, "FRC").abs() < 1e-9,
            "FRC at γ = {}",
            s.kin.pose.deg(Angle::Gamma)
        );
    }
}

#[test]
fn rectus_capitis_is_needed_beyond_about_17_degrees_of_lateral_flexion() {
    let m = straight();
    let sols = sweep(&m, Angle::Alpha, 0.0, 55.0, 0.25);
    let onset = sols
        .iter()
        .find(|s| muscle(&m, s, "FRC") > 1e-6)
        .map(|s| s.kin.pose.deg(Angle::Alpha))
        .expect("FRC enters");
    // Paper §3: "more than 16°".
    assert!((14.0..=20.0).contains(&onset), "FRC enters at α = {onset}");
    // And it is symmetric: the same to the right.
    let r = Solution::solve(&m, Pose::from_deg(0.0, -30.0, 0.0), Loads::default_for(&m))
        .expect("valid");
    let l =
        Solution::solve(&m, Pose::from_deg(0.0, 30.0, 0.0), Loads::default_for(&m)).expect("valid");
    assert!((muscle(&m, &r, "FRC") - muscle(&m, &l, "FRC")).abs() < 1e-9);
    assert!((muscle(&m, &r, "FSCML") - muscle(&m, &l, "FSCMR")).abs() < 1e-9);
}

#[test]
fn lateral_flexion_forces_rise_rapidly() {
    let m = straight();
    let f = |a: f64| {
        let s = Solution::solve(&m, Pose::from_deg(0.0, a, 0.0), Loads::default_for(&m))
            .expect("valid");
        (
            reaction(&m, &s, "FN"),
            reaction(&m, &s, "FK"),
            reaction(&m, &s, "FR"),
        )
    };
    let (n0, k0, r0) = f(0.0);
    let (n50, k50, r50) = f(50.0);
    assert!(n50 > 3.0 * n0 && k50 > 3.0 * k0 && r50 > 2.5 * r0);
}

/// The known deviations of docs/model.md, pinned so that a change shows.
#[test]
fn known_deviations_stay_as_documented() {
    let m = straight();
    let sols = sweep(&m, Angle::Beta, -89.0, 0.0, 0.5);
    // FN is smallest (TC above B) near β = −69°, not −55° as §3 says.
    let at = argmin(&sols, Angle::Beta, |s| reaction(&m, s, "FN"));
    assert!((-72.0..=-66.0).contains(&at), "FN smallest at β = {at}");
    // Trapezius in extreme flexion ≈ 27–29 N, not 36 N (§4).
    let s =
        Solution::solve(&m, Pose::from_deg(45.0, 0.0, 0.0), Loads::default_for(&m)).expect("valid");
    let t = muscle(&m, &s, "FTRL") + muscle(&m, &s, "FTRR");
    assert!((26.0..30.0).contains(&t), "trapezius at β = 45°: {t}");
}
