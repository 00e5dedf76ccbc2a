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
    assert_documented(&doc, "", &v);
    assert_documented(&doc, "force ", &v["bodies"][0]["forces"][0]);
    assert_documented(&doc, "step ", &v["steps"][0]);
}

/// Every key of the JSON object `v` appears in `doc` as `key`.
fn assert_documented(doc: &str, what: &str, v: &serde_json::Value) {
    for k in v.as_object().expect("an object").keys() {
        assert!(
            doc.contains(&format!("`{k}`")),
            "docs/json.md does not document {what}field `{k}`"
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
    assert_documented(&doc, "strength ", &v);
    for d in v["principal"].as_array().expect("principal") {
        assert_documented(&doc, "strength ", d);
        for j in d["joints"].as_array().expect("joints") {
            assert_documented(&doc, "strength ", j);
        }
        for x in d["measured"].as_array().expect("measured") {
            assert_documented(&doc, "strength ", x);
        }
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
