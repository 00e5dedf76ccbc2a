//! Compression and shear mean the same in both models (docs/json.md
//! §Joint loads): the load the body above puts on the one below, which is
//! the sum of everything else that acts on the bodies above the joint.
//! Each model's JSON (`neckload solve --json`, the same field names) is
//! checked against that sum, computed here from the forces themselves.

mod common;

use common::neckload;
use glam::DVec3;
use serde_json::Value;

fn v3(v: &Value) -> DVec3 {
    let f = |i: usize| v[i].as_f64().expect("a number");
    DVec3::new(f(0), f(1), f(2))
}

fn json(args: &[&str]) -> Value {
    let (code, out, err) = neckload(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    serde_json::from_str(&out).expect("JSON")
}

/// A joint load's compression and shears from the load vector and its frame.
fn check(joint: &str, load: DVec3, l: &Value) {
    let (n, ap) = (v3(&l["normal"]), v3(&l["anterior"]));
    let left = n.cross(ap);
    let f = |k: &str| l[k].as_f64().expect(k);
    for (what, ours, want) in [
        ("compression_n", f("compression_n"), -load.dot(n)),
        ("shear_ap_n", f("shear_ap_n"), load.dot(ap)),
        ("shear_lateral_n", f("shear_lateral_n"), load.dot(left)),
    ] {
        assert!(
            (ours - want).abs() < 1e-6 * (1.0 + want.abs()),
            "{joint} {what}: JSON {ours}, the bodies above give {want}"
        );
    }
}

#[test]
fn the_1991_models_joint_loads_are_what_the_bodies_above_put_on_the_one_below() {
    for args in [
        ["solve", "--beta", "30", "--json", "--gx", "0"],
        ["solve", "--beta", "-20", "--json", "--gx", "-0.5"],
    ] {
        let doc = json(&args);
        assert_eq!(doc["schema"], 2);
        for (step, body) in doc["steps"]
            .as_array()
            .expect("steps")
            .iter()
            .zip(doc["bodies"].as_array().expect("bodies"))
        {
            let reaction = step["reaction"].as_str().expect("a name");
            // Everything on the free body but its own joint's reaction.
            let load: DVec3 = body["forces"]
                .as_array()
                .expect("forces")
                .iter()
                .filter(|f| f["name"] != reaction)
                .map(|f| v3(&f["vector_n"]))
                .sum();
            check(reaction, load, &step["joint_load"]);
        }
    }
}

#[test]
fn hyoids_joint_loads_are_what_the_bodies_above_put_on_the_one_below() {
    use neckload::core::chain::kinematics::ChainKinematics;
    use neckload::core::chain::statics::{solve_chain, weights, ChainLoads};
    let m = common::hyoid();
    for (beta, gx) in [(30.0, 0.0), (-20.0, -0.5)] {
        let doc = json(&[
            "--model-name",
            "hyoid12",
            "solve",
            "--json",
            "--beta",
            &beta.to_string(),
            "--gx",
            &gx.to_string(),
        ]);
        assert_eq!(
            (doc["schema"].as_u64(), doc["status"].as_str()),
            (Some(2), Some("ok"))
        );
        // The same pose solved here, its forces summed over each subtree.
        let q: Vec<f64> = m
            .coordinates
            .iter()
            .map(|c| {
                doc["coordinates_deg"][&c.name]
                    .as_f64()
                    .expect("deg")
                    .to_radians()
            })
            .collect();
        let loads = ChainLoads {
            acceleration_g: DVec3::new(gx, 0.0, 1.0),
            ..ChainLoads::default()
        };
        let s =
            solve_chain(&m, ChainKinematics::new(&m, &q).expect("kin"), &loads).expect("solves");
        let above = |joint_child: usize, b: usize| {
            let mut k = Some(b);
            while let Some(i) = k {
                if i == joint_child {
                    return true;
                }
                k = m.bodies[i].parent;
            }
            false
        };
        for j in doc["joints"].as_array().expect("joints") {
            let child = m.body(j["child"].as_str().expect("child")).expect("a body");
            let mut load = DVec3::ZERO;
            for (i, mu) in m.muscles.iter().enumerate() {
                for (k, seg) in s.paths.points_mm[i].windows(2).enumerate() {
                    let u = (seg[1] - seg[0]).normalize_or_zero() * s.force_n[i];
                    let (b0, b1) = (mu.path[k].body, mu.path[k + 1].body);
                    if above(child, b0) && !above(child, b1) {
                        load += u;
                    } else if above(child, b1) && !above(child, b0) {
                        load -= u;
                    }
                }
            }
            for (b, _, w) in weights(&m, &s.kinematics, &loads) {
                if above(child, b) {
                    load += w;
                }
            }
            check(j["joint"].as_str().expect("name"), load, &j["joint_load"]);
        }
    }
}

/// In neutral, with the head's weight in front of the lower neck, both
/// models see the lower neck's body above pushed forward on the one below
/// (shear +), and its compression axis leans forward by about 20°.
#[test]
fn both_models_agree_on_the_meaning_at_c7_t1() {
    let lumped = json(&["solve", "--json"]);
    let fr = lumped["steps"]
        .as_array()
        .expect("steps")
        .iter()
        .find(|s| s["reaction"] == "FR")
        .expect("FR");
    let chain = json(&["--model-name", "hyoid12", "solve", "--json"]);
    let c7 = chain["joints"]
        .as_array()
        .expect("joints")
        .iter()
        .find(|j| j["joint"] == "C7–T1")
        .expect("C7–T1");
    for (name, l) in [("1991", &fr["joint_load"]), ("HYOID", &c7["joint_load"])] {
        let n = v3(&l["normal"]);
        let lean = n.x.atan2(n.z).to_degrees();
        println!(
            "{name}: C7–T1 compression {:.1} N, AP shear {:.1} N, axis {lean:.1}° forward",
            l["compression_n"], l["shear_ap_n"]
        );
        assert!(
            (15.0..25.0).contains(&lean),
            "{name}: the axis leans {lean}°"
        );
        assert!(l["compression_n"].as_f64().expect("c") > 0.0, "{name}");
        assert!(
            l["shear_ap_n"].as_f64().expect("s") > 0.0,
            "{name}: the body above pushes forward"
        );
    }
}

/// docs/validation.md §Both models level by level holds what the two
/// models compute (compression and AP shear, N).
#[test]
fn validation_md_holds_the_level_by_level_table() {
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/validation.md"))
        .expect("docs");
    let section = doc
        .split("### Both models level by level")
        .nth(1)
        .expect("the section");
    for (label, args) in [
        ("neutral", vec![]),
        ("β = 40°", vec!["--beta", "40"]),
        ("+5 Gz", vec!["--gz", "5"]),
    ] {
        let lumped = json(&[vec!["solve", "--json"], args.clone()].concat());
        let chain = json(&[vec!["--model-name", "hyoid12", "solve", "--json"], args].concat());
        for (reaction, joint) in [("FN", "C0–C1"), ("FK", "C2–C3"), ("FR", "C7–T1")] {
            let a = &lumped["steps"]
                .as_array()
                .expect("steps")
                .iter()
                .find(|s| s["reaction"] == reaction)
                .expect("step")["joint_load"];
            let b = &chain["joints"]
                .as_array()
                .expect("joints")
                .iter()
                .find(|j| j["joint"] == joint)
                .expect("joint")["joint_load"];
            let f = |v: &Value, k: &str| v[k].as_f64().expect(k);
            let row = format!(
                "| {label} | {joint} | {:.1} | {:.1} | {:.1} | {:.1} |",
                f(a, "compression_n"),
                f(a, "shear_ap_n"),
                f(b, "compression_n"),
                f(b, "shear_ap_n")
            );
            assert!(
                section.contains(&row),
                "docs/validation.md should have the row {row}"
            );
        }
    }
}
