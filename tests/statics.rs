//! Statics: equilibrium of every free body, homogeneity, infeasible poses.

mod common;

use common::{straight, wrapped, Rng, FORCE_TOL_N, MOMENT_TOL_NMM};
use glam::DVec3;
use neckload::core::model::Unknown;
use neckload::core::report;
use neckload::core::{Loads, Pose, Solution, Status};

#[test]
fn every_solved_body_is_in_equilibrium_at_random_poses_and_loads() {
    // Wrapped paths leave extreme rotations without a tension-only
    // equilibrium (docs/model.md §Wrap surfaces), so fewer poses solve.
    for (m, min_solved) in [(straight(), 4000), (wrapped(), 3000)] {
        equilibrium_at_random_poses(&m, min_solved);
    }
}

fn equilibrium_at_random_poses(m: &neckload::core::Model, min_solved: usize) {
    let m = m.clone();
    let mut rng = Rng::new(2024);
    let (mut solved, mut infeasible) = (0, 0);
    for _ in 0..5000 {
        let pose = rng.pose(&m);
        let loads = rng.loads();
        let s = Solution::solve(&m, pose, loads).expect("valid input");
        for (si, st) in s.steps.iter().enumerate() {
            if st.is_none() {
                continue;
            }
            let (f, mo) = s.residual(&m, si);
            assert!(
                f.length() < FORCE_TOL_N,
                "step {si} force residual {f} at {pose:?} {loads:?}"
            );
            assert!(
                mo.length() < MOMENT_TOL_NMM,
                "step {si} moment residual {mo} at {pose:?} {loads:?}"
            );
        }
        // Muscles only pull; nothing is NaN.
        for (i, v) in s.muscle_n.iter().enumerate() {
            assert!(
                v.is_finite() && *v >= -1e-6,
                "muscle {} = {v}",
                m.muscles[i].name
            );
        }
        assert!(s.ligament_n.iter().all(|v| v.is_finite()));
        if s.is_ok() {
            solved += 1;
        } else {
            infeasible += 1;
        }
    }
    assert!(
        solved > min_solved,
        "solved {solved}, infeasible {infeasible}"
    );
}

#[test]
fn equilibrium_recomputed_from_the_json_alone() {
    for m in [straight(), wrapped()] {
        equilibrium_from_json(&m);
    }
}

fn equilibrium_from_json(m: &neckload::core::Model) {
    let m = m.clone();
    let mut rng = Rng::new(99);
    for _ in 0..300 {
        let s = Solution::solve(&m, rng.pose(&m), rng.loads()).expect("valid");
        let v = serde_json::to_value(report::to_json(&m, &s)).expect("json");
        for body in v["bodies"].as_array().expect("bodies") {
            let (mut f, mut mo) = (DVec3::ZERO, DVec3::ZERO);
            for force in body["forces"].as_array().expect("forces") {
                let vec = |k: &str| {
                    let a = force[k].as_array().expect("array");
                    DVec3::new(
                        a[0].as_f64().expect("x"),
                        a[1].as_f64().expect("y"),
                        a[2].as_f64().expect("z"),
                    )
                };
                let (fv, p) = (vec("vector_n"), vec("point_mm"));
                f += fv;
                mo += p.cross(fv);
                assert!(
                    (fv.length() - force["magnitude_n"].as_f64().expect("magnitude")).abs() < 1e-9
                );
            }
            assert!(
                f.length() < FORCE_TOL_N && mo.length() < MOMENT_TOL_NMM,
                "{}: {f} {mo}",
                body["name"]
            );
        }
    }
}

#[test]
fn each_muscle_pulls_its_two_bodies_towards_each_other() {
    let m = straight();
    let s = Solution::solve(&m, Pose::from_deg(20.0, 30.0, 40.0), Loads::default_for(&m))
        .expect("valid");
    assert!(s.is_ok());
    for (mi, muscle) in m.muscles.iter().enumerate() {
        let mut found = Vec::new();
        for si in 0..m.steps.len() {
            for f in s.forces_on_step(&m, si) {
                if f.name == muscle.name {
                    found.push((f.vector_n, f.point_mm));
                }
            }
        }
        let ends: Vec<neckload::core::ids::PointId> = muscle
            .points
            .iter()
            .filter(|p| m.points[**p].body != neckload::core::ids::BodyId::GROUND)
            .copied()
            .collect();
        assert_eq!(found.len(), ends.len(), "{}", muscle.name);
        for (v, p) in &found {
            assert!((v.length() - s.muscle_n[mi]).abs() < 1e-9);
            // Pull: towards the other attachment.
            let other = muscle
                .points
                .iter()
                .map(|q| s.kin.points_mm[*q])
                .find(|q| q.distance(*p) > 1e-9)
                .expect("other end");
            assert!(v.dot(other - *p) >= -1e-9, "{} pushes", muscle.name);
        }
        if found.len() == 2 {
            assert!(
                (found[0].0 + found[1].0).length() < 1e-9,
                "{}: action ≠ −reaction",
                muscle.name
            );
        }
    }
}

#[test]
fn scaling_every_load_scales_every_force() {
    let m = straight();
    let mut rng = Rng::new(5);
    for _ in 0..500 {
        let pose = rng.pose(&m);
        let loads = rng.loads();
        let k = rng.range(0.1, 4.0);
        let a = Solution::solve(&m, pose, loads).expect("valid");
        let b = Solution::solve(&m, pose, loads.scaled(k)).expect("valid");
        assert_eq!(a.status, b.status);
        let scale = a
            .muscle_n
            .iter()
            .chain(&a.ligament_n)
            .fold(1.0f64, |x, v| x.max(v.abs()));
        for (x, y) in a
            .muscle_n
            .iter()
            .zip(&b.muscle_n)
            .chain(a.ligament_n.iter().zip(&b.ligament_n))
        {
            assert!((x * k - y).abs() < 1e-9 * scale * k, "{x}·{k} ≠ {y}");
        }
        for (x, y) in a.steps.iter().zip(&b.steps) {
            match (x, y) {
                (Some(x), Some(y)) => {
                    assert_eq!(x.chosen, y.chosen);
                    assert!((x.reaction_n * k - y.reaction_n).length() < 1e-9 * scale * k);
                }
                (None, None) => {}
                _ => panic!("one solved, one not"),
            }
        }
    }
}

#[test]
fn a_pose_without_tension_only_equilibrium_is_reported_not_nan() {
    let m = straight();
    // Pulled upwards (−1 G) in full axial rotation: the lower neck has no
    // tension-only balance.
    let loads = Loads {
        acceleration_g: DVec3::new(0.0, 0.0, -1.0),
        ..Loads::default_for(&m)
    };
    let s = Solution::solve(&m, Pose::from_deg(0.0, 0.0, 98.0), loads).expect("valid input");
    assert_eq!(
        s.status,
        Status::Infeasible {
            step: neckload::core::ids::StepId(2)
        }
    );
    assert!(s.steps[0].is_some() && s.steps[1].is_some() && s.steps[2].is_none());
    let msg = report::status_message(&m, &s).expect("message");
    assert!(msg.contains("C2-C7") && msg.contains("only pull"), "{msg}");
    let json = serde_json::to_value(report::to_json(&m, &s)).expect("json");
    assert_eq!(json["status"], "infeasible");
    assert_eq!(json["steps"][2]["status"], "infeasible");
    assert!(json["steps"][2]["chosen"].is_null());
    let fr = json["forces"]
        .as_array()
        .expect("forces")
        .iter()
        .find(|f| f["name"] == "FR")
        .expect("FR")
        .clone();
    assert!(fr["value_n"].is_null());
    // The text report says so plainly.
    assert!(report::to_text(&m, &s).contains("INFEASIBLE"));
    // Head step infeasible: later steps are "not_solved".
    let s = Solution::solve(&m, Pose::from_deg(-89.0, 0.0, 98.0), loads).expect("valid input");
    assert_eq!(
        s.status,
        Status::Infeasible {
            step: neckload::core::ids::StepId(0)
        }
    );
    let json = serde_json::to_value(report::to_json(&m, &s)).expect("json");
    assert_eq!(json["steps"][1]["status"], "not_solved");
    assert_eq!(json["bodies"].as_array().map(Vec::len), Some(0));
}

#[test]
fn zero_load_gives_zero_forces() {
    let m = straight();
    let loads = Loads {
        head_weight_n: 0.0,
        ..Loads::default_for(&m)
    };
    let s = Solution::solve(&m, Pose::from_deg(10.0, 10.0, 10.0), loads).expect("valid");
    assert!(s.is_ok());
    assert!(s.muscle_n.iter().all(|v| *v == 0.0));
    assert!(s
        .steps
        .iter()
        .flatten()
        .all(|r| r.reaction_n.length() == 0.0));
}

#[test]
fn bad_loads_are_errors_with_a_message() {
    let m = straight();
    let base = Loads::default_for(&m);
    let cases = [
        (
            Loads {
                head_weight_n: -1.0,
                ..base
            },
            "head weight",
        ),
        (
            Loads {
                head_weight_n: f64::NAN,
                ..base
            },
            "not a finite",
        ),
        (
            Loads {
                acceleration_g: DVec3::new(0.0, 0.0, 21.0),
                ..base
            },
            "20 G",
        ),
        (
            Loads {
                acceleration_g: DVec3::new(f64::INFINITY, 0.0, 1.0),
                ..base
            },
            "not a finite",
        ),
        (
            Loads {
                helmet: Some(neckload::core::Helmet {
                    mass_kg: -2.0,
                    com_head_mm: DVec3::ZERO,
                }),
                ..base
            },
            "helmet mass",
        ),
        (
            Loads {
                helmet: Some(neckload::core::Helmet {
                    mass_kg: 1.0,
                    com_head_mm: DVec3::new(f64::NAN, 0.0, 0.0),
                }),
                ..base
            },
            "helmet centre",
        ),
    ];
    for (l, words) in cases {
        let e = Solution::solve(&m, Pose::NEUTRAL, l).expect_err("rejected");
        assert!(e.to_string().contains(words), "{e} should mention {words}");
    }
}

#[test]
fn a_helmet_forward_of_tc_raises_the_dorsal_muscle_forces() {
    let m = straight();
    let base = Loads::default_for(&m);
    let plain = Solution::solve(&m, Pose::NEUTRAL, base).expect("valid");
    let helmet = Loads {
        helmet: Some(neckload::core::Helmet {
            mass_kg: 1.5,
            com_head_mm: DVec3::new(90.0, 0.0, 200.0),
        }),
        ..base
    };
    let with = Solution::solve(&m, Pose::NEUTRAL, helmet).expect("valid");
    let trap = |s: &Solution| {
        s.muscle_by_name(&m, "FTRL").unwrap_or(0.0) + s.muscle_by_name(&m, "FTRR").unwrap_or(0.0)
    };
    assert!(
        trap(&with) > trap(&plain) * 1.2,
        "{} vs {}",
        trap(&with),
        trap(&plain)
    );
    // Gz = 9 multiplies everything by 9 (homogeneity).
    let g9 = Solution::solve(
        &m,
        Pose::NEUTRAL,
        Loads {
            acceleration_g: DVec3::new(0.0, 0.0, 9.0),
            ..base
        },
    )
    .expect("valid");
    assert!((trap(&g9) - 9.0 * trap(&plain)).abs() < 1e-9);
    // Contacts are chosen from the free-sign set.
    assert!(matches!(
        plain.steps[1].map(|s| s.chosen[0]),
        Some(Unknown::Ligament(0))
    ));
}

#[test]
fn segment_weights_load_the_lower_steps_only_and_keep_equilibrium() {
    let m = straight();
    assert_eq!(m.segments.len(), 7, "C1 … C7 (001 Table 4.1)");
    let total_kg: f64 = m.segments.iter().map(|s| s.mass_kg).sum();
    assert!((total_kg - 1.63).abs() < 1e-9, "m1 … m7 sum to 1.63 kg");
    let base = Loads::default_for(&m);
    let with = Loads {
        segment_weights: true,
        ..base
    };
    let a = Solution::solve(&m, Pose::NEUTRAL, base).expect("valid");
    let b = Solution::solve(&m, Pose::NEUTRAL, with).expect("valid");
    let r = |s: &Solution, n: &str| s.reaction_n(&m, n).expect("solved").length();
    // The head carries no segment: FN is unchanged.
    assert!((r(&a, "FN") - r(&b, "FN")).abs() < 1e-9);
    // FR carries at least the weight of C2–C7 (1.41 kg) more.
    let c2_c7 = 1.41 * neckload::core::statics::STANDARD_GRAVITY_M_S2;
    assert!(
        r(&b, "FR") - r(&a, "FR") > c2_c7,
        "{} vs {}",
        r(&b, "FR"),
        r(&a, "FR")
    );
    assert!(r(&b, "FK") > r(&a, "FK"));
    // Equilibrium with the segment weights at random poses and loads.
    let mut rng = Rng::new(77);
    for _ in 0..1000 {
        let pose = rng.pose(&m);
        let loads = Loads {
            segment_weights: true,
            ..rng.loads()
        };
        let s = Solution::solve(&m, pose, loads).expect("valid");
        for si in 0..m.steps.len() {
            if s.steps[si].is_some() {
                let (f, mo) = s.residual(&m, si);
                assert!(f.length() < FORCE_TOL_N && mo.length() < MOMENT_TOL_NMM);
            }
        }
    }
}
