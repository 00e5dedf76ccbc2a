//! HYOID 1.2 against OpenSim 4.6 itself: body placements, muscle lengths
//! and moment arms at every pose of tests/reference/hyoid/kinematics.json
//! (written by tests/reference/hyoid/make_reference.py; CI needs no
//! Python), and the model file's checks.

use neckload::core::chain::kinematics::ChainKinematics;
use neckload::core::chain::paths::chain_paths;
use serde_json::Value;

mod common;

use common::{hyoid, hyoid_q as q_of};

/// The OpenSim 4.6 reference these tests read.
fn reference() -> Value {
    common::hyoid_reference("kinematics.json")
}

use common::num as f;

#[test]
fn the_built_in_file_reads_with_every_part() {
    let m = hyoid();
    assert_eq!(m.bodies.len(), 15);
    assert_eq!(m.coordinates.len(), 6);
    assert_eq!(m.couplers.len(), 18);
    assert_eq!(m.muscles.len(), 72);
    assert_eq!(m.bushings.len(), 8);
}

#[test]
fn body_placements_match_opensim_to_a_nanometre() {
    let (m, r) = (hyoid(), reference());
    let poses = r["poses"].as_array().expect("poses");
    let mut worst = (0.0f64, 0.0f64);
    for pose in poses {
        let kin = ChainKinematics::new(&m, &q_of(&m, pose)).unwrap_or_else(|e| panic!("{e}"));
        for (b, body) in m.bodies.iter().enumerate() {
            let want = &pose["placements"][&body.name];
            let (rot, origin) = kin.opensim_placement(&m, b);
            for a in 0..3 {
                let d = (origin[a] - f(&want["origin_m"][a])).abs();
                if d > 1e-6 && std::env::var("HYOID_DEBUG").is_ok() {
                    println!(
                        "{} axis {a}: ours {} OpenSim {}",
                        body.name,
                        origin[a],
                        f(&want["origin_m"][a])
                    );
                }
                worst.0 = worst.0.max(d);
                for c in 0..3 {
                    let d = (rot.col(c)[a] - f(&want["rotation"][a][c])).abs();
                    worst.1 = worst.1.max(d);
                }
            }
        }
    }
    println!(
        "placements: worst origin {:.3e} m, worst rotation entry {:.3e}",
        worst.0, worst.1
    );
    assert!(worst.0 < 1e-9, "origin off by {:e} m", worst.0);
    assert!(worst.1 < 1e-9, "rotation off by {:e}", worst.1);
}

#[test]
fn muscle_lengths_and_moment_arms_match_opensim() {
    let (m, r) = (hyoid(), reference());
    let mut worst = (0.0f64, 0.0f64, String::new());
    for pose in r["poses"].as_array().expect("poses") {
        let kin = ChainKinematics::new(&m, &q_of(&m, pose)).unwrap_or_else(|e| panic!("{e}"));
        let paths = chain_paths(&m, &kin);
        for (i, mu) in m.muscles.iter().enumerate() {
            let dl = (paths.length_mm[i] / 1000.0 - f(&pose["lengths_m"][&mu.name])).abs();
            worst.0 = worst.0.max(dl);
            for (k, name) in r["independent"]
                .as_array()
                .expect("names")
                .iter()
                .enumerate()
            {
                let c = m
                    .coordinate(name.as_str().expect("a name"))
                    .expect("a coordinate");
                let want = f(&pose["moment_arms_m"][&mu.name][k]);
                let d = (paths.moment_arm_mm[i][c] / 1000.0 - want).abs();
                if d > worst.1 {
                    worst.1 = d;
                    worst.2 = format!(
                        "{} about {}: ours {:.9} m, OpenSim {:.9} m",
                        mu.name,
                        name,
                        paths.moment_arm_mm[i][c] / 1000.0,
                        want
                    );
                }
            }
        }
    }
    println!(
        "lengths: worst {:.3e} m; moment arms: worst {:.3e} m ({})",
        worst.0, worst.1, worst.2
    );
    assert!(worst.0 < 1e-7, "a length off by {:e} m", worst.0);
    assert!(
        worst.1 < 1e-6,
        "a moment arm off by {:e} m: {}",
        worst.1,
        worst.2
    );
}
