//! Which real muscles the 14 lines stand for (docs/model.md §Muscle
//! capacity): every muscle of 003 Table B3 is assigned, in whole or in
//! named parts, to the lines or to the list of muscles no line stands for,
//! and the document shows the model file's table.

use neckload::core::Model;

/// 003 Table B3: PCSA of one side, cm², as printed.
const B3: [(&str, f64); 25] = [
    ("Oblique Capitus Inferior", 1.95),
    ("Oblique Capitus Superior", 0.88),
    ("Rectus Capitus Major", 1.68),
    ("Rectus Capitus Minor", 0.92),
    ("Longus Capitis", 1.37),
    ("Longus Colli", 2.75),
    ("Rectus Capitis Ant", 1.30),
    ("Rectus Capitis Lat", 1.30),
    ("Anterior Scalene", 1.88),
    ("Middle Scalene", 1.36),
    ("Posterior Scalene", 1.05),
    ("Sternocleido Mastoid", 4.92),
    ("Iliocostalis Cervicis", 1.04),
    ("Longissimus Capitis", 0.98),
    ("Longissimus Cervicis", 1.49),
    ("Multifidus", 2.35),
    ("Semisplenius Capitus", 5.52),
    ("Semisplenius Cervicis", 3.06),
    ("Splenius Capitis", 3.09),
    ("Splenius Cervicis", 1.43),
    ("Levator Scapula", 3.12),
    ("Minor Rhomboid", 1.02),
    ("Trapezius", 13.73),
    ("Omohyoid", 1.18),
    ("Sternohyoid", 1.18),
];

#[test]
fn every_table_b3_muscle_is_assigned_once_in_whole() {
    let m = Model::builtin().expect("model");
    // Both sides: a line of one side and its mirror carry one side each; a
    // midline line and an unrepresented entry carry both sides.
    let mut total = std::collections::BTreeMap::<&str, f64>::new();
    for line in &m.muscles {
        assert!(
            !line.represents.is_empty(),
            "{} stands for nothing",
            line.name
        );
        for p in &line.represents {
            *total.entry(p.b3.as_str()).or_default() += p.cm2;
        }
    }
    for p in &m.unrepresented {
        assert!(
            p.reason.as_deref().is_some_and(|r| r.len() > 10),
            "{}: a reason",
            p.muscle
        );
        *total.entry(p.b3.as_str()).or_default() += p.cm2;
    }
    for (name, cm2) in B3 {
        let got = total.remove(name).unwrap_or(0.0);
        assert!(
            (got - 2.0 * cm2).abs() <= 0.02,
            "{name}: {got:.2} cm² assigned of 2 × {cm2}"
        );
    }
    assert!(total.is_empty(), "names not in Table B3: {total:?}");
    // The issue's inconsistencies are gone: iliocostalis cervicis is on no
    // line, the head's extensors are on the head's dorsal line.
    let names = |line: &str| -> Vec<String> {
        m.muscles[m.muscle_id(line).expect("line")]
            .represents
            .iter()
            .map(|p| p.b3.clone())
            .collect()
    };
    assert!(!names("FSC2L").contains(&"Iliocostalis Cervicis".to_string()));
    for b3 in ["Semisplenius Capitus", "Splenius Capitis"] {
        assert!(names("FTRL").contains(&b3.to_string()));
    }
}

#[test]
fn model_md_shows_the_model_files_mapping() {
    let m = Model::builtin().expect("model");
    let table = neckload::core::report::markdown::muscle_mapping(&m);
    let doc = std::fs::read_to_string(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/model.md"),
    )
    .expect("doc");
    assert!(
        doc.contains(table.trim()),
        "docs/model.md §Muscle capacity is out of date; paste:\n{table}"
    );
}

#[test]
fn a_line_whose_parts_do_not_add_up_is_an_error() {
    use neckload::core::model::BUILTIN_MODEL_TOML;
    let from = r#"{ muscle = "scalenus posterior", b3 = "Posterior Scalene", cm2 = 1.05 }"#;
    assert!(BUILTIN_MODEL_TOML.contains(from));
    let text = BUILTIN_MODEL_TOML.replacen(
        from,
        r#"{ muscle = "scalenus posterior", b3 = "Posterior Scalene", cm2 = 2.05 }"#,
        1,
    );
    let e = Model::from_toml(&text, "edited.toml").expect_err("rejected");
    assert!(
        e.message.contains("sum to 5.29 cm², not its pcsa 4.29"),
        "{e}"
    );
    let from = r#"reason = "a hyoid muscle: the model has no hyoid bone or mandible (the HYOID 1.2 model has)""#;
    assert!(BUILTIN_MODEL_TOML.contains(from));
    let text = BUILTIN_MODEL_TOML.replacen(from, r#"reason = """#, 1);
    let e = Model::from_toml(&text, "edited.toml").expect_err("rejected");
    assert!(
        e.message.contains("give the reason") && e.line.is_some(),
        "{e}"
    );
}
