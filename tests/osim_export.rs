//! `neckload export-osim` against OpenSim 4.6 itself
//! (tests/reference/osim_export/opensim.json, written by
//! make_export_reference.py beside it from the committed exports): the
//! command still writes the files OpenSim measured, byte for byte; at every
//! seeded pose OpenSim places the model's bodies where neckload's
//! kinematics does; every muscle's length and its moment arm about β, α
//! and γ match neckload's — straight lines exactly, wrapped lines within
//! what OpenSim's wrapping does (docs/model.md §OpenSim export).

use neckload::core::ids::MuscleId;
use neckload::core::kinematics::{Kinematics, Pose};
use neckload::core::model::Model;
use neckload::core::wrap::path::{muscle_path, PathCache};
use neckload::core::wrap::PathMode;
use serde_json::Value;

mod common;

use common::num;

const DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/reference/osim_export");

fn reference() -> Value {
    common::reference_json("osim_export/opensim.json")
}

fn model() -> Model {
    Model::builtin().expect("the built-in model")
}

/// Every muscle's path length (m) at `deg`.
fn lengths_m(m: &Model, deg: [f64; 3], mode: PathMode) -> Vec<f64> {
    let kin = Kinematics::new(m, Pose::from_deg(deg[0], deg[1], deg[2])).expect("in range");
    let mut cache = PathCache::default();
    (0..m.muscles.len())
        .map(|i| {
            muscle_path(m, &kin, MuscleId(i), mode, &mut cache)
                .expect("a path")
                .length_mm
                / 1000.0
        })
        .collect()
}

/// β's breakpoints in the coupling laws (degrees): the laws' slopes jump
/// there, and OpenSim's PiecewiseLinearFunction gives the slope on the
/// right (the flexion side).
const BREAKS_DEG: [f64; 2] = [0.0, 8.0];

/// −dL/dq (m per radian) about angle `a` by central differences — or, at
/// one of β's breakpoints, on the right, as OpenSim takes it there.
fn moment_arms_m(m: &Model, deg: [f64; 3], a: usize, mode: PathMode) -> Vec<f64> {
    let at_break = a == 0 && BREAKS_DEG.iter().any(|b| (deg[0] - b).abs() < 1e-9);
    // A one-sided difference's truncation is first order: a smaller step.
    let h_deg = if at_break { 1e-5 } else { 1e-3 };
    let (mut lo, mut hi) = (deg, deg);
    if !at_break {
        lo[a] -= h_deg;
    }
    hi[a] += h_deg;
    let (l0, l1) = (lengths_m(m, lo, mode), lengths_m(m, hi, mode));
    let span_rad = (hi[a] - lo[a]).to_radians();
    l0.iter()
        .zip(&l1)
        .map(|(a, b)| -(b - a) / span_rad)
        .collect()
}

fn pose_of(p: &Value) -> [f64; 3] {
    [
        num(&p["pose_deg"][0]),
        num(&p["pose_deg"][1]),
        num(&p["pose_deg"][2]),
    ]
}

#[test]
fn export_osim_writes_the_files_opensim_measured() {
    let r = reference();
    for (name, f) in r["files"].as_object().expect("files") {
        let out = std::env::temp_dir().join(format!(
            "neckload-export-{}-{name}.osim",
            std::process::id()
        ));
        let path = out.display().to_string();
        let (code, stdout, err) = common::neckload_with(&f["args"], &["export-osim", &path]);
        assert_eq!(code, 0, "{err}");
        assert!(stdout.contains("14 muscles"), "{stdout}");
        let committed = format!("{DIR}/{}", f["file"].as_str().expect("a file"));
        let want = std::fs::read_to_string(committed).expect("the committed export");
        let got = std::fs::read_to_string(&out).expect("written");
        assert!(got == want, "{name}: export-osim no longer writes what OpenSim measured: run make_export_reference.py");
    }
    let (code, _, err) = common::neckload(&["--model-name", "hyoid12", "export-osim", "x.osim"]);
    assert_eq!(code, 2);
    assert!(err.contains("1991 model"), "{err}");
}

#[test]
fn opensim_places_the_bodies_where_neckload_does() {
    let (r, m) = (reference(), model());
    let mut worst = 0.0f64;
    for p in r["files"]["paper"]["poses"].as_array().expect("poses") {
        let d = pose_of(p);
        let kin = Kinematics::new(&m, Pose::from_deg(d[0], d[1], d[2])).expect("in range");
        for (b, body) in m.bodies.iter().enumerate() {
            let want = &p["bodies"][&body.name];
            let x = kin.world_from_body[b];
            for k in 0..3 {
                worst = worst.max((x.translation[k] / 1000.0 - num(&want["origin_m"][k])).abs());
                for c in 0..3 {
                    let got = x.matrix3.col(c)[k];
                    worst = worst.max((got - num(&want["rotation"][k][c])).abs());
                }
            }
        }
    }
    println!("worst placement difference {worst:.2e} (m, or a rotation entry)");
    assert!(worst < 1e-12, "{worst:e}");
}

#[test]
fn straight_muscles_have_opensims_lengths_and_moment_arms() {
    let (r, m) = (reference(), model());
    let (mut worst_l, mut worst_r) = (0.0f64, 0.0f64);
    for p in r["files"]["paper"]["poses"].as_array().expect("poses") {
        let d = pose_of(p);
        let l = lengths_m(&m, d, PathMode::Paper);
        let arms: Vec<Vec<f64>> = (0..3)
            .map(|a| moment_arms_m(&m, d, a, PathMode::Paper))
            .collect();
        for (i, mu) in m.muscles.iter().enumerate() {
            let want = &p["muscles"][&mu.name];
            worst_l = worst_l.max((l[i] - num(&want["length_m"])).abs());
            for (a, name) in ["beta", "alpha", "gamma"].iter().enumerate() {
                let w = num(&want["moment_arm_m"][name]);
                worst_r = worst_r.max((arms[a][i] - w).abs());
            }
        }
    }
    println!("straight: worst length {worst_l:.2e} m, worst moment arm {worst_r:.2e} m");
    assert!(worst_l < 1e-12, "{worst_l:e} m");
    // Differences of 1e-3° (1e-5° one-sided): truncation and rounding
    // well below 1e-8 m.
    assert!(worst_r < 1e-8, "{worst_r:e} m");
}

/// How far neckload's wrapped length may be from OpenSim's, m: OpenSim's
/// cylinder path is its own approximation of the helix (4 µm at most
/// here); on the sphere and the ellipsoid the two agree to rounding.
fn length_limit_m(muscle: &str) -> f64 {
    match muscle {
        "FSCML" | "FSCMR" => 1e-5,
        _ => 1e-6,
    }
}

#[test]
fn wrapped_muscles_match_opensims_wrapping() {
    let (r, m) = (reference(), model());
    let mut worst = vec![(0.0f64, 0.0f64); m.muscles.len()];
    for p in r["files"]["wrapped"]["poses"].as_array().expect("poses") {
        let d = pose_of(p);
        let l = lengths_m(&m, d, PathMode::Wrapped);
        let arms: Vec<Vec<f64>> = (0..3)
            .map(|a| moment_arms_m(&m, d, a, PathMode::Wrapped))
            .collect();
        for (i, mu) in m.muscles.iter().enumerate() {
            let want = &p["muscles"][&mu.name];
            let dl = (l[i] - num(&want["length_m"])).abs();
            assert!(
                dl < length_limit_m(&mu.name),
                "{} at {d:?}: {:.4} mm",
                mu.name,
                dl * 1e3
            );
            worst[i].0 = worst[i].0.max(dl);
            for (a, name) in ["beta", "alpha", "gamma"].iter().enumerate() {
                let dr = (arms[a][i] - num(&want["moment_arm_m"][name])).abs();
                worst[i].1 = worst[i].1.max(dr);
            }
        }
    }
    for (i, mu) in m.muscles.iter().enumerate() {
        println!(
            "wrapped {}: worst length {:.2e} m, worst moment arm {:.2e} m",
            mu.name, worst[i].0, worst[i].1
        );
    }
    let arm = worst.iter().map(|w| w.1).fold(0.0, f64::max);
    assert!(arm < 1e-4, "a moment arm off by {arm:e} m");
}

/// The importer (HYOID's, for chain models) refuses the exported lumped
/// model at the first element it does not read, with FILE:LINE:COL.
#[cfg(feature = "app")]
#[test]
fn import_osim_refuses_the_export_with_a_message() {
    let file = format!("{DIR}/snijders1991_wrapped.osim");
    let out = std::env::temp_dir().join(format!("neckload-reimport-{}.toml", std::process::id()));
    let (code, _, err) =
        common::neckload(&["import-osim", &file, "--out", &out.display().to_string()]);
    assert_eq!(code, 2);
    assert!(
        err.contains("snijders1991_wrapped.osim:29:1: <WrapCylinder>"),
        "{err}"
    );
    assert!(err.contains("is not read by this importer"), "{err}");
    assert!(!out.exists(), "nothing written");
}
