//! Compare mode: "Pin as A" from the forces panel, B against A in every
//! bar (B − A and B/A from the two solutions), the link carrying A both
//! ways, swap and unpin, and snapshots of the wide and the phone layout.

#[path = "common/ui.rs"]
mod ui_common;

use egui_kittest::kittest::Queryable;
use neckload::app::{compare, Inputs};
use neckload::core::wrap::path::PathCache;
use neckload::core::{Model, Solution};
use ui_common::{app_harness, app_harness_sized, set_pose, snapshot_options};

fn solve(m: &Model, i: &Inputs) -> Solution {
    Solution::solve_with(
        m,
        i.pose(),
        i.loads(),
        &i.options,
        &mut PathCache::default(),
    )
    .expect("a solution")
}

#[test]
fn pinning_shows_b_against_a_in_every_bar() {
    let mut h = app_harness();
    h.run();
    h.get_by_label("Pin as A (compare)").click();
    h.run();
    set_pose(&mut h, 40.0, 0.0, 0.0);
    h.run();
    assert!(h
        .query_by_label_contains("Comparing B (now) with A (pinned)")
        .is_some());
    assert!(h.query_by_label_contains("β° A 0, B 40").is_some());
    // FR's bar: B at β 40°, A neutral, both from their own solutions.
    let m = Model::builtin().expect("model");
    let a_in = Inputs::defaults(&m);
    let mut b_in = a_in;
    b_in.angles_deg[0] = 40.0;
    let fr = |s: &Solution| s.steps[2].expect("FR solved").reaction_n.length();
    let (a, b) = (fr(&solve(&m, &a_in)), fr(&solve(&m, &b_in)));
    // The bar's text, written here from the two numbers (not by the
    // function that writes it): A, B − A and B / A.
    let want = format!("A {a:.1} N · {:+.1} N · ×{:.2}", b - a, b / a);
    assert_eq!(compare::against_text(b, Some(a)), want);
    assert!(
        h.query_by_label_contains(&want).is_some(),
        "FR's bar says {want}"
    );
    // The JS API's numbers are the same.
    let st: serde_json::Value =
        serde_json::from_str(&h.state().compare_state_json()).expect("JSON");
    let f = st["forces"]
        .as_array()
        .expect("forces")
        .iter()
        .find(|f| f["name"] == "FR")
        .expect("FR");
    assert!((f["a_n"].as_f64().expect("a") - a).abs() < 1e-9);
    assert!((f["b_n"].as_f64().expect("b") - b).abs() < 1e-9);
    assert!((f["ratio"].as_f64().expect("ratio") - b / a).abs() < 1e-9);
    assert_eq!(st["a"], "beta:0,alpha:0,gamma:0");
}

#[test]
fn the_link_carries_a_and_a_link_without_it_unpins() {
    let mut h = app_harness();
    h.run();
    h.state_mut()
        .apply_link("#beta=30&gz=3&compare=beta:0,alpha:0,gamma:0,helmet:2,helmet_at:20,0,30");
    h.run();
    let app = h.state();
    assert_eq!(app.notice, None);
    let a = &app.compare.as_ref().expect("A pinned").inputs;
    assert_eq!(a.angles_deg, [0.0; 3]);
    assert_eq!(a.g, [0.0, 0.0, 1.0]);
    assert!(a.helmet_on && a.helmet_mass_kg == 2.0);
    assert_eq!(a.helmet_com_mm, [20.0, 0.0, 30.0]);
    assert_eq!(app.inputs.angles_deg[0], 30.0);
    let link = app.link();
    assert!(
        link.ends_with("&compare=beta:0,alpha:0,gamma:0,helmet:2,helmet_at:20,0,30"),
        "{link}"
    );
    // The link read back gives the same A and B.
    let (a0, b0) = (*a, app.inputs);
    h.state_mut().apply_link(&link);
    assert_eq!(h.state().compare.as_ref().map(|p| p.inputs), Some(a0));
    assert_eq!(h.state().inputs, b0);
    // A bad value in A is named, and A keeps the rest.
    h.state_mut().apply_link("#beta=10&compare=beta:300,gz:2");
    let app = h.state();
    let notice = app.notice.clone().unwrap_or_default();
    assert!(notice.contains("compare (A): ignored beta=300"), "{notice}");
    assert_eq!(app.compare.as_ref().map(|p| p.inputs.g[2]), Some(2.0));
    h.state_mut().apply_link("#beta=10");
    assert!(h.state().compare.is_none());
}

#[test]
fn swap_and_unpin() {
    let mut h = app_harness();
    h.run();
    h.state_mut().pin_a();
    set_pose(&mut h, 0.0, 0.0, 60.0);
    h.get_by_label("swap A and B").click();
    h.run();
    assert_eq!(h.state().inputs.angles_deg, [0.0; 3]);
    assert_eq!(
        h.state().compare.as_ref().map(|p| p.inputs.angles_deg),
        Some([0.0, 0.0, 60.0])
    );
    assert!(h
        .state()
        .link()
        .contains("&compare=beta:0,alpha:0,gamma:60"));
    h.get_by_label("unpin A").click();
    h.run();
    assert!(h.state().compare.is_none());
    assert!(h.query_by_label("Pin as A (compare)").is_some());
    assert_eq!(h.state().compare_state_json(), "null");
}

#[test]
fn snapshot_compare_mode_wide() {
    // No helmet against a 2 kg helmet at +5 Gz, looking down 20°.
    let link = "#beta=20&gz=5&helmet=2&compare=beta:20,alpha:0,gamma:0,gz:5&plots=1";
    let mut h = app_harness();
    h.run();
    h.state_mut().apply_link(link);
    h.run_steps(3);
    h.snapshot_options("ui_compare", &snapshot_options());
}

#[test]
fn snapshot_compare_mode_on_a_phone() {
    let mut p = app_harness_sized([390.0, 844.0]);
    p.run();
    p.state_mut()
        .apply_link("#beta=40&compare=beta:0,alpha:0,gamma:0");
    p.run();
    p.get_by_label("forces").click();
    p.run_steps(3);
    assert!(p.query_by_label_contains("Comparing B").is_some());
    p.snapshot_options("ui_phone_compare", &snapshot_options());
}
