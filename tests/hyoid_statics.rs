//! HYOID 1.2's statics against OpenSim 4.6: the active force–length
//! curve, each muscle's force at full activation, and static optimisation
//! (tests/reference/hyoid/static_optimisation.json, written by
//! tests/reference/hyoid/make_reference.py).

use neckload::core::chain::millard::ActiveForceLength;
use serde_json::Value;

mod common;

use common::{hyoid, hyoid_q as q_of, tol};

/// The OpenSim 4.6 reference these tests read.
fn reference() -> Value {
    common::hyoid_reference("static_optimisation.json")
}

use common::num as f;

#[test]
fn the_active_force_length_curve_is_opensims() {
    let r = reference();
    let curve = ActiveForceLength::new([0.4441, 0.73, 1.8123, 0.8616, 0.0]);
    let xs = r["active_force_length"]["x"].as_array().expect("x");
    let ys = r["active_force_length"]["y"].as_array().expect("y");
    let mut worst = (0.0f64, 0.0);
    for (x, y) in xs.iter().zip(ys) {
        let d = (curve.value(f(x)) - f(y)).abs();
        if d > worst.0 {
            worst = (d, f(x));
        }
    }
    println!(
        "active force–length: worst {:.3e} at l = {}",
        worst.0, worst.1
    );
    assert!(
        worst.0 < tol::OPENSIM_SAME_EXPRESSION,
        "off by {:e} at l = {}",
        worst.0,
        worst.1
    );
}

use neckload::core::chain::kinematics::ChainKinematics;
use neckload::core::chain::model::ChainModel;
use neckload::core::chain::statics::{
    bushing_generalised_nm, full_activation_force_n, gravity_generalised_nm, solve_chain,
    ChainLoads, FibreForce,
};

const KINEMATICS: &str = include_str!("reference/hyoid/kinematics.json");

/// OpenSim's mobility forces (one per coordinate) projected on the
/// independent coordinates through the couplers, with the sign of an
/// applied force (inverse dynamics gives what holds the pose).
fn applied_about_independent(model: &ChainModel, mobilities: &[Value], tau: &[Value]) -> Vec<f64> {
    let mut out = vec![0.0; model.coordinates.len()];
    for (name, t) in mobilities.iter().zip(tau) {
        let name = name.as_str().expect("a name");
        if let Some(k) = model.coordinate(name) {
            out[k] -= f(t);
        } else if let Some(c) = model.couplers.iter().find(|c| c.name == name) {
            out[c.independent] -= c.slope * f(t);
        }
    }
    out
}

#[test]
fn gravity_and_bushings_match_opensims_inverse_dynamics() {
    let (m, r): (ChainModel, Value) = (hyoid(), serde_json::from_str(KINEMATICS).expect("JSON"));
    let mobilities = r["mobilities"].as_array().expect("mobilities");
    let mut worst = (0.0f64, 0.0f64);
    for pose in r["poses"].as_array().expect("poses") {
        let kin = ChainKinematics::new(&m, &q_of(&m, pose)).unwrap_or_else(|e| panic!("{e}"));
        let g = gravity_generalised_nm(&m, &kin, &ChainLoads::default());
        let b = bushing_generalised_nm(&m, &kin);
        let want_g = applied_about_independent(
            &m,
            mobilities,
            pose["held_gravity"].as_array().expect("tau"),
        );
        let want_gb = applied_about_independent(
            &m,
            mobilities,
            pose["held_gravity_bushings"].as_array().expect("tau"),
        );
        for k in 0..m.coordinates.len() {
            worst.0 = worst.0.max((g[k] - want_g[k]).abs());
            worst.1 = worst.1.max((g[k] + b[k] - want_gb[k]).abs());
        }
    }
    println!(
        "generalised forces: gravity worst {:.3e} N·m, gravity + bushings worst {:.3e} N·m",
        worst.0, worst.1
    );
    assert!(
        worst.0 < tol::OPENSIM_SAME_EXPRESSION && worst.1 < tol::OPENSIM_SAME_EXPRESSION,
        "{worst:?}"
    );
}

/// OpenSim 4.6's full-activation force, reproduced with its own
/// expression (its pennation angle from the normalised fibre length), to
/// 1e-9 of the maximum isometric force; the true along-tendon force is
/// lower, by 1 − cos φ (docs/model.md §HYOID statics).
#[test]
fn full_activation_forces_match_opensim() {
    let (m, r) = (hyoid(), reference());
    let (mut worst, mut worst_true, mut trap_cl_ratio) = (0.0f64, 0.0f64, 0.0);
    // Schema 1's expression, F_max · f_L with no cos φ, for the record.
    let mut worst_no_cos = 0.0f64;
    for (p, pose) in r["poses"].as_array().expect("poses").iter().enumerate() {
        let kin = ChainKinematics::new(&m, &q_of(&m, pose)).unwrap_or_else(|e| panic!("{e}"));
        let paths = neckload::core::chain::paths::chain_paths(&m, &kin);
        for (i, mu) in m.muscles.iter().enumerate() {
            let ours = full_activation_force_n(mu, paths.length_mm[i], FibreForce::OpenSim);
            let along = full_activation_force_n(mu, paths.length_mm[i], FibreForce::AlongTendon);
            let want = f(&pose["full_activation_force_n"][&mu.name]);
            worst = worst.max((ours - want).abs() / mu.max_isometric_force_n);
            worst_true = worst_true.max((along - want).abs() / mu.max_isometric_force_n);
            let slack = paths.length_mm[i] - mu.tendon_slack_length_mm;
            let h = mu.optimal_fibre_length_mm * mu.pennation_at_optimal_rad.sin();
            let no_cos = if slack > 0.0 {
                mu.max_isometric_force_n
                    * mu.curve
                        .value((slack * slack + h * h).sqrt() / mu.optimal_fibre_length_mm)
            } else {
                0.0
            };
            worst_no_cos = worst_no_cos.max((no_cos - want).abs() / mu.max_isometric_force_n);
            if p == 0 && mu.name == "trap_cl" {
                trap_cl_ratio = along / ours;
            }
        }
    }
    println!(
        "full-activation force: OpenSim's expression worst {worst:.3e} of F_max (no cos φ: {worst_no_cos:.3e}); along the tendon worst {worst_true:.3e}; trap_cl at neutral along/OpenSim {trap_cl_ratio:.4}"
    );
    assert!(worst < tol::OPENSIM_FORCE_REL, "{worst:e}");
    // The true cos φ is far from OpenSim's: it must not pass as OpenSim's.
    assert!(worst_true > 1e-2, "{worst_true:e}");
    assert!((trap_cl_ratio - 0.888).abs() < 2e-3, "{trap_cl_ratio}");
}

/// Static optimisation's activations equal OpenSim's to its printed
/// precision (8 decimals, its optimiser's own convergence).
#[test]
fn static_optimisation_matches_opensim() {
    let (m, r) = (hyoid(), reference());
    let mut worst = (0.0f64, String::new());
    for (p, pose) in r["poses"].as_array().expect("poses").iter().enumerate() {
        let kin = ChainKinematics::new(&m, &q_of(&m, pose)).unwrap_or_else(|e| panic!("{e}"));
        let s = solve_chain(&m, kin, &ChainLoads::default())
            .unwrap_or_else(|e| panic!("pose {p}: {e}"));
        for (i, mu) in m.muscles.iter().enumerate() {
            let want = f(&pose["activations"][&mu.name]);
            let d = (s.activation[i] - want).abs();
            if d > worst.0 {
                worst = (
                    d,
                    format!(
                        "pose {p} {}: ours {:.9}, OpenSim {:.9}",
                        mu.name, s.activation[i], want
                    ),
                );
            }
        }
    }
    println!(
        "static optimisation: worst activation difference {:.3e} ({})",
        worst.0, worst.1
    );
    assert!(worst.0 < tol::OPENSIM_ACTIVATION, "{}", worst.1);
}

#[test]
fn joint_reactions_match_opensim_within_one_percent() {
    use neckload::core::chain::kinematics::OSIM_FROM_MODEL_AXES;
    use neckload::core::chain::reactions::joint_reactions;
    let (m, r) = (hyoid(), reference());
    let joint_of = |child: &str| match child {
        "cerv7" => "auxt1jnt",
        "cerv6" => "aux7jnt",
        "cerv5" => "aux6jnt",
        "cerv4" => "aux5jnt",
        "cerv3" => "aux4jnt",
        "cerv2" => "aux3jnt",
        "cerv1" => "aux2jnt",
        "skull" => "aux1jnt",
        "jaw" => "jawjnt",
        other => panic!("no joint for {other}"),
    };
    let mut worst = (0.0f64, 0.0f64, String::new());
    for (p, pose) in r["poses"].as_array().expect("poses").iter().enumerate() {
        let kin = ChainKinematics::new(&m, &q_of(&m, pose)).unwrap_or_else(|e| panic!("{e}"));
        let loads = ChainLoads::default();
        let s = solve_chain(&m, kin, &loads).unwrap_or_else(|e| panic!("{e}"));
        for j in joint_reactions(&m, &s, &loads) {
            let name = &m.bodies[j.child].name;
            let want = &pose["joint_reactions"][joint_of(name)];
            let v =
                |key: &str| glam::DVec3::new(f(&want[key][0]), f(&want[key][1]), f(&want[key][2]));
            let at = OSIM_FROM_MODEL_AXES * j.centre_mm / 1000.0 + m.opensim_origin_m;
            assert!(
                (at - v("at_m")).length() < 1e-9,
                "pose {p} {name}: the joint centre"
            );
            let (fo, mo) = (
                OSIM_FROM_MODEL_AXES * j.force_n,
                OSIM_FROM_MODEL_AXES * j.moment_nm,
            );
            let (fw, mw) = (v("force_n"), v("moment_nm"));
            // 1 % of the reaction, or of the head's weight (0.42 N) and
            // 0.01 N·m where the reaction is smaller (the jaw, massless).
            let df = (fo - fw).length() / fw.length().max(42.0);
            let dm = (mo - mw).length() / mw.length().max(1.0);
            if df.max(dm) > worst.0.max(worst.1) {
                worst = (
                    df,
                    dm,
                    format!(
                        "pose {p} {name}: ours F {fo:.3} M {mo:.4}, OpenSim F {fw:.3} M {mw:.4}"
                    ),
                );
            }
        }
    }
    println!(
        "joint reactions: worst force {:.3} %, moment {:.3} % ({})",
        100.0 * worst.0,
        100.0 * worst.1,
        worst.2
    );
    assert!(worst.0 < 0.01 && worst.1 < 0.01, "{}", worst.2);
}

/// HYOID's strength against what bounds it, computed here by hand from
/// the moment arms, the forces at full activation and gravity (not by the
/// programme): the all-levels answer is at most each coordinate's own
/// ceiling, its activations balance every coordinate, and Mortensen
/// 2018's 29.4 N·m of flexion lies between the lower neck's one-level sum
/// of arm × force at the pose's force–length and with F_max.
#[test]
fn hyoid_strength_is_bounded_by_each_coordinate_and_mortensen_fits_the_lower_neck() {
    use neckload::core::chain::strength::ChainStrength;
    use neckload::core::strength::{measured, Principal};
    let m = hyoid();
    let kin = ChainKinematics::new(&m, &[0.0; 6]).expect("neutral");
    let loads = ChainLoads::default();
    let st = ChainStrength::new(&m, &kin, &loads, &Default::default()).expect("a skull");
    let paths = neckload::core::chain::paths::chain_paths(&m, &kin);
    let full: Vec<f64> = m
        .muscles
        .iter()
        .zip(&paths.length_mm)
        .map(|(mu, l)| full_activation_force_n(mu, *l, FibreForce::OpenSim))
        .collect();
    let g = gravity_generalised_nm(&m, &kin, &loads);
    let skull = m.body("skull").expect("skull");
    let arm = |i: usize, k: usize| paths.moment_arm_mm[i][k] / 1000.0;
    for p in [Principal::Flexion, Principal::Extension] {
        let u = p.moment_dir();
        let (t, x) = st.along(u).unwrap_or_else(|e| panic!("{e}"));
        let w: Vec<f64> = kin.twists[skull]
            .iter()
            .map(|tw| -u.dot(tw.angular))
            .collect();
        for k in 0..m.coordinates.len() {
            let moment: f64 = (0..m.muscles.len())
                .map(|i| arm(i, k) * full[i] * x[i])
                .sum();
            assert!(
                (moment + w[k] * t + g[k]).abs() < 1e-6,
                "{p:?}: coordinate {k} out of balance"
            );
            if w[k].abs() < 0.5 {
                continue;
            }
            let best: f64 = (0..m.muscles.len())
                .map(|i| {
                    let a = arm(i, k) * full[i];
                    if -w[k].signum() * a > 0.0 {
                        a
                    } else {
                        m.muscles[i].minimum_activation * a
                    }
                })
                .sum();
            let ceiling = (-g[k] - best) / w[k];
            println!(
                "{p:?}: all levels {t:.3} N·m, {} alone {ceiling:.3}",
                m.coordinates[k].name
            );
            assert!(
                t <= ceiling + 1e-9,
                "{p:?}: {t} above {}'s ceiling {ceiling}",
                m.coordinates[k].name
            );
        }
        let k2 = m.coordinate("pitch2").expect("pitch2");
        let helps = |force: &dyn Fn(usize) -> f64| -> f64 {
            (0..m.muscles.len())
                .map(|i| (-w[k2].signum() * arm(i, k2) * force(i)).max(0.0))
                .sum()
        };
        let (at_fl, at_max) = (
            helps(&|i| full[i]),
            helps(&|i| m.muscles[i].max_isometric_force_n),
        );
        let mortensen = measured(p)
            .find(|r| r.source.starts_with("Mortensen"))
            .map(|r| r.mean_nm)
            .expect("Mortensen's figure");
        println!("{p:?}: about pitch2 alone Σ arm × force {at_fl:.2} (F_max {at_max:.2}) N·m; Mortensen {mortensen}");
        match p {
            Principal::Flexion => assert!(at_fl < mortensen && mortensen < at_max),
            _ => assert!((at_fl - mortensen).abs() / mortensen < 0.07),
        }
    }
}

/// docs/validation.md §HYOID 1.2 against the same data shows what the
/// program computes.
#[test]
fn validation_md_holds_the_hyoid_strength_table() {
    use neckload::core::chain::strength::ChainStrength;
    use neckload::core::strength::Principal;
    let m = hyoid();
    let kin = ChainKinematics::new(&m, &[0.0; 6]).expect("neutral");
    let st =
        ChainStrength::new(&m, &kin, &ChainLoads::default(), &Default::default()).expect("a skull");
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/validation.md"))
        .expect("docs");
    let section = doc
        .split("### HYOID 1.2 against the same data")
        .nth(1)
        .expect("the section");
    for p in Principal::ALL {
        let (t, _) = st.along(p.moment_dir()).unwrap_or_else(|e| panic!("{e}"));
        let row = format!("| {} | {:.1} |", p.label(), t);
        assert!(
            section.contains(&row),
            "docs/validation.md: the HYOID row should start {row}"
        );
    }
}
