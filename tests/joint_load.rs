//! Compression and shear at each joint (docs/model.md §Joint frames): the
//! frames are orthonormal and turn with the bones, compression and shear
//! decompose the reaction exactly, the outputs carry them, and a broken
//! frame in a model file is an error with its line.

mod common;

use common::{shipped, Rng};
use neckload::core::model::BUILTIN_MODEL_TOML;
use neckload::core::report;
use neckload::core::{Loads, Model, Pose, Solution};

#[test]
fn frames_are_orthonormal_and_the_load_decomposes_the_reaction() {
    let model = shipped();
    let mut rng = Rng::new(21);
    let mut checked = 0;
    for _ in 0..300 {
        let Ok(sol) = Solution::solve(&model, rng.pose(&model), rng.loads()) else {
            continue;
        };
        for si in 0..model.steps.len() {
            let Some(j) = sol.joint_load(&model, si) else {
                continue;
            };
            for v in [j.normal, j.anterior, j.left] {
                assert!((v.length() - 1.0).abs() < 1e-12);
            }
            assert!(j.normal.dot(j.anterior).abs() < 1e-12 && j.normal.dot(j.left).abs() < 1e-12);
            assert!((j.normal.cross(j.anterior) - j.left).length() < 1e-12);
            let r = sol.steps[si].expect("solved").reaction_n;
            let back = -(j.anterior * j.shear_ap_n + j.left * j.shear_lateral_n)
                + j.normal * j.compression_n;
            assert!(
                (back - r).length() < 1e-9 * r.length().max(1.0),
                "{back} vs {r}"
            );
            checked += 1;
        }
    }
    assert!(checked > 500, "{checked}");
}

#[test]
fn in_neutral_the_frames_are_the_models_and_the_joints_are_squeezed() {
    let model = shipped();
    let sol = Solution::solve(&model, Pose::NEUTRAL, Loads::default_for(&model)).expect("valid");
    let loads: Vec<_> = (0..3)
        .map(|si| sol.joint_load(&model, si).expect("framed"))
        .collect();
    // C0–C1 and C2–C3: the normal is z at neutral (B, SL, SR share z = 146;
    // E and D share x = 35, y = 0); C7–T1 along O→E = (35, 0, 98).
    assert!((loads[0].normal - glam::DVec3::Z).length() < 1e-12);
    assert!((loads[1].normal - glam::DVec3::Z).length() < 1e-12);
    let oe = glam::DVec3::new(35.0, 0.0, 98.0) / 35f64.hypot(98.0);
    assert!((loads[2].normal - oe).length() < 1e-12);
    for j in &loads {
        assert!(
            j.compression_n > 0.0 && j.shear_lateral_n.abs() < 1e-9,
            "{j:?}"
        );
    }
    // The head is held back at C0–C1 (reaction −1.19 N in x): the head
    // pushes the atlas forward, an anterior shear.
    assert!((loads[0].shear_ap_n - 1.19).abs() < 0.01, "{:?}", loads[0]);
}

#[test]
fn frames_turn_with_the_bones() {
    let model = shipped();
    let sol = Solution::solve(
        &model,
        Pose::from_deg(40.0, 0.0, 0.0),
        Loads::default_for(&model),
    )
    .expect("valid");
    let head = sol.kin.world_from_body[model.points[model.head_load_point].body];
    let j = sol.joint_load(&model, 0).expect("framed");
    // The condyles' plane turns with the head exactly.
    assert!((j.normal - head.transform_vector3(glam::DVec3::Z)).length() < 1e-9);
    assert!(j.normal.x > 0.5, "tilted forward at β = 40°: {}", j.normal);
}

#[test]
fn json_csv_and_text_carry_compression_and_shear() {
    let model = shipped();
    let sol = Solution::solve(
        &model,
        Pose::from_deg(20.0, 10.0, 5.0),
        Loads::default_for(&model),
    )
    .expect("valid");
    let json = serde_json::to_value(report::to_json(&model, &sol)).expect("json");
    for (si, step) in json["steps"].as_array().expect("steps").iter().enumerate() {
        let j = sol.joint_load(&model, si).expect("framed");
        assert_eq!(
            step["joint_load"]["compression_n"].as_f64(),
            Some(j.compression_n)
        );
        assert_eq!(
            step["joint_load"]["shear_ap_n"].as_f64(),
            Some(j.shear_ap_n)
        );
    }
    let header = report::csv_header(&model);
    let row = report::csv_row(&model, &sol);
    let cols: Vec<&str> = header.split(',').collect();
    let cells: Vec<&str> = row.split(',').collect();
    assert_eq!(cols.len(), cells.len());
    let at = cols
        .iter()
        .position(|c| *c == "FR_compression_n")
        .expect("column");
    let v: f64 = cells[at].parse().expect("number");
    assert!((v - sol.joint_load(&model, 2).expect("framed").compression_n).abs() < 1e-6);
    assert!(report::to_text(&model, &sol).contains("compression"));
}

#[test]
fn a_broken_joint_frame_is_an_error_at_its_step() {
    let from = r#"frame = { plane = ["B", "SL", "SR"]"#;
    let line = BUILTIN_MODEL_TOML[..BUILTIN_MODEL_TOML.find(from).expect("in file")]
        .matches('\n')
        .count()
        + 1;
    for (to, words) in [
        (r#"frame = { plane = ["B", "SR", "SL"]"#, "caudally"),
        (
            r#"frame = { plane = ["B", "SL", "XX"]"#,
            "unknown point 'XX'",
        ),
        (r#"frame = { plane = ["B", "SL"]"#, "either along"),
        (r#"frame = { plane = ["B", "B", "SR"]"#, "not distinct"),
    ] {
        let text = BUILTIN_MODEL_TOML.replacen(from, to, 1);
        let e = Model::from_toml(&text, "edited.toml").expect_err("rejected");
        assert!(
            e.message.contains(words) && e.message.contains("step 'C0'"),
            "{e}"
        );
        // Reported at the step's table, a few lines above the reaction.
        let l = e.line.expect("a line");
        assert!(l <= line && line - l <= 4, "line {l} vs {line}: {e}");
    }
    // Without a frame the model still loads; that joint has no
    // compression or shear.
    let start = BUILTIN_MODEL_TOML
        .find(&format!(", {from}"))
        .expect("in file");
    let end = start
        + BUILTIN_MODEL_TOML[start..]
            .find(" } }")
            .expect("the frame's end")
        + 2;
    let text = format!(
        "{}{}",
        &BUILTIN_MODEL_TOML[..start],
        &BUILTIN_MODEL_TOML[end..]
    );
    let model = Model::from_toml(&text, "edited.toml").expect("a reaction without a frame loads");
    assert!(model.steps[0].reaction.frame.is_none());
    let sol = Solution::solve(&model, Pose::NEUTRAL, Loads::default_for(&model)).expect("valid");
    assert!(sol.joint_load(&model, 0).is_none() && sol.joint_load(&model, 2).is_some());
    let json = serde_json::to_value(report::to_json(&model, &sol)).expect("json");
    assert!(json["steps"][0].get("joint_load").is_none());
}
