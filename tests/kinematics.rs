//! Kinematics: the coupling laws' sums, rigid bodies, the neutral pose.

mod common;

use common::{straight, Rng};
use neckload::core::{Angle, InputError, Kinematics, Pose};

fn coord(m: &neckload::core::Model, k: &Kinematics, name: &str) -> f64 {
    k.coordinates[m.coupling_id(name).expect("coordinate exists")]
}

#[test]
fn sagittal_laws_sum_to_beta_over_the_whole_range() {
    let m = straight();
    let r = m.range(Angle::Beta);
    let n = 1341;
    for i in 0..n {
        let beta = r.min_deg + (r.max_deg - r.min_deg) * i as f64 / (n - 1) as f64;
        let k = Kinematics::new(&m, Pose::from_deg(beta, 0.0, 0.0)).expect("in range");
        let sum = coord(&m, &k, "lambda")
            + coord(&m, &k, "mu")
            + coord(&m, &k, "nu")
            + coord(&m, &k, "phi");
        assert!((sum - beta).abs() < 1e-9, "β = {beta}: Δλ+Δμ+Δν+Δφ = {sum}");
        // The head's net rotation is β itself in the sagittal plane.
        let head = m.body_id("C0").expect("C0");
        assert!((k.net_rotation_rad(head).to_degrees() - beta.abs()).abs() < 1e-9);
    }
}

#[test]
fn lateral_and_axial_laws_sum_to_alpha_and_gamma() {
    let m = straight();
    let mut rng = Rng::new(7);
    for _ in 0..2000 {
        let p = rng.pose(&m);
        let k = Kinematics::new(&m, p).expect("in range");
        let t = coord(&m, &k, "theta1") + coord(&m, &k, "theta2") + coord(&m, &k, "theta3");
        assert!(
            (t - p.deg(Angle::Alpha)).abs() < 1e-9,
            "θ sum {t} vs α {}",
            p.deg(Angle::Alpha)
        );
        let r = coord(&m, &k, "rho1") + coord(&m, &k, "rho2");
        assert!(
            (r - p.deg(Angle::Gamma)).abs() < 1e-9,
            "ρ sum {r} vs γ {}",
            p.deg(Angle::Gamma)
        );
    }
}

#[test]
fn oe_length_follows_the_paper() {
    let m = straight();
    for (beta, oe) in [
        (0.0, 105.0),
        (8.0, 105.0),
        (45.0, 110.0),
        (-37.0, 100.0),
        (26.5, 107.5),
    ] {
        let k = Kinematics::new(&m, Pose::from_deg(beta, 0.0, 0.0)).expect("in range");
        assert!(
            (coord(&m, &k, "oe_length") - oe).abs() < 1e-12,
            "β = {beta}"
        );
        // E moves along OE by OE(β) − 105 mm from Table 2's |OE| = 104.06 mm.
        let e = k.points_mm[m.point_id("E").expect("E")];
        let table2 = (35.0f64 * 35.0 + 98.0 * 98.0).sqrt();
        assert!(
            (e.length() - (table2 + oe - 105.0)).abs() < 1e-9,
            "β = {beta}: |OE| = {}",
            e.length()
        );
    }
}

#[test]
fn neutral_pose_reproduces_table_2_exactly() {
    let m = straight();
    let k = Kinematics::new(&m, Pose::NEUTRAL).expect("neutral");
    for (p, x) in m.points.iter().zip(&k.points_mm) {
        assert_eq!(*x, p.neutral_mm, "point {}", p.name);
    }
    // A few values straight from Table 2.
    let at = |n: &str| k.points_mm[m.point_id(n).expect("point")].to_array();
    assert_eq!(at("TC"), [71.0, 0.0, 162.0]);
    assert_eq!(at("SR"), [-0.8, -60.0, 146.0]);
    assert_eq!(at("C1DL"), [16.0, 5.0, 127.0]);
    assert_eq!(at("ASR"), [15.0, -75.0, 0.0]);
}

#[test]
fn every_body_moves_rigidly_at_random_combined_poses() {
    let m = straight();
    let neutral = Kinematics::new(&m, Pose::NEUTRAL).expect("neutral");
    let mut rng = Rng::new(42);
    for _ in 0..3000 {
        let p = rng.pose(&m);
        let k = Kinematics::new(&m, p).expect("in range");
        for b in 0..m.bodies.len() {
            let ids: Vec<usize> = (0..m.points.len())
                .filter(|&i| m.points[i].body.index() == b)
                .collect();
            for (ai, &i) in ids.iter().enumerate() {
                for &j in &ids[ai + 1..] {
                    let d0 = neutral.points_mm[i].distance(neutral.points_mm[j]);
                    let d = k.points_mm[i].distance(k.points_mm[j]);
                    assert!(
                        (d - d0).abs() < 1e-9,
                        "body {} points {} {}: {d0} → {d}",
                        m.bodies[b].name,
                        m.points[i].name,
                        m.points[j].name
                    );
                }
            }
        }
        // The thorax does not move.
        let o = m.point_id("ATRL").expect("ATRL");
        assert_eq!(k.points_mm[o], neutral.points_mm[o]);
    }
}

#[test]
fn signs_follow_the_paper() {
    let m = straight();
    let tc = m.point_id("TC").expect("TC");
    let at = |b, a, g| {
        Kinematics::new(&m, Pose::from_deg(b, a, g))
            .expect("in range")
            .points_mm[tc]
    };
    // Flexion lowers the face; extension raises it.
    assert!(at(30.0, 0.0, 0.0).z < 162.0 - 5.0);
    assert!(at(-30.0, 0.0, 0.0).x < 71.0 - 5.0);
    // + lateral flexion and + axial rotation are to the left (+y).
    assert!(at(0.0, 30.0, 0.0).y > 10.0);
    assert!(at(0.0, 0.0, 30.0).y > 10.0);
    // The net head rotation is close to, but not exactly, α or γ (tilted axes).
    let head = m.body_id("C0").expect("C0");
    let net = |b, a, g| {
        Kinematics::new(&m, Pose::from_deg(b, a, g))
            .expect("ok")
            .net_rotation_rad(head)
            .to_degrees()
    };
    let a50 = net(0.0, 50.0, 0.0);
    let g75 = net(0.0, 0.0, 75.0);
    assert!((a50 - 49.9).abs() < 0.1, "α = 50° turns the head {a50}°");
    assert!((g75 - 73.9).abs() < 0.1, "γ = 75° turns the head {g75}°");
}

#[test]
fn angles_outside_the_ranges_are_errors() {
    let m = straight();
    for (p, angle) in [
        (Pose::from_deg(46.0, 0.0, 0.0), Angle::Beta),
        (Pose::from_deg(-90.0, 0.0, 0.0), Angle::Beta),
        (Pose::from_deg(0.0, 56.0, 0.0), Angle::Alpha),
        (Pose::from_deg(0.0, 0.0, -99.0), Angle::Gamma),
    ] {
        match Kinematics::new(&m, p) {
            Err(InputError::AngleOutOfRange {
                angle: a,
                min_deg,
                max_deg,
                ..
            }) => {
                assert_eq!(a, angle);
                assert!(min_deg < max_deg);
            }
            other => panic!("expected an out-of-range error, got {other:?}"),
        }
    }
    let e = Kinematics::new(&m, Pose::from_deg(f64::NAN, 0.0, 0.0)).expect_err("NaN");
    assert!(e.to_string().contains("not a finite number"), "{e}");
    let e = Kinematics::new(&m, Pose::from_deg(50.0, 0.0, 0.0)).expect_err("50");
    assert!(e.to_string().contains("-89° to 45°"), "{e}");
    // The range ends themselves are fine.
    assert!(Kinematics::new(&m, Pose::from_deg(45.0, -55.0, 98.0)).is_ok());
    assert!(Kinematics::new(&m, Pose::from_deg(-89.0, 55.0, -98.0)).is_ok());
}
