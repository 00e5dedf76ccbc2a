//! `ModelSolution::numbers` (the Python package's batch arrays) carries the
//! same values as the JSON document, in the order of
//! `NeckModel::force_names`, for every built-in model, at seeded poses;
//! a posture beyond the muscles keeps its place as NaN, and
//! `solve_keeping` gives it where `solve` refuses it.

use neckload::core::models::{NeckModel, Registry, Request};
use neckload::core::rng::SplitMix64;
use neckload::core::Angle;
use serde_json::Value;

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap_or(f64::NAN)
}

/// Named values: muscle forces, or joint loads.
type Named<T> = Vec<(String, T)>;

/// The JSON's muscle forces and framed joint loads, by name.
fn from_json(doc: &Value) -> (Named<f64>, Named<[f64; 3]>) {
    let load = |l: &Value| {
        [
            num(&l["compression_n"]),
            num(&l["shear_ap_n"]),
            num(&l["shear_lateral_n"]),
        ]
    };
    let name = |v: &Value| v.as_str().expect("a name").to_string();
    if let Some(forces) = doc["forces"].as_array() {
        let muscles = forces
            .iter()
            .filter(|f| f["kind"] == "muscle")
            .map(|f| (name(&f["name"]), num(&f["value_n"])))
            .collect();
        let joints = doc["steps"]
            .as_array()
            .expect("steps")
            .iter()
            .filter(|s| s.get("joint_load").is_some())
            .map(|s| (name(&s["reaction"]), load(&s["joint_load"])))
            .collect();
        return (muscles, joints);
    }
    let muscles = doc["muscles"]
        .as_array()
        .expect("muscles")
        .iter()
        .map(|m| (name(&m["name"]), num(&m["force_n"])))
        .collect();
    let joints = doc["joints"]
        .as_array()
        .expect("joints")
        .iter()
        .map(|j| {
            let label = name(&j["joint"]).replace('–', "-");
            let short = label.split(' ').next().unwrap_or_default().to_string();
            (short, load(&j["joint_load"]))
        })
        .collect();
    (muscles, joints)
}

/// Equal, or both NaN; to 1e-15 relative, as serde_json's parser (without
/// `float_roundtrip`) may read a printed number one ulp off.
/// A muscle's capacity in the JSON: the 1991 model's `capacity[]` (NaN if
/// not listed), a chain's `full_activation_force_n`.
fn capacity_of(doc: &Value, muscle: &str) -> f64 {
    let list = doc["capacity"]
        .as_array()
        .or(doc["muscles"].as_array())
        .expect("capacities");
    let field = match doc.get("capacity") {
        Some(_) => "capacity_n",
        None => "full_activation_force_n",
    };
    list.iter()
        .find(|c| c["name"] == muscle)
        .map_or(f64::NAN, |c| num(&c[field]))
}

fn same(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-15 * a.abs().max(b.abs()).max(1.0) || (a.is_nan() && b.is_nan())
}

fn check(model: &dyn NeckModel, request: &Request) {
    let s = model.solve_keeping(request).expect("valid input");
    let doc: Value = serde_json::from_str(&s.json().expect("json")).expect("parses");
    let n = s.numbers();
    let names = model.force_names();
    let k = doc["validity"]["capacity_factor"].as_f64();
    assert_eq!(
        s.capacity_factor().is_some(),
        k.is_some(),
        "{}",
        model.name()
    );
    if let (Some(a), Some(b)) = (s.capacity_factor(), k) {
        assert!(same(a, b), "capacity factor {a} vs {b}");
    }
    if !s.is_ok() {
        assert!(n.muscle_force_n.iter().all(|f| f.is_nan()));
        assert_eq!(n.joint_load_n.len(), names.joints.len());
        return;
    }
    let (muscles, joints) = from_json(&doc);
    let muscle_names: Vec<&String> = muscles.iter().map(|m| &m.0).collect();
    assert_eq!(muscle_names, names.muscles.iter().collect::<Vec<_>>());
    let joint_names: Vec<&String> = joints.iter().map(|j| &j.0).collect();
    assert_eq!(joint_names, names.joints.iter().collect::<Vec<_>>());
    for (i, (m, f)) in muscles.iter().enumerate() {
        assert!(
            same(n.muscle_force_n[i], *f),
            "{m}: {} vs {f}",
            n.muscle_force_n[i]
        );
        assert!(
            same(n.muscle_capacity_n[i], capacity_of(&doc, m)),
            "{m}'s capacity"
        );
    }
    for (i, (j, l)) in joints.iter().enumerate() {
        for (k, want) in l.iter().enumerate() {
            assert!(same(n.joint_load_n[i][k], *want), "{j}[{k}]");
        }
    }
}

#[test]
fn numbers_are_the_json_values_in_force_names_order() {
    let registry = Registry::builtin();
    let mut rng = SplitMix64::new(29);
    for name in registry.names() {
        let model = registry.build(name).expect("built-in");
        for _ in 0..6 {
            let mut r = Request::default();
            for a in Angle::ALL {
                let (lo, hi) = model.head_range_deg(a);
                r.head_deg[a.index()] = 0.8 * (lo + (hi - lo) * rng.unit());
            }
            r.loads.acceleration_g.z = 1.0 + 2.0 * rng.unit();
            check(model.as_ref(), &r);
        }
    }
}

#[test]
fn a_chain_pose_beyond_the_muscles_is_kept_by_solve_keeping() {
    let model = Registry::builtin().build("hyoid12").expect("built-in");
    let mut r = Request::default();
    r.head_deg[0] = 40.0;
    r.loads.acceleration_g.z = 9.0;
    let refused = model.solve(&r).err().expect("solve refuses it");
    let kept = model.solve_keeping(&r).expect("kept");
    assert!(!kept.is_ok());
    let doc: Value = serde_json::from_str(&kept.json().expect("json")).expect("parses");
    assert_eq!(doc["status"], "beyond-strength");
    assert_eq!(doc["message"], refused.as_str());
    check(model.as_ref(), &r);
}
