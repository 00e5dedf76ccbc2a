//! The documents say what the code does: the Table 1 comparison in
//! docs/model.md is the one `neckload table1` prints now.

use neckload::core::wrap::PathMode;
use neckload::core::{table1, Model};

fn read(rel: &str) -> String {
    std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(rel))
        .expect("document exists")
}

#[test]
fn model_md_holds_the_current_table1() {
    let m = Model::builtin().expect("model");
    let rows = table1::compare(&m, &m.defaults.with_paths(PathMode::Paper)).expect("valid");
    let table = neckload::core::report::markdown::table1(&rows);
    let doc = read("docs/model.md");
    assert!(
        doc.contains(table.trim()),
        "docs/model.md is out of date; paste the output of `neckload table1`:\n{table}"
    );
    let wrapped = table1::compare(&m, &m.defaults.with_paths(PathMode::Wrapped)).expect("valid");
    let both = neckload::core::report::markdown::table1_paths(&rows, &wrapped);
    assert!(
        doc.contains(both.trim()),
        "docs/model.md is out of date; paste the second table of `neckload table1`:\n{both}"
    );
}

#[test]
fn json_md_names_every_top_level_field() {
    let m = Model::builtin().expect("model");
    let s = neckload::core::Solution::solve(
        &m,
        neckload::core::Pose::NEUTRAL,
        neckload::core::Loads::default_for(&m),
    )
    .expect("solves");
    let v = serde_json::to_value(neckload::core::report::to_json(&m, &s)).expect("json");
    let doc = read("docs/json.md");
    for k in v.as_object().expect("object").keys() {
        assert!(
            doc.contains(&format!("`{k}`")),
            "docs/json.md does not document `{k}`"
        );
    }
    for k in v["bodies"][0]["forces"][0]
        .as_object()
        .expect("force")
        .keys()
    {
        assert!(
            doc.contains(&format!("`{k}`")),
            "docs/json.md does not document force field `{k}`"
        );
    }
    for k in v["steps"][0].as_object().expect("step").keys() {
        assert!(
            doc.contains(&format!("`{k}`")),
            "docs/json.md does not document step field `{k}`"
        );
    }
}

#[test]
fn json_md_names_every_strength_field() {
    use neckload::core::strength::{sphere, Push, StrengthSetup, Study};
    let m = Model::builtin().expect("model");
    let setup = StrengthSetup::new(
        &m,
        neckload::core::Pose::NEUTRAL,
        neckload::core::Loads::default_for(&m),
        &m.defaults,
        Push::Pad {
            head_mm: glam::DVec3::new(71.0, 0.0, 162.0),
        },
    )
    .expect("valid");
    let study = Study::run(&setup, &sphere(4));
    let v = serde_json::to_value(neckload::core::report::strength::to_json(&study)).expect("json");
    let doc = read("docs/json.md");
    let mut keys: Vec<String> = v.as_object().expect("object").keys().cloned().collect();
    for d in v["principal"].as_array().expect("principal") {
        keys.extend(d.as_object().expect("direction").keys().cloned());
        for j in d["joints"].as_array().expect("joints") {
            keys.extend(j.as_object().expect("joint").keys().cloned());
        }
        for x in d["measured"].as_array().expect("measured") {
            keys.extend(x.as_object().expect("measured").keys().cloned());
        }
    }
    for k in keys {
        assert!(
            doc.contains(&format!("`{k}`")),
            "docs/json.md does not document strength field `{k}`"
        );
    }
}

#[test]
fn validation_md_holds_the_strength_table() {
    use neckload::core::strength::{Push, StrengthSetup, Study};
    let m = Model::builtin().expect("model");
    let setup = StrengthSetup::new(
        &m,
        neckload::core::Pose::NEUTRAL,
        neckload::core::Loads::default_for(&m),
        &m.defaults,
        Push::Moment,
    )
    .expect("valid");
    let table = neckload::core::report::strength::validation_table(&Study::run(&setup, &[]));
    let doc = read("docs/validation.md");
    assert!(
        doc.contains(table.trim()),
        "docs/validation.md §Strength is out of date; paste:\n{table}"
    );
}
