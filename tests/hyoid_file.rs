//! The HYOID model file and its importer: `neckload import-osim` writes
//! the committed assets/models/hyoid12.toml byte for byte (where
//! ../shared/models/hyoid-1.2 is present), reads a small synthetic
//! OpenSim model, and refuses what it cannot represent with its line; a
//! broken chain model file is a `FILE:LINE:COL` error; the command line
//! takes `--model-name hyoid12`.

mod common;

use std::path::Path;

use common::neckload;

use neckload::core::chain::model::{ChainModel, HYOID12_TOML};

const OSIM: &str = "../shared/models/hyoid-1.2/HYOID_1.2_ScaledStrenght_UpdatedInertia.osim";

/// The HYOID 1.2 `.osim` beside the checkout (CI lays `../shared` beside
/// its clone): its absence is a failure that says what is missing.
fn osim_text() -> String {
    std::fs::read_to_string(OSIM).unwrap_or_else(|e| {
        panic!("{OSIM}: {e}. The importer's tests read HYOID 1.2's OpenSim file from ../shared (the project's shared folder beside this checkout): put it there")
    })
}

#[test]
fn importing_hyoid_again_gives_the_committed_file() {
    osim_text();
    let text = neckload::import::import_osim(Path::new(OSIM)).unwrap_or_else(|e| panic!("{e}"));
    assert!(text == HYOID12_TOML, "assets/models/hyoid12.toml differs from what import-osim writes: run `neckload import-osim {OSIM}`");
}

/// A two-body OpenSim model: a fixed base and a head on a CustomJoint
/// driven by one coordinate, one muscle, one bushing.
fn synthetic(extra: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000">
<Model name="tiny">
<gravity>0 -9.81 0</gravity>
<BodySet><objects>
<Body name="base"><mass>1</mass><mass_center>0 0 0</mass_center><inertia>0 0 0 0 0 0</inertia></Body>
<Body name="skull"><mass>4</mass><mass_center>0.02 0.1 0</mass_center><inertia>0.01 0.01 0.01 0 0 0</inertia></Body>
</objects></BodySet>
<JointSet><objects>
<WeldJoint name="basejnt"><socket_parent_frame>g</socket_parent_frame><socket_child_frame>b</socket_child_frame>
<frames><PhysicalOffsetFrame name="g"><socket_parent>/ground</socket_parent><translation>0 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
<PhysicalOffsetFrame name="b"><socket_parent>/bodyset/base</socket_parent><translation>0 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame></frames></WeldJoint>
<CustomJoint name="neck"><socket_parent_frame>p</socket_parent_frame><socket_child_frame>c</socket_child_frame>
<coordinates><Coordinate name="pitch"><range>-0.5 0.5</range><locked>false</locked></Coordinate></coordinates>
<frames><PhysicalOffsetFrame name="p"><socket_parent>/bodyset/base</socket_parent><translation>0 0.3 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>
<PhysicalOffsetFrame name="c"><socket_parent>/bodyset/skull</socket_parent><translation>0 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame></frames>
<SpatialTransform>
<TransformAxis name="rotation1"><coordinates>pitch</coordinates><axis>0 0 1</axis><LinearFunction name="function"><coefficients>1 0</coefficients></LinearFunction></TransformAxis>
<TransformAxis name="translation1"><axis>1 0 0</axis><Constant name="function"><value>0</value></Constant></TransformAxis>
</SpatialTransform></CustomJoint>
</objects></JointSet>
<ForceSet><objects>
<Millard2012EquilibriumMuscle name="stern_mast"><GeometryPath><PathPointSet><objects>
<PathPoint name="a"><socket_parent_frame>/bodyset/skull</socket_parent_frame><location>-0.01 0.05 0.04</location></PathPoint>
<PathPoint name="b"><socket_parent_frame>/bodyset/base</socket_parent_frame><location>0.05 0.3 0.02</location></PathPoint>
</objects></PathPointSet></GeometryPath>
<max_isometric_force>150</max_isometric_force><optimal_fiber_length>0.1</optimal_fiber_length><tendon_slack_length>0.03</tendon_slack_length>
<pennation_angle_at_optimal>0</pennation_angle_at_optimal><minimum_activation>0.01</minimum_activation>
<ActiveForceLengthCurve><min_norm_active_fiber_length>0.4441</min_norm_active_fiber_length><transition_norm_fiber_length>0.73</transition_norm_fiber_length><max_norm_active_fiber_length>1.8123</max_norm_active_fiber_length><shallow_ascending_slope>0.8616</shallow_ascending_slope><minimum_value>0</minimum_value></ActiveForceLengthCurve>
</Millard2012EquilibriumMuscle>
{extra}
</objects></ForceSet>
</Model>
</OpenSimDocument>
"#
    )
}

#[test]
fn a_small_synthetic_model_imports_and_loads_the_same_every_time() {
    let dir = std::env::temp_dir().join(format!("neckload-osim-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temp folder");
    let path = dir.join("tiny.osim");
    std::fs::write(&path, synthetic("")).expect("written");
    let a = neckload::import::import_osim(&path).unwrap_or_else(|e| panic!("{e}"));
    let b = neckload::import::import_osim(&path).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(a, b, "the same input gives the same bytes");
    let m = ChainModel::from_toml(&a, "tiny.toml").unwrap_or_else(|e| panic!("{e}\n{a}"));
    assert_eq!(
        (m.bodies.len(), m.coordinates.len(), m.muscles.len()),
        (2, 1, 1)
    );
    // The joint centre is the model's origin; the skull's frame 300 mm up.
    assert!(
        (m.bodies[1].frame_origin_mm - glam::DVec3::ZERO).length() < 1e-9,
        "{:?}",
        m.bodies[1].frame_origin_mm
    );
    assert_eq!(m.muscles[0].side, "right");
    let out = dir.join("tiny.toml");
    let (code, stdout, err) = neckload(&[
        "import-osim",
        path.to_str().expect("utf-8"),
        "--out",
        out.to_str().expect("utf-8"),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(
        stdout.contains("2 bodies, 1 independent coordinates"),
        "{stdout}"
    );
    assert_eq!(std::fs::read_to_string(&out).expect("written"), a);
}

#[test]
fn what_the_importer_cannot_represent_is_named_with_its_line() {
    let dir = std::env::temp_dir().join(format!("neckload-osim-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temp folder");
    let path = dir.join("wrap.osim");
    std::fs::write(&path, synthetic("<WrapCylinder name=\"w\"/>")).expect("written");
    let e = neckload::import::import_osim(&path)
        .expect_err("a wrap object is refused")
        .to_string();
    assert!(
        e.contains("wrap.osim:31:1: <WrapCylinder> in <ForceSet> is not read"),
        "{e}"
    );
    // A passive curve with its own properties: refused, at its muscle.
    let path = dir.join("passive.osim");
    let text = synthetic("").replace(
        "</ActiveForceLengthCurve>",
        "</ActiveForceLengthCurve><FiberForceLengthCurve><strain_at_one_norm_force>0.6</strain_at_one_norm_force></FiberForceLengthCurve>",
    );
    std::fs::write(&path, text).expect("written");
    let e = neckload::import::import_osim(&path)
        .expect_err("a non-default passive curve is refused")
        .to_string();
    assert!(
        e.contains("passive.osim:") && e.contains("<strain_at_one_norm_force>"),
        "{e}"
    );
}

#[test]
fn a_broken_chain_file_names_its_line_and_column() {
    let cases = [
        ("schema = 1\nkind = \"chain\"\nname = 3\n", "chain.toml:3:8"),
        (
            &HYOID12_TOML.replacen("{ body = \"skull\"", "{ body = \"skul\"", 1),
            "unknown body \"skul\"",
        ),
        (
            &HYOID12_TOML.replacen("independent = \"roll2\"", "independent = \"roll9\"", 1),
            "unknown independent coordinate \"roll9\"",
        ),
        (
            &HYOID12_TOML.replacen(
                "range_rad = [-0.575958653158, 0.837758040957]",
                "range_rad = [0.9, 0.8]",
                1,
            ),
            "min < max",
        ),
    ];
    for (text, want) in cases {
        let e = ChainModel::from_toml(text, "chain.toml")
            .expect_err("refused")
            .to_string();
        assert!(
            e.starts_with("chain.toml:") && e.contains(want),
            "{e} (wanted {want})"
        );
        let mut parts = e.splitn(4, ':');
        let (_, line, col) = (parts.next(), parts.next(), parts.next());
        assert!(
            line.is_some_and(|l| l.parse::<usize>().is_ok())
                && col.is_some_and(|c| c.parse::<usize>().is_ok()),
            "{e}"
        );
    }
}

#[test]
fn the_command_line_solves_hyoid() {
    let (code, out, err) = neckload(&["--model-name", "hyoid12", "solve", "--beta", "20"]);
    assert_eq!(code, 0, "{err}");
    for w in [
        "HYOID 1.2",
        "C7–T1",
        "C0–C1",
        "compression",
        "levator scapulae (left)",
    ] {
        assert!(out.contains(w), "{w} missing:\n{out}");
    }
    let (code, out, err) = neckload(&[
        "--model-name",
        "hyoid12",
        "solve",
        "--json",
        "--coordinate",
        "yaw1=10",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    assert_eq!(v["schema"], 2);
    assert_eq!(v["status"], "ok");
    assert_eq!(v["muscles"].as_array().map(Vec::len), Some(72));
    assert!((v["coordinates_deg"]["yaw1"].as_f64().expect("yaw1") - 10.0).abs() < 1e-9);
    let (code, out, err) = neckload(&[
        "--model-name",
        "hyoid12",
        "sweep",
        "--angle",
        "beta",
        "--step",
        "10",
    ]);
    assert_eq!(code, 0, "{err}");
    let rows: Vec<&str> = out.lines().collect();
    assert!(
        rows[0].starts_with("beta_deg,alpha_deg,gamma_deg,pitch2_deg")
            && rows[0].contains("C7-T1_compression_n")
            && rows[0].contains("C7-T1_shear_ap_n")
            && rows[0].contains("C7-T1_shear_lateral_n"),
        "{}",
        rows[0]
    );
    assert_eq!(rows.len(), 1 + 13, "β −72…49° in steps of 10°: {out}");
    assert!(
        rows[1..]
            .iter()
            .all(|r| r.split(',').count() == rows[0].split(',').count()),
        "every row has every column"
    );
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/assets/models/hyoid12.toml");
    let (code, out, err) = neckload(&["--model", file, "solve"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.starts_with("HYOID 1.2"),
        "a kind = \"chain\" file is read as one: {out}"
    );
    let (code, out, err) = neckload(&["--model-name", "hyoid12", "strength"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("extension") && out.contains("N·m"), "{out}");
    // Each coordinate's own ceiling beside the programme's answer.
    assert!(
        out.contains("pitch2 28.9 / 28.5 (30.0)") && out.contains("pitch1 21.4 / 21.3 (22.3)"),
        "{out}"
    );
    let (code, out, err) = neckload(&["--model-name", "hyoid12", "strength", "--pad", "110,0,210"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("pad at (110, 0, 210) mm")
            && out.contains("(N)")
            && out.contains("cannot push"),
        "{out}"
    );
    // The force along the tendon: lower forces at full activation.
    let full = |args: &[&str]| -> f64 {
        let (code, out, err) = neckload(args);
        assert_eq!(code, 0, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
        v["muscles"]
            .as_array()
            .expect("muscles")
            .iter()
            .map(|m| m["full_activation_force_n"].as_f64().expect("a force"))
            .sum()
    };
    let opensim = full(&["--model-name", "hyoid12", "solve", "--json"]);
    let along = full(&[
        "--model-name",
        "hyoid12",
        "solve",
        "--json",
        "--fibre-force",
        "along-tendon",
    ]);
    assert!(along < 0.99 * opensim, "{along} against {opensim}");
}

#[test]
fn the_command_line_says_what_hyoid_does_not_take() {
    for (args, want) in [
        (
            vec!["--model-name", "hyoid13", "solve"],
            "choose one of snijders1991, hyoid12",
        ),
        (
            vec!["--model-name", "hyoid12", "solve", "--beta", "80"],
            "choose a value from",
        ),
        (
            vec!["--model-name", "hyoid12", "table1"],
            "takes the 1991 model only",
        ),
        (
            vec!["--model-name", "hyoid12", "solve", "--head-weight", "50"],
            "carry their own masses",
        ),
        (
            vec!["--model-name", "hyoid12", "solve", "--helmet-mass", "9"],
            "outside 0 … 5 kg",
        ),
        (
            vec!["--model-name", "hyoid12", "solve", "--gz", "20"],
            "at most 12 G",
        ),
        (
            vec![
                "--model-name",
                "hyoid12",
                "solve",
                "--coordinate",
                "pitch9=3",
            ],
            "the model's coordinates are",
        ),
        (
            vec!["--model-name", "hyoid12", "--criterion", "paper", "solve"],
            "HYOID takes min-stress2 or min-max-activation",
        ),
        (
            vec!["solve", "--coordinate", "pitch1=3"],
            "use it with --model-name hyoid12",
        ),
        (
            vec!["solve", "--fibre-force", "along-tendon"],
            "--fibre-force applies to HYOID",
        ),
    ] {
        let (code, _, err) = neckload(&args);
        assert_eq!(code, 2, "{args:?}");
        assert!(err.contains(want), "{args:?}: {err}");
    }
}

/// A model's independent coordinates by name.
fn coordinate_names(m: &ChainModel) -> Vec<String> {
    m.coordinates.iter().map(|c| c.name.clone()).collect()
}

/// Writes `text` as `name` in a fresh folder and imports it.
fn import_text(name: &str, text: &str) -> Result<String, String> {
    let dir = std::env::temp_dir().join(format!("neckload-osim-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temp folder");
    let path = dir.join(name);
    std::fs::write(&path, text).expect("written");
    neckload::import::import_osim(&path).map_err(|e| e.to_string())
}

/// The line (1-based) of the first occurrence of `needle` in `text`.
fn line_of(text: &str, needle: &str) -> usize {
    let at = text
        .find(needle)
        .unwrap_or_else(|| panic!("{needle:?} not in the text"));
    text[..at].matches('\n').count() + 1
}

#[test]
fn the_importer_reads_an_allow_list_and_names_what_else_it_meets() {
    let thelen = "<Thelen2003Muscle name=\"t\"><max_isometric_force>100</max_isometric_force></Thelen2003Muscle>";
    let limit =
        "<CoordinateLimitForce name=\"l\"><coordinate>pitch</coordinate></CoordinateLimitForce>";
    for (what, extra, want) in [
        (
            "thelen",
            thelen,
            "<Thelen2003Muscle> in <ForceSet> is not read",
        ),
        (
            "limit",
            limit,
            "<CoordinateLimitForce> in <ForceSet> is not read",
        ),
    ] {
        let e = import_text(&format!("{what}.osim"), &synthetic(extra)).expect_err(what);
        assert!(e.contains(&format!("{what}.osim:31:1: {want}")), "{e}");
        assert!(e.contains("appliesForce"), "says how to leave it out: {e}");
    }
    // Switched off, it is left out, as OpenSim leaves it out.
    let off = thelen.replace(
        "<max_isometric_force>",
        "<appliesForce>false</appliesForce><max_isometric_force>",
    );
    let text = import_text("off.osim", &synthetic(&off)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(text.matches("[[muscle]]").count(), 1);
    // A property of a Millard muscle it does not know.
    let odd = synthetic("").replace(
        "<minimum_activation>",
        "<tendon_strain>0.1</tendon_strain><minimum_activation>",
    );
    let e = import_text("odd.osim", &odd).expect_err("an unknown muscle property");
    assert!(
        e.contains("odd.osim:")
            && e.contains("<tendon_strain> in <Millard2012EquilibriumMuscle> is not read"),
        "{e}"
    );
    // A constraint other than a coupler.
    let weld = synthetic("").replace(
        "<ForceSet>",
        "<ConstraintSet><objects><WeldConstraint name=\"w\"/></objects></ConstraintSet><ForceSet>",
    );
    let e = import_text("weld.osim", &weld).expect_err("a weld constraint");
    assert!(
        e.contains("<WeldConstraint> in <ConstraintSet> is not read"),
        "{e}"
    );
    // OpenSim's default minimum activation is 0.01.
    let text = import_text(
        "minact.osim",
        &synthetic("").replace("<minimum_activation>0.01</minimum_activation>", ""),
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert!(text.contains("minimum_activation = 0.01\n"), "{text}");
}

#[test]
fn the_importer_honours_couplers_switches_and_scale_factors() {
    let osim = osim_text();
    let coordinates = |toml: &str| -> Vec<String> {
        ChainModel::from_toml(toml, "t.toml")
            .unwrap_or_else(|e| panic!("{e}"))
            .coordinates
            .iter()
            .map(|c| c.name.clone())
            .collect()
    };
    let base = coordinates(HYOID12_TOML);
    // A coupler not enforced: its dependent coordinate is free, as in OpenSim.
    let off = osim.replacen(
        "<isEnforced>true</isEnforced>",
        "<isEnforced>false</isEnforced>",
        1,
    );
    let t = import_text("free.osim", &off).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(coordinates(&t).len(), base.len() + 1, "aux7jnt_r1 is free");
    assert!(coordinates(&t).contains(&"aux7jnt_r1".to_string()));
    // scale_factor multiplies the coupler's function.
    let scaled = osim.replacen(
        "<dependent_coordinate_name>aux7jnt_r1</dependent_coordinate_name>",
        "<dependent_coordinate_name>aux7jnt_r1</dependent_coordinate_name><scale_factor>2</scale_factor>",
        1,
    );
    let t = import_text("scaled.osim", &scaled).unwrap_or_else(|e| panic!("{e}"));
    let slope = |toml: &str| {
        let m = ChainModel::from_toml(toml, "t.toml").unwrap_or_else(|e| panic!("{e}"));
        m.couplers
            .iter()
            .find(|c| c.name == "aux7jnt_r1")
            .map(|c| c.slope)
            .expect("the coupler")
    };
    assert!((slope(&t) - 2.0 * slope(HYOID12_TOML)).abs() < 1e-15);
    // Bushing damping and the muscles' dynamics are kept.
    let m = common::hyoid();
    assert_eq!(
        m.bushings[0].damping_nm_s_per_rad,
        glam::DVec3::new(2.75, 1.375, 2.75)
    );
    assert_eq!(m.muscles[0].dynamics.force_velocity[5], 1.4);
    assert_eq!(
        m.muscles.iter().filter(|m| m.dynamics.rigid_tendon).count(),
        0
    );
}

/// Damaged copies of the HYOID file, as a new user might make them: each
/// is refused at the `.osim`'s own line (never at the TOML the importer
/// would write), or imports with the same six coordinates; none crashes.
#[test]
fn damaged_copies_of_hyoid_are_refused_at_their_own_line_or_import_unchanged() {
    let osim = osim_text();
    let base = coordinate_names(&common::hyoid());
    let deep = format!("{}{}", "<a>".repeat(100_000), "</a>".repeat(100_000));
    let mut cases: Vec<(String, String, Option<usize>)> = vec![
        (
            "deep".into(),
            osim.replacen("<credits>", &format!("{deep}<credits>"), 1),
            None,
        ),
        (
            "dependent".into(),
            osim.replacen(
                "<dependent_coordinate_name>aux7jnt_r1<",
                "<dependent_coordinate_name>zzaux7jnt_r1<",
                1,
            ),
            Some(line_of(&osim, "<dependent_coordinate_name>aux7jnt_r1<")),
        ),
        (
            "independent".into(),
            osim.replacen(
                "<independent_coordinate_names>roll2<",
                "<independent_coordinate_names>roll9<",
                1,
            ),
            Some(line_of(&osim, "<independent_coordinate_names>roll2<")),
        ),
        (
            "bushing frame".into(),
            osim.replacen(
                "<socket_frame2>/bodyset/cerv7<",
                "<socket_frame2>/bodyset/cerv77<",
                1,
            ),
            Some(line_of(&osim, "<socket_frame2>/bodyset/cerv7<")),
        ),
        (
            "path body".into(),
            osim.replacen(
                "<socket_parent_frame>/bodyset/skull</socket_parent_frame>",
                "<socket_parent_frame>/bodyset/skul</socket_parent_frame>",
                1,
            ),
            Some(line_of(
                &osim,
                "<socket_parent_frame>/bodyset/skull</socket_parent_frame>",
            )),
        ),
        ("truncated".into(), osim[..osim.len() / 2].to_string(), None),
        ("not xml".into(), "this is not an OpenSim file".into(), None),
        ("empty".into(), String::new(), None),
    ];
    // Each number of a muscle, a body or a bushing made absurd.
    for tag in [
        "max_isometric_force",
        "optimal_fiber_length",
        "tendon_slack_length",
        "mass",
        "pennation_angle_at_optimal",
        "rotational_stiffness",
        "minimum_activation",
        "rotational_damping",
    ] {
        for bad in ["nan", "1e999", "-1", "abc"] {
            let open = format!("<{tag}>");
            let Some(at) = osim.find(&open) else {
                panic!("no {open}")
            };
            let end = at + osim[at..].find("</").expect("a closing tag");
            let text = format!("{}{open}{bad}{}", &osim[..at], &osim[end..]);
            let line = osim[..at].matches('\n').count() + 1;
            // −1 is a fine minimum … no: every one of these is out of range.
            cases.push((format!("{tag}={bad}"), text, Some(line)));
        }
    }
    // A zero where a length or force must be positive.
    for tag in [
        "optimal_fiber_length",
        "tendon_slack_length",
        "max_isometric_force",
    ] {
        let text = osim
            .replacen(&format!("<{tag}>"), &format!("<{tag}>0<!--"), 1)
            .replacen(&format!("</{tag}>"), &format!("--></{tag}>"), 1);
        cases.push((
            format!("{tag}=0"),
            text,
            Some(line_of(&osim, &format!("<{tag}>"))),
        ));
    }
    // A second body of one name.
    let dup = osim.replacen("<Body name=\"cerv6\">", "<Body name=\"cerv7\">", 1);
    cases.push((
        "duplicate body".into(),
        dup,
        Some(line_of(&osim, "<Body name=\"cerv6\">")),
    ));
    println!("{} damaged copies", cases.len());
    for (what, text, line) in &cases {
        match import_text("damaged.osim", text) {
            Err(e) => {
                assert!(e.contains("damaged.osim:"), "{what}: {e}");
                assert!(
                    !e.contains(".toml"),
                    "{what}: the error points into the TOML: {e}"
                );
                if let Some(l) = line {
                    assert!(
                        e.contains(&format!("damaged.osim:{l}:")),
                        "{what}: wanted line {l}: {e}"
                    );
                }
            }
            Ok(toml) => {
                let m = ChainModel::from_toml(&toml, "t.toml")
                    .unwrap_or_else(|e| panic!("{what}: {e}"));
                let names = coordinate_names(&m);
                assert_eq!(names, base, "{what}: imported with other coordinates");
                panic!("{what}: a damaged copy imported without a word");
            }
        }
    }
}

/// Seeded random damage: a text value or a name of the HYOID file turned
/// into another number, nothing, or a misspelt name. Each copy is refused
/// at the `.osim` (never by the loader behind it) or imports with the same
/// six coordinates; none crashes.
#[test]
fn random_damage_to_hyoid_never_crashes_nor_changes_its_coordinates_silently() {
    let osim = osim_text();
    let base = coordinate_names(&common::hyoid());
    let doc = roxmltree::Document::parse(&osim).expect("the file parses");
    // Every text value and every name attribute, as byte ranges.
    let mut spots: Vec<std::ops::Range<usize>> = Vec::new();
    for n in doc.descendants() {
        if n.is_text() && n.text().is_some_and(|t| !t.trim().is_empty()) {
            spots.push(n.range());
        }
        if let Some(a) = n.attributes().find(|a| a.name() == "name") {
            spots.push(a.range_value());
        }
    }
    // NECKLOAD_FUZZ_CASES=1000 NECKLOAD_FUZZ_SEED=7 for a longer hunt.
    let env = |k: &str, d: u64| {
        std::env::var(k)
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(d)
    };
    let (cases, seed) = (
        env("NECKLOAD_FUZZ_CASES", 60),
        env("NECKLOAD_FUZZ_SEED", 26),
    );
    let mut rng = common::Rng::new(seed);
    let (mut refused, mut imported) = (0, 0);
    for case in 0..cases {
        let spot = spots[rng.below(spots.len())].clone();
        let old = &osim[spot.clone()];
        let new = match rng.below(5) {
            0 => "nan".to_string(),
            1 => "1e400".to_string(),
            2 => String::new(),
            3 => format!("-{}", old.trim()),
            _ => format!("{}x", old.trim()),
        };
        let text = format!("{}{new}{}", &osim[..spot.start], &osim[spot.end..]);
        match import_text("random.osim", &text) {
            Err(e) => {
                refused += 1;
                assert!(
                    e.contains("random.osim:"),
                    "case {case} ({old:?} → {new:?}): {e}"
                );
                assert!(
                    !e.contains("refused by the loader"),
                    "case {case} ({old:?} → {new:?}): the reader let it through: {e}"
                );
            }
            Ok(toml) => {
                imported += 1;
                let m = ChainModel::from_toml(&toml, "t.toml")
                    .unwrap_or_else(|e| panic!("case {case}: {e}"));
                let names = coordinate_names(&m);
                assert_eq!(
                    names, base,
                    "case {case} ({old:?} → {new:?}): other coordinates"
                );
            }
        }
    }
    println!("{cases} random damages (seed {seed}): {refused} refused at their line, {imported} imported with the same coordinates");
}
