//! The command line, run as a user would: exit codes, messages, JSON, CSV.

mod common;

use common::neckload;

#[test]
fn solve_prints_a_readable_table() {
    let (code, out, err) = neckload(&["solve", "--beta", "30", "--alpha", "0", "--gamma", "10"]);
    assert_eq!(code, 0, "{err}");
    for w in [
        "β = 30.00°",
        "γ = 10.00°",
        "status: ok",
        "FTRL",
        "FN",
        "FK",
        "FR",
        "FT",
        "chosen:",
    ] {
        assert!(out.contains(w), "missing {w} in\n{out}");
    }
}

#[test]
fn solve_json_follows_the_schema_and_balances() {
    let (code, out, err) = neckload(&[
        "solve",
        "--beta",
        "-40",
        "--gz",
        "3",
        "--helmet-mass",
        "1.5",
        "--helmet-com",
        "90,0,200",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("valid JSON");
    assert_eq!(v["schema"], 2);
    assert_eq!(v["status"], "ok");
    assert_eq!(v["pose"]["beta_deg"], -40.0);
    assert_eq!(v["loads"]["acceleration_g"][2], 3.0);
    assert_eq!(v["loads"]["helmet"]["mass_kg"], 1.5);
    let bodies = v["bodies"].as_array().expect("bodies");
    let names: Vec<&str> = bodies.iter().filter_map(|b| b["name"].as_str()).collect();
    assert_eq!(names, ["C0", "C1", "C2-C7"]);
    let c0: Vec<&str> = bodies[0]["forces"]
        .as_array()
        .expect("forces")
        .iter()
        .filter_map(|f| f["name"].as_str())
        .collect();
    for n in ["W", "helmet", "FTRL", "FTRR", "FSCML", "FSCMR", "FRC", "FN"] {
        assert!(c0.contains(&n), "C0 lacks {n}: {c0:?}");
    }
    for b in bodies {
        for k in ["residual_force_n", "residual_moment_nmm"] {
            let r: f64 = b[k]
                .as_array()
                .expect("residual")
                .iter()
                .map(|x| x.as_f64().expect("num").powi(2))
                .sum::<f64>()
                .sqrt();
            assert!(r < 1e-6, "{k} {r}");
        }
    }
    assert!(v["points"]["TC"].is_array());
    assert_eq!(v["steps"][0]["chosen"].as_array().map(Vec::len), Some(3));
    assert_eq!(v["joint_coordinates"].as_array().map(Vec::len), Some(10));
}

#[test]
fn out_of_range_and_non_finite_angles_exit_2_with_the_range() {
    let (code, out, err) = neckload(&["solve", "--beta", "60"]);
    assert_eq!(code, 2);
    assert!(out.is_empty());
    assert!(err.contains("-89° to 45°"), "{err}");
    let (code, _, err) = neckload(&["solve", "--gamma", "nan"]);
    assert_eq!(code, 2);
    assert!(err.contains("gamma is not a finite number"), "{err}");
    let (code, _, err) = neckload(&["solve", "--beta", "thirty"]);
    assert_eq!(code, 2);
    assert!(err.contains("--beta"), "{err}");
    let (code, _, err) = neckload(&["solve", "--head-weight", "-5"]);
    assert_eq!(code, 2);
    assert!(err.contains("head weight"), "{err}");
    let (code, _, err) = neckload(&["solve", "--gz", "25"]);
    assert_eq!(code, 2);
    assert!(err.contains("20 G"), "{err}");
    let (code, _, err) = neckload(&["solve", "--helmet-mass", "1", "--helmet-com", "1,2"]);
    assert_eq!(code, 2);
    assert!(err.contains("X,Y,Z"), "{err}");
}

#[test]
fn a_broken_model_file_exits_2_naming_file_and_line() {
    let dir = std::env::temp_dir().join(format!("neckload-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join("broken.toml");
    let text = neckload::core::model::BUILTIN_MODEL_TOML.replacen(
        r#"points = ["PO", "ATRL"]"#,
        r#"points = ["PO", "NOPE"]"#,
        1,
    );
    std::fs::write(&path, text).expect("write");
    let p = path.to_string_lossy().into_owned();
    let (code, out, err) = neckload(&["--model", &p, "solve"]);
    assert_eq!(code, 2);
    assert!(out.is_empty());
    assert!(
        err.contains(&format!("{p}:")) && err.contains("unknown point 'NOPE'"),
        "{err}"
    );
    assert!(err.contains("leave out --model"), "{err}");
    // A valid copy works the same as the built-in model.
    std::fs::write(&path, neckload::core::model::BUILTIN_MODEL_TOML).expect("write");
    let (code, a, _) = neckload(&["--model", &p, "solve", "--json"]);
    let (_, b, _) = neckload(&["solve", "--json"]);
    assert_eq!(code, 0);
    assert_eq!(a, b);
    let (code, _, err) = neckload(&["--model", "/no/such/file.toml", "table1"]);
    assert_eq!(code, 2);
    assert!(err.contains("cannot read"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn sweep_writes_one_row_per_pose() {
    let dir = std::env::temp_dir().join(format!("neckload-sweep-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let csv = dir.join("beta.csv");
    let c = csv.to_string_lossy().into_owned();
    let (code, out, err) = neckload(&[
        "sweep", "--angle", "beta", "--from", "-89", "--to", "45", "--step", "0.5", "--csv", &c,
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("wrote 269 poses"), "{out}");
    let text = std::fs::read_to_string(&csv).expect("csv written");
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 270);
    assert!(lines[0].starts_with("beta_deg,alpha_deg,gamma_deg,status,FTRL_n"));
    assert!(
        lines[0].contains("FN_n") && lines[0].contains("FR_z_n") && lines[0].contains("chosen_C0")
    );
    let cols = lines[0].split(',').count();
    assert!(lines.iter().all(|l| l.split(',').count() == cols));
    assert!(lines[1].starts_with("-89,0,0,ok"), "{}", lines[1]);
    assert!(lines[269].starts_with("45,0,0,ok"), "{}", lines[269]);
    // To stdout without --csv; a bad sweep is an error.
    let (code, out, _) = neckload(&[
        "sweep", "--angle", "gamma", "--from", "0", "--to", "10", "--step", "5",
    ]);
    assert_eq!(code, 0);
    assert_eq!(out.lines().count(), 4);
    let (code, _, err) = neckload(&["sweep", "--angle", "alpha", "--from", "0", "--to", "80"]);
    assert_eq!(code, 2);
    assert!(err.contains("-55° to 55°"), "{err}");
    let (code, _, err) = neckload(&["sweep", "--step", "0"]);
    assert_eq!(code, 2);
    assert!(err.contains("greater than 0"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn table1_prints_the_comparison() {
    let (code, out, err) = neckload(&["table1"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("| neutral | 68 | 71.4 |"), "{out}");
    assert!(out.contains("Mean |ΔFK|"), "{out}");
    // Straight against wrapped, beside each other.
    assert!(out.contains("| γ = 50° | 147.4 | 194.7 |"), "{out}");
}

#[test]
fn paths_switch_between_straight_and_wrapped_lines() {
    let json = |paths: &str| {
        let (code, out, err) = neckload(&["solve", "--gamma", "50", "--json", "--paths", paths]);
        assert_eq!(code, 0, "{err}");
        serde_json::from_str::<serde_json::Value>(&out).expect("json")
    };
    let (p, w) = (json("paper"), json("wrapped"));
    assert_eq!(p["paths"], "paper");
    assert_eq!(w["paths"], "wrapped");
    let wraps = |v: &serde_json::Value, name: &str| {
        v["muscle_paths"]
            .as_array()
            .expect("array")
            .iter()
            .find(|m| m["name"] == name)
            .map(|m| m["wraps"].as_array().expect("wraps").len())
    };
    assert_eq!(wraps(&p, "FSCML"), Some(0));
    assert_eq!(wraps(&w, "FSCML"), Some(1));
    // The default is the model file's: wrapped.
    let (_, out, _) = neckload(&["solve", "--gamma", "50", "--json"]);
    assert!(out.contains("\"paths\": \"wrapped\""), "{out}");
    let (code, _, err) = neckload(&["solve", "--paths", "curved"]);
    assert_eq!(code, 2);
    assert!(err.contains("paper") && err.contains("wrapped"), "{err}");
    // A pose that becomes infeasible with wrapping says so, in words.
    let (code, out, _) = neckload(&["solve", "--gamma", "75"]);
    assert_eq!(code, 0);
    assert!(out.contains("INFEASIBLE"), "{out}");
}

#[test]
fn help_and_no_command() {
    let (code, out, _) = neckload(&["--help"]);
    assert_eq!(code, 0);
    for w in ["solve", "sweep", "table1", "bench"] {
        assert!(out.contains(w), "{out}");
    }
    let (code, _, err) = neckload(&["frobnicate"]);
    assert_eq!(code, 2);
    assert!(err.contains("frobnicate"), "{err}");
}

#[test]
fn render_writes_a_png_or_says_why_not() {
    let dir = std::env::temp_dir().join(format!("neckload-render-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let png = dir.join("pose.png");
    let p = png.to_string_lossy().into_owned();
    let (code, out, err) = neckload(&[
        "render", "--beta", "30", "--view", "lateral", "--width", "320", "--height", "240",
        "--out", &p,
    ]);
    if cfg!(feature = "app") {
        assert_eq!(code, 0, "{err}");
        assert!(out.contains("wrote 320×240 px"), "{out}");
        let bytes = std::fs::read(&png).expect("png written");
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    } else {
        assert_eq!(code, 2);
        assert!(err.contains("`app` feature"), "{err}");
    }
    let (code, _, err) = neckload(&["render", "--view", "sideways", "--out", &p]);
    assert_eq!(code, 2);
    assert!(err.contains("oblique, lateral, frontal or dorsal"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn sensitivity_prints_both_studies_beside_the_papers_figures() {
    let (code, out, err) = neckload(&["--paths", "paper", "sensitivity", "--samples", "300"]);
    assert_eq!(code, 0, "{err}");
    for part in [
        "## One at a time",
        "| pose | parameter | file value | result | base | −10 % | +10 % |",
        "φ₀",
        "The paper: varying φ₀ moved FR by up to 25 %. Here, φ₀ ±10 %: as a joint angle (E, C2, C1 and the head turned about O), FR moves by up to",
        "; with E alone turned about O, FR moves by up to",
        "## All at once: 300 samples",
        "| neutral | FR | 129.6 N |",
        "The paper: with all parameters varied by 10 %, FR deviated by up to 60 %.",
    ] {
        assert!(out.contains(part), "missing {part:?} in\n{out}");
    }
    // The same seed gives the same table.
    let (_, again, _) = neckload(&["--paths", "paper", "sensitivity", "--samples", "300"]);
    let table = |s: &str| {
        s.lines()
            .filter(|l| l.starts_with('|'))
            .collect::<Vec<_>>()
            .join("\n")
    };
    assert_eq!(table(&out), table(&again));
}

#[test]
fn criterion_and_segment_weights_show_in_the_report() {
    let (code, out, err) = neckload(&["--criterion", "min-stress2", "solve", "--beta", "30"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("criterion: min-stress2"), "{out}");
    let (code, out, err) = neckload(&["solve", "--segment-weights", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("json");
    assert_eq!(v["criterion"], "paper");
    assert_eq!(v["loads"]["segment_weights"], true);
    let names: Vec<&str> = v["bodies"][2]["forces"]
        .as_array()
        .expect("forces")
        .iter()
        .filter_map(|f| f["name"].as_str())
        .collect();
    assert!(
        names.contains(&"W_C7") && names.contains(&"W_C2"),
        "{names:?}"
    );
    assert!(v["capacity"].as_array().expect("capacity").len() == 14);
    let (code, _, err) = neckload(&["--criterion", "fastest", "solve"]);
    assert_eq!(code, 2);
    assert!(err.contains("min-max-activation"), "{err}");
}

#[test]
fn sensitivity_at_a_bad_pose_exits_2_with_the_range() {
    let (code, _, err) = neckload(&["sensitivity", "--at", "100,0,0", "--samples", "10"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("β = 100°") && err.contains("-89° to 45°"),
        "{err}"
    );
    let (code, _, err) = neckload(&["sensitivity", "--at", "abc"]);
    assert_eq!(code, 2);
    assert!(err.contains("BETA,ALPHA,GAMMA"), "{err}");
}

/// Both models' sweep CSVs write one number format, every digit of the
/// value: a muscle's force in the CSV is the JSON's to the last bit.
#[test]
fn both_models_sweeps_write_the_numbers_of_their_json() {
    for (model, muscle) in [("snijders1991", "FTRL"), ("hyoid12", "trap_cl")] {
        let (code, csv, err) = neckload(&[
            "--model-name",
            model,
            "sweep",
            "--from",
            "20",
            "--to",
            "20",
            "--step",
            "1",
        ]);
        assert_eq!(code, 0, "{model}: {err}");
        let (code, json, err) =
            neckload(&["--model-name", model, "solve", "--json", "--beta", "20"]);
        assert_eq!(code, 0, "{model}: {err}");
        let doc: serde_json::Value = serde_json::from_str(&json).expect("JSON");
        // (The two JSONs list muscle forces under their own names: the
        // 1991 model's `forces[].value_n`, a chain's `muscles[].force_n`.)
        let (list, field) = match model {
            "snijders1991" => ("forces", "value_n"),
            _ => ("muscles", "force_n"),
        };
        let want = doc[list]
            .as_array()
            .and_then(|ms| ms.iter().find(|m| m["name"] == muscle))
            .and_then(|m| m[field].as_f64())
            .unwrap_or_else(|| panic!("{model}: {muscle} in the JSON"));
        let mut lines = csv.lines();
        let header: Vec<&str> = lines.next().expect("header").split(',').collect();
        let row: Vec<&str> = lines.next().expect("a row").split(',').collect();
        let col = header
            .iter()
            .position(|h| *h == format!("{muscle}_n"))
            .expect("its column");
        let got: f64 = row[col].parse().expect("a number");
        assert!(want > 0.5, "{model}: {muscle} pulls ({want} N)");
        // Six decimals (a chain's CSV before) would miss by 1e-7 relative.
        assert!(
            ((got - want) / want).abs() < common::tol::SAME_SOLVE_REL,
            "{model}: {muscle}: the CSV's {got} against the JSON's {want}"
        );
    }
}
