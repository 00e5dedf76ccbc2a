//! A third model through the registry alone (issue 27): a two-body toy —
//! a head on one pivot, a flexor and an extensor at 20 mm from it —
//! registered in this file, and nothing outside it changed, appears in the
//! command line (`--model-name toy solve --json`, `sweep`, the list of
//! names in an error) with the numbers its own statics gives.

use std::sync::Arc;

use neckload::core::models::{
    CoordinateInfo, Entry, ForceNames, ModelSolution, NeckModel, Registry, Request, SolutionNumbers,
};
use neckload::core::Angle;

/// Head weight, N; its centre of mass above the pivot, mm; the muscles'
/// lever arm, mm.
const WEIGHT_N: f64 = 50.0;
const COM_MM: f64 = 100.0;
const ARM_MM: f64 = 20.0;

struct Toy;

struct ToySolution {
    beta_deg: f64,
    flexor_n: f64,
    extensor_n: f64,
    /// The force the head puts on the pivot, up (N).
    pivot_n: f64,
}

impl ToySolution {
    /// Moment balance about the pivot: the weight at `COM_MM · sin β` in
    /// front of it (flexion +) is held by the extensor, behind by the flexor.
    fn at(beta_deg: f64, gz: f64) -> ToySolution {
        let weight_moment_nmm = WEIGHT_N * gz * COM_MM * beta_deg.to_radians().sin();
        let extensor_n = (weight_moment_nmm / ARM_MM).max(0.0);
        let flexor_n = (-weight_moment_nmm / ARM_MM).max(0.0);
        ToySolution {
            beta_deg,
            flexor_n,
            extensor_n,
            pivot_n: WEIGHT_N * gz + flexor_n + extensor_n,
        }
    }
}

impl ModelSolution for ToySolution {
    fn numbers(&self) -> SolutionNumbers {
        SolutionNumbers {
            muscle_force_n: vec![self.flexor_n, self.extensor_n],
            muscle_capacity_n: vec![f64::NAN; 2],
            joint_load_n: vec![[self.pivot_n, 0.0, 0.0]],
        }
    }
    fn json(&self) -> Result<String, String> {
        let doc = serde_json::json!({
            "model": "toy",
            "pose": { "beta_deg": self.beta_deg },
            "muscles": { "flexor_n": self.flexor_n, "extensor_n": self.extensor_n },
            "joints": { "pivot": { "compression_n": self.pivot_n } },
        });
        serde_json::to_string_pretty(&doc).map_err(|e| e.to_string())
    }
    fn text(&self) -> String {
        format!(
            "toy at β {:.1}°: flexor {:.1} N, extensor {:.1} N, pivot {:.1} N\n",
            self.beta_deg, self.flexor_n, self.extensor_n, self.pivot_n
        )
    }
    fn csv_row(&self) -> String {
        format!(
            "{},{},{},{}",
            self.beta_deg, self.flexor_n, self.extensor_n, self.pivot_n
        )
    }
    fn is_ok(&self) -> bool {
        true
    }
}

impl NeckModel for Toy {
    fn name(&self) -> &str {
        "toy"
    }
    fn label(&self) -> String {
        "a head on one pivot, two muscles".into()
    }
    fn head_range_deg(&self, angle: Angle) -> (f64, f64) {
        match angle {
            Angle::Beta => (-60.0, 60.0),
            _ => (0.0, 0.0),
        }
    }
    fn coordinates(&self) -> Vec<CoordinateInfo> {
        vec![CoordinateInfo {
            name: "beta".into(),
            label: "flexion".into(),
            min_deg: -60.0,
            max_deg: 60.0,
        }]
    }
    fn solve<'m>(&'m self, r: &Request) -> Result<Box<dyn ModelSolution + 'm>, String> {
        let (lo, hi) = self.head_range_deg(Angle::Beta);
        let b = r.head_deg[0];
        if !(lo..=hi).contains(&b) {
            return Err(format!(
                "β = {b}° is outside the toy's range {lo}° to {hi}°"
            ));
        }
        if r.head_deg[1] != 0.0 || r.head_deg[2] != 0.0 {
            return Err("the toy only flexes: leave out --alpha and --gamma".into());
        }
        Ok(Box::new(ToySolution::at(b, r.loads.acceleration_g.z)))
    }
    fn force_names(&self) -> ForceNames {
        ForceNames {
            muscles: vec!["flexor".into(), "extensor".into()],
            joints: vec!["pivot".into()],
        }
    }
    fn csv_header(&self) -> String {
        "beta_deg,flexor_n,extensor_n,pivot_n".into()
    }
    fn as_any(&self) -> &dyn std::any::Any {
        self
    }
}

/// The shipped registry with the toy added: the one line a third model
/// needs.
fn registry() -> Registry {
    let mut r = Registry::builtin();
    r.register(Entry {
        name: "toy".into(),
        label: "Toy · 2 muscles".into(),
        build: Arc::new(|| Ok(Box::new(Toy))),
    });
    r
}

/// Runs the command line with the toy's registry: (exit code, stdout,
/// stderr).
fn run(args: &[&str]) -> (i32, String, String) {
    let (mut out, mut err) = (Vec::new(), Vec::new());
    let argv = std::iter::once("neckload")
        .chain(args.iter().copied())
        .map(Into::into);
    let code = neckload::cli::run_with(&registry(), argv, &mut out, &mut err);
    (
        code,
        String::from_utf8_lossy(&out).into_owned(),
        String::from_utf8_lossy(&err).into_owned(),
    )
}

#[test]
fn the_toy_solves_from_the_command_line_with_its_own_statics() {
    let (code, out, err) = run(&[
        "--model-name",
        "toy",
        "solve",
        "--json",
        "--beta",
        "30",
        "--gz",
        "2",
    ]);
    assert_eq!(code, 0, "{err}");
    let doc: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    // 50 N · 2 G · 100 mm · sin 30° = 5000 N·mm on a 20 mm arm.
    let ext = doc["muscles"]["extensor_n"].as_f64().expect("extensor");
    assert!((ext - 250.0).abs() < 1e-9, "{ext}");
    assert_eq!(doc["muscles"]["flexor_n"].as_f64(), Some(0.0));
    let pivot = doc["joints"]["pivot"]["compression_n"]
        .as_f64()
        .expect("pivot");
    assert!((pivot - 350.0).abs() < 1e-9, "{pivot}");
    let (code, text, _) = run(&["--model-name", "toy", "solve", "--beta", "-30"]);
    assert_eq!(code, 0);
    assert_eq!(
        text,
        "toy at β -30.0°: flexor 125.0 N, extensor 0.0 N, pivot 175.0 N\n"
    );
}

#[test]
fn the_toy_sweeps_through_the_default_sweep() {
    let (code, csv, err) = run(&[
        "--model-name",
        "toy",
        "sweep",
        "--from",
        "-10",
        "--to",
        "10",
        "--step",
        "10",
    ]);
    assert_eq!(code, 0, "{err}");
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines[0], "beta_deg,flexor_n,extensor_n,pivot_n");
    assert_eq!(lines.len(), 4, "{csv}");
    let mid: Vec<f64> = lines[2]
        .split(',')
        .map(|c| c.parse().expect("number"))
        .collect();
    assert_eq!(mid, [0.0, 0.0, 0.0, 50.0]);
    // The sweep's ends default to the model's range: −60° … 60° by 30°.
    let (_, csv, _) = run(&["--model-name", "toy", "sweep", "--step", "30"]);
    assert_eq!(csv.lines().count(), 6, "{csv}");
}

#[test]
fn the_registry_lists_the_toy_and_its_errors_reach_the_user() {
    let (code, _, err) = run(&["--model-name", "nope", "solve"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("snijders1991, hyoid12, ninebody, toy"),
        "{err}"
    );
    let (code, _, err) = run(&["--model-name", "toy", "solve", "--beta", "70"]);
    assert_eq!(code, 2);
    assert!(err.contains("outside the toy's range"), "{err}");
    // A command only the 1991 model takes is refused, naming the model.
    let (code, _, err) = run(&["--model-name", "toy", "table1"]);
    assert_eq!(code, 2);
    assert!(err.contains("does not take the model \"toy\""), "{err}");
    // The shipped registry does not hold it.
    assert!(!Registry::builtin().names().contains(&"toy"));
}

#[cfg(feature = "app")]
#[path = "common/ui.rs"]
mod ui_common;

/// The toy in the app: the model switch lists it, choosing it shows its
/// generic view (sliders, its table), and a link opens it at a pose.
#[cfg(feature = "app")]
mod app {
    use egui_kittest::kittest::Queryable;
    use neckload::app::NeckloadApp;

    use super::ui_common;

    fn harness() -> egui_kittest::Harness<'static, NeckloadApp> {
        let mut h = ui_common::app_harness();
        h.state_mut().registry = super::registry();
        h.run();
        h
    }

    #[test]
    fn the_model_switch_lists_the_toy_and_shows_its_view() {
        let mut h = harness();
        h.get_by_value("Snijders 1991 · 14 lines").click();
        h.run();
        h.get_by_label("Toy · 2 muscles").click();
        h.run();
        h.run();
        assert_eq!(h.state().shown_name(), "toy");
        assert!(h
            .query_by_label_contains("toy at β 0.0°: flexor 0.0 N, extensor 0.0 N, pivot 50.0 N")
            .is_some());
        // Its one moving angle has a slider; α and γ, fixed, have none.
        assert!(h.query_all_by_label_contains("β beta").next().is_some());
        assert!(h.query_all_by_label_contains("α alpha").next().is_none());
        h.state_mut().set_head_deg(30.0, 0.0, 0.0);
        h.run();
        h.snapshot_options("third_model_toy", &ui_common::snapshot_options());
        // And back.
        h.get_by_value("Toy · 2 muscles").click();
        h.run();
        h.get_by_label("Snijders 1991 · 14 lines").click();
        h.run();
        assert_eq!(h.state().shown_name(), "snijders1991");
    }

    #[test]
    fn a_link_opens_the_toy_at_a_pose_and_says_what_it_cannot_use() {
        let mut h = harness();
        h.state_mut().apply_link("#model=toy&beta=30&helmet=2");
        h.run();
        let app = h.state();
        assert_eq!(app.shown_name(), "toy");
        let doc: serde_json::Value = serde_json::from_str(&app.shown_json()).expect("JSON");
        let ext = doc["muscles"]["extensor_n"].as_f64().expect("extensor");
        assert!((ext - 125.0).abs() < 1e-9, "{ext}");
        assert_eq!(app.link(), "#model=toy&beta=30");
        let notice = app.notice.clone().unwrap_or_default();
        assert!(
            notice.contains("helmet is not a setting of toy"),
            "{notice}"
        );
        // β beyond its range is clamped, and said.
        h.state_mut().apply_link("#model=toy&beta=80");
        assert_eq!(h.state().link(), "#model=toy&beta=60");
        let notice = h.state().notice.clone().unwrap_or_default();
        assert!(
            notice.contains("outside -60.0° … 60.0° for toy"),
            "{notice}"
        );
    }

    #[test]
    fn the_lessons_menu_says_lessons_take_the_1991_model_and_starting_one_shows_it() {
        let mut h = harness();
        h.state_mut().apply_link("#model=toy");
        h.run();
        h.get_by_label("Lessons").click();
        h.run();
        assert!(h
            .query_by_label_contains("lessons and compare mode take the 1991 model")
            .is_some());
        let first = h.state_mut().lessons()[0].id.clone();
        h.state_mut()
            .start_lesson(&first, 1)
            .expect("a built-in lesson");
        h.run();
        assert_eq!(h.state().shown_name(), "snijders1991");
    }

    #[test]
    fn a_link_to_a_model_file_says_so_instead_of_showing_another() {
        let mut h = harness();
        h.state_mut().apply_link("#model=file:mine.toml&beta=10");
        let app = h.state();
        assert_eq!(app.shown_name(), "snijders1991");
        let notice = app.notice.clone().unwrap_or_default();
        assert!(notice.contains("a model file opened from disk"), "{notice}");
    }
}
