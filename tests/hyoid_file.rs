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

#[test]
fn importing_hyoid_again_gives_the_committed_file() {
    if !Path::new(OSIM).exists() {
        println!("{OSIM} is not here (a clean CI clone): the committed file is checked by the other tests");
        return;
    }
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
        e.contains("wrap.osim:31:1: <WrapCylinder> is not read"),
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
    assert_eq!(v["schema"], 1);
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
            && rows[0].contains("C7-T1_compression_n"),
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
    ] {
        let (code, _, err) = neckload(&args);
        assert_eq!(code, 2, "{args:?}");
        assert!(err.contains(want), "{args:?}: {err}");
    }
}
