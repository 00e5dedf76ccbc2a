//! The model file: the built-in one loads, and every kind of broken file
//! fails with the file, the line and what is wrong.

use neckload::core::model::{BUILTIN_MODEL_NAME, BUILTIN_MODEL_TOML};
use neckload::core::{Model, ModelError};

/// Replaces the first occurrence of `from` (which must exist) and loads.
fn load_edited(from: &str, to: &str) -> Result<Model, ModelError> {
    assert!(
        BUILTIN_MODEL_TOML.contains(from),
        "test edit not found: {from}"
    );
    let text = BUILTIN_MODEL_TOML.replacen(from, to, 1);
    Model::from_toml(&text, "edited.toml")
}

/// The 1-based line of the first occurrence of `needle` in the built-in file.
fn line_of(needle: &str) -> usize {
    let off = BUILTIN_MODEL_TOML.find(needle).expect("needle in file");
    BUILTIN_MODEL_TOML[..off].matches('\n').count() + 1
}

fn expect_err(r: Result<Model, ModelError>, line: usize, words: &[&str]) -> ModelError {
    let e = r.expect_err("the edited model must be rejected");
    assert_eq!(e.file, "edited.toml", "{e}");
    assert_eq!(e.line, Some(line), "wrong line in: {e}");
    for w in words {
        assert!(e.message.contains(w), "message should mention '{w}': {e}");
    }
    let shown = e.to_string();
    assert!(
        shown.starts_with(&format!("edited.toml:{line}:")),
        "{shown}"
    );
    e
}

#[test]
fn builtin_model_is_complete() {
    let m = Model::from_toml(BUILTIN_MODEL_TOML, BUILTIN_MODEL_NAME).expect("loads");
    // Table 2: 29 points; Table 3: 13 muscles + FRC (§2.2).
    assert_eq!(m.points.len(), 29);
    assert_eq!(m.muscles.len(), 14);
    assert!(m.muscle_id("FRC").is_some());
    assert_eq!(m.ligaments.len(), 1);
    assert_eq!(m.couplings.len(), 10);
    assert_eq!(m.head_weight_n, 45.0);
    let names: Vec<&str> = m.steps.iter().map(|s| s.reaction.name.as_str()).collect();
    assert_eq!(names, ["FN", "FK", "FR"]);
}

#[test]
fn unknown_point_in_a_muscle() {
    let l = line_of(r#"points = ["PO", "ATRL"]"#);
    let r = load_edited(r#"points = ["PO", "ATRL"]"#, r#"points = ["PO", "ATRX"]"#);
    let e = r.expect_err("rejected");
    assert!(
        e.message.contains("unknown point 'ATRX'") && e.message.contains("FTRL"),
        "{e}"
    );
    // Reported at the muscle's table, a few lines above the points line.
    let line = e.line.expect("has a line");
    assert!(line <= l && l - line <= 4, "line {line} vs {l}: {e}");
}

#[test]
fn point_on_a_missing_body() {
    let l = line_of(r#"{ name = "TC", body = "C0""#);
    expect_err(
        load_edited(
            r#"{ name = "TC", body = "C0""#,
            r#"{ name = "TC", body = "C9""#,
        ),
        l,
        &["TC", "unknown body 'C9'"],
    );
}

#[test]
fn muscle_on_a_missing_body_via_its_point() {
    // A muscle whose point sits on a body that does not exist fails where the point is defined.
    let l = line_of(r#"{ name = "SL", body = "C0""#);
    expect_err(
        load_edited(
            r#"{ name = "SL", body = "C0""#,
            r#"{ name = "SL", body = "skull""#,
        ),
        l,
        &["unknown body 'skull'"],
    );
}

#[test]
fn muscle_with_both_points_on_one_body() {
    let r = load_edited(r#"points = ["PB", "C1V"]"#, r#"points = ["PB", "TC"]"#);
    let e = r.expect_err("rejected");
    assert!(
        e.message.contains("FRC") && e.message.contains("span two bodies"),
        "{e}"
    );
}

#[test]
fn coupling_table_that_does_not_cover_its_range() {
    let needle = "{ from = 8.0, to = 45.0, at = 8.0, value = 8.0, slope = [-16.0, 37.0] }";
    let l = line_of("[[coupling]]\ncoordinate = \"lambda\"");
    let e = expect_err(
        load_edited(
            needle,
            "{ from = 8.0, to = 40.0, at = 8.0, value = 8.0, slope = [-16.0, 37.0] }",
        ),
        l,
        &["lambda", "covers", "45"],
    );
    assert!(e.message.contains("range of beta"), "{e}");
}

#[test]
fn coupling_table_with_a_jump() {
    let needle = "{ from = 8.0, to = 45.0, at = 8.0, value = 8.0, slope = [-16.0, 37.0] }";
    let l = line_of(needle);
    expect_err(
        load_edited(
            needle,
            "{ from = 8.0, to = 45.0, at = 8.0, value = 9.0, slope = [-16.0, 37.0] }",
        ),
        l,
        &["jumps", "beta = 8"],
    );
}

#[test]
fn non_finite_numbers_are_rejected() {
    let l = line_of(r#"{ name = "PO""#);
    expect_err(
        load_edited("xyz_mm = [-48.0, 0.0, 167.0]", "xyz_mm = [nan, 0.0, 167.0]"),
        l,
        &["PO", "finite"],
    );
    let l = line_of("head_weight_n = ");
    expect_err(
        load_edited("value = 45.0", "value = inf"),
        l,
        &["head_weight_n", "finite"],
    );
}

#[test]
fn syntax_errors_name_the_line() {
    let l = line_of("[ranges]");
    expect_err(load_edited("[ranges]", "[ranges"), l, &[]);
}

#[test]
fn missing_and_unknown_fields() {
    let l = line_of(r#"{ name = "PB""#);
    let e = load_edited(r#"{ name = "PB", body = "C0", xyz_mm = [52.0, 0.0, 166.0], label = "pars basilaris", source = "Table 2" }"#, r#"{ name = "PB", body = "C0", label = "pars basilaris", source = "Table 2" }"#)
        .expect_err("rejected");
    assert!(e.message.contains("xyz_mm"), "{e}");
    assert_eq!(e.line, Some(l), "{e}");
    let e =
        load_edited(r#"side = "left""#, "side = \"left\"\ncolour = \"red\"").expect_err("rejected");
    assert!(e.message.contains("colour"), "{e}");
}

#[test]
fn duplicate_names_and_bad_references() {
    let e = load_edited(r#"name = "FTRR""#, r#"name = "FTRL""#).expect_err("rejected");
    assert!(e.message.contains("used twice"), "{e}");
    let e = load_edited(r#"unknowns = ["FTRL""#, r#"unknowns = ["FXX""#).expect_err("rejected");
    assert!(e.message.contains("FXX"), "{e}");
    let e = load_edited(r#"{ coordinate = "nu""#, r#"{ coordinate = "xi""#).expect_err("rejected");
    assert!(e.message.contains("xi"), "{e}");
    let e = load_edited(r#"parent = "OE""#, r#"parent = "C1""#).expect_err("rejected");
    assert!(e.message.contains("defined before"), "{e}");
    let e = load_edited("choose = 3", "choose = 2").expect_err("rejected");
    assert!(e.message.contains("exactly 3"), "{e}");
    let e = load_edited("schema = 1", "schema = 7").expect_err("rejected");
    assert!(e.message.contains("schema 7"), "{e}");
}

#[test]
fn a_muscle_solved_in_no_step_is_an_error() {
    let e = load_edited(
        r#"unknowns = ["FTRL", "FTRR", "FSCML", "FSCMR", "FRC"]"#,
        r#"unknowns = ["FTRL", "FTRR", "FSCML", "FSCMR"]"#,
    )
    .expect_err("rejected");
    assert!(
        e.message.contains("FRC") && e.message.contains("no [[step]]"),
        "{e}"
    );
}

#[test]
fn a_file_that_cannot_be_read_says_so() {
    let e =
        Model::from_path(std::path::Path::new("/nonexistent/model.toml")).expect_err("rejected");
    assert!(e.message.contains("cannot read"), "{e}");
    assert!(
        e.to_string().starts_with("/nonexistent/model.toml: "),
        "{e}"
    );
}

/// The line of the `[[surface]]` header of surface `name`.
fn surface_line(name: &str) -> usize {
    line_of(&format!("[[surface]]\nname = \"{name}\""))
}

#[test]
fn broken_wrap_surfaces_name_the_surface_and_the_line() {
    let col = surface_line("column");
    expect_err(
        load_edited(
            "body = \"OE\"\nshape = \"cylinder\"",
            "body = \"C9\"\nshape = \"cylinder\"",
        ),
        col,
        &["surface 'column'", "unknown body 'C9'"],
    );
    expect_err(
        load_edited("shape = \"cylinder\"", "shape = \"torus\""),
        col,
        &["surface 'column'", "torus", "sphere, cylinder or ellipsoid"],
    );
    expect_err(
        load_edited("half_length_mm = 120.0\n", ""),
        col,
        &["needs half_length_mm"],
    );
    expect_err(
        load_edited("radius_mm = 14.0", "radius_mm = -3.0"),
        col,
        &["radius_mm", "positive"],
    );
    expect_err(
        load_edited("radius_mm = 14.0", "radius_mm = nan"),
        col,
        &["radius_mm", "positive finite"],
    );
    expect_err(
        load_edited(
            "muscles = [\"FSCML\", \"FSCMR\"]",
            "muscles = [\"FSCML\", \"FSCMX\"]",
        ),
        col,
        &["unknown muscle 'FSCMX'"],
    );
    expect_err(
        load_edited(
            "muscles = [\"FSCML\", \"FSCMR\"]",
            "muscles = [\"FSCML\", \"FSCML\"]",
        ),
        col,
        &["listed twice"],
    );
    expect_err(
        load_edited("axis = [0.266, 0.0, 0.964]", "axis = [0.0, 0.0, 0.0]"),
        col,
        &["axis has zero length"],
    );
    let ax = surface_line("axis");
    // A sphere big enough to swallow the longus colli's atlas point.
    expect_err(
        load_edited("radius_mm = 9.0", "radius_mm = 30.0"),
        ax,
        &["point 'C1V'", "inside the surface in the neutral pose"],
    );
    expect_err(
        load_edited(
            "shape = \"sphere\"\nradius_mm = 9.0",
            "shape = \"sphere\"\nradius_mm = 9.0\nradii_mm = [1.0, 2.0, 3.0]",
        ),
        ax,
        &["a sphere has no radii_mm"],
    );
    // On the head, solved before the C1–C2 muscles' step: the force on it
    // would be unknown when the head is solved.
    expect_err(
        load_edited(
            "body = \"C2\"\nshape = \"sphere\"",
            "body = \"C0\"\nshape = \"sphere\"",
        ),
        ax,
        &["solved before muscle 'FLC1L'"],
    );
    let l = line_of("paths = \"wrapped\"");
    expect_err(
        load_edited("paths = \"wrapped\"", "paths = \"curly\""),
        l,
        &["'paper' or 'wrapped'"],
    );
}

#[test]
fn a_model_without_surfaces_or_paths_is_the_paper_model() {
    let start = BUILTIN_MODEL_TOML.find("\n[[surface]]").expect("surfaces");
    let text = BUILTIN_MODEL_TOML[..start].replacen("paths = \"wrapped\"\n", "", 1);
    let m = Model::from_toml(&text, "plain.toml").expect("loads");
    assert!(m.surfaces.is_empty());
    assert_eq!(m.defaults.paths, neckload::core::wrap::PathMode::Paper);
}

#[test]
fn a_bad_cross_section_names_the_muscle() {
    let l = line_of("[[muscle]]\nname = \"FTRL\"");
    expect_err(
        load_edited("pcsa = { cm2 = 14.17", "pcsa = { cm2 = -1.0"),
        l,
        &["muscle 'FTRL'", "pcsa.cm2", "positive"],
    );
    let r = load_edited("pcsa = { cm2 = 14.17,", "pcsa = { cm2 = 14.17, tons = 2,");
    assert!(r.expect_err("rejected").message.contains("tons"));
}
