//! The rest of the paper's qualitative claims (docs/model.md §Claims and
//! §Known deviations): each reproduced, or a deviation pinned at the numbers
//! the document gives. Straight lines of action, as in the paper.

mod common;

use common::straight;
use glam::DVec3;
use neckload::core::{Loads, Model, Pose, Solution};

fn solve(m: &Model, b: f64, a: f64, g: f64) -> Solution {
    let s = Solution::solve(m, Pose::from_deg(b, a, g), Loads::default_for(m)).expect("valid");
    assert!(s.is_ok(), "β {b} α {a} γ {g} solves");
    s
}

fn muscle(m: &Model, s: &Solution, name: &str) -> f64 {
    s.muscle_by_name(m, name).expect("muscle exists")
}

fn reaction(m: &Model, s: &Solution, name: &str) -> f64 {
    s.reaction_n(m, name).expect("solved").length()
}

/// The sum of a muscle's pulls on the head (N), and their moment about B.
fn on_head(m: &Model, s: &Solution, names: &[&str]) -> (DVec3, DVec3) {
    let b = s.kin.points_mm[m.point_id("B").expect("B")];
    s.forces_on_step(m, 0)
        .iter()
        .filter(|f| names.contains(&f.name))
        .fold((DVec3::ZERO, DVec3::ZERO), |(f, mo), a| {
            (f + a.vector_n, mo + (a.point_mm - b).cross(a.vector_n))
        })
}

#[test]
fn below_35_degrees_of_rotation_the_trapezius_pair_pulls_vertically() {
    // §3: "Their sum is almost constant and in the vertical direction."
    let m = straight();
    for g in [0.0, 10.0, 20.0, 25.0, 30.0, 34.0] {
        let s = solve(&m, 0.0, 0.0, g);
        let (f, _) = on_head(&m, &s, &["FTRL", "FTRR"]);
        let off = f.angle_between(-DVec3::Z).to_degrees();
        assert!(off < 3.0, "γ = {g}: {off:.1}° from vertical");
    }
    // Constant within 6 % up to 25° (24.9 → 23.5 N), falling beyond as the
    // sternocleidomastoids take over (20.9 N at 30°).
    let sum = |g| {
        on_head(&m, &solve(&m, 0.0, 0.0, g), &["FTRL", "FTRR"])
            .0
            .length()
    };
    assert!((sum(25.0) / sum(0.0) - 1.0).abs() < 0.06);
    assert!(sum(30.0) < 0.9 * sum(0.0));
}

#[test]
fn beyond_35_degrees_both_sternocleidomastoids_act() {
    // §3: for greater rotations (to the left) the right SCM turns the head
    // and the left one balances it in the frontal plane.
    let m = straight();
    for g in [35.0, 40.0, 50.0, 60.0, 75.0] {
        let s = solve(&m, 0.0, 0.0, g);
        let (l, r) = (muscle(&m, &s, "FSCML"), muscle(&m, &s, "FSCMR"));
        assert!(l > 10.0 && r > 10.0, "γ = {g}: FSCML {l:.1}, FSCMR {r:.1}");
    }
}

#[test]
fn in_lateral_flexion_the_sternocleidomastoid_extends_the_head_at_b_and_relieves_the_trapezius() {
    // §3: SL and SR lie dorsal of B, so the SCM gives a moment about the
    // y-axis that relieves the trapezius (an extensor at B).
    let m = straight();
    for a in [10.0, 20.0, 30.0, 40.0, 50.0] {
        let s = solve(&m, 0.0, a, 0.0);
        let (_, scm) = on_head(&m, &s, &["FSCML", "FSCMR"]);
        let (_, trap) = on_head(&m, &s, &["FTRL", "FTRR"]);
        assert!(
            scm.y < -1.0,
            "α = {a}: SCM moment about y at B {:.0} N·mm",
            scm.y
        );
        assert!(trap.y < 0.0, "the trapezius extends too");
    }
}

#[test]
fn deviations_in_flexion_lateral_flexion_and_extension_stay_as_documented() {
    let m = straight();
    // Abstract: "during flexion muscle forces and joint reaction forces
    // increase". FR and the C2–thorax muscles do; FN stays, FK falls.
    let (n, f) = (solve(&m, 0.0, 0.0, 0.0), solve(&m, 45.0, 0.0, 0.0));
    assert!(reaction(&m, &f, "FR") > 2.0 * reaction(&m, &n, "FR"));
    assert!(
        (reaction(&m, &n, "FK") - 71.4).abs() < 0.1 && (reaction(&m, &f, "FK") - 61.7).abs() < 0.1
    );
    assert!((reaction(&m, &f, "FN") - reaction(&m, &n, "FN")).abs() < 1.0);
    // §5: "(except FT)" in lateral flexion: our |FT| rises 13.4 → 83.3 N.
    let ft = |a| {
        solve(&m, 0.0, a, 0.0)
            .ligament_by_name(&m, "FT")
            .expect("FT")
            .abs()
    };
    assert!((ft(0.0) - 13.4).abs() < 0.1 && (ft(50.0) - 83.3).abs() < 0.1);
    // §5: FN and FK smallest at 55° of extension; ours at β = −69° (45.0 and
    // 44.3 N), where TC is above B.
    let mut best = (f64::INFINITY, 0.0);
    for k in 0..=178 {
        let b = -89.0 + 0.5 * f64::from(k);
        if b > 0.0 {
            break;
        }
        let v = reaction(&m, &solve(&m, b, 0.0, 0.0), "FK");
        if v < best.0 {
            best = (v, b);
        }
    }
    assert!(
        (best.1 + 69.0).abs() <= 1.0 && (best.0 - 44.3).abs() < 0.1,
        "FK smallest {best:?}"
    );
}

#[test]
fn the_mastoid_points_at_x_minus_8_fit_table_1_worse() {
    use neckload::core::model::BUILTIN_MODEL_TOML;
    use neckload::core::options::PathMode;
    use neckload::core::table1;
    let mut text = BUILTIN_MODEL_TOML.to_string();
    for side in ["SL", "SR"] {
        let from = format!("{{ name = \"{side}\", body = \"C0\", xyz_mm = [-0.8,");
        assert!(text.contains(&from));
        text = text.replacen(
            &from,
            &format!("{{ name = \"{side}\", body = \"C0\", xyz_mm = [-8.0,"),
            1,
        );
    }
    let m8 = Model::from_toml(&text, "x-8.toml").expect("loads");
    let m = straight();
    let mean_fr = |m: &Model| {
        let rows = table1::compare(m, &m.defaults.with_paths(PathMode::Paper)).expect("valid");
        table1::mean_abs(&rows, table1::Table1Row::fr_rel_diff)
    };
    let (a, b) = (mean_fr(&m), mean_fr(&m8));
    assert!(
        (a - 0.074).abs() < 0.001 && (b - 0.087).abs() < 0.001,
        "{a} {b}"
    );
    // FRC's onset in lateral flexion: 17.0° (−0.8) and 16.5° (−8), 0.25° steps.
    let onset = |m: &Model| {
        (0..=220)
            .map(|k| 0.25 * f64::from(k))
            .find(|a| muscle(m, &solve(m, 0.0, *a, 0.0), "FRC") > 1e-6)
            .expect("FRC enters")
    };
    assert_eq!((onset(&m), onset(&m8)), (17.0, 16.5));
}
