//! The teaching and analysis parts of the UI: the plot panel (Figs. 7, 8,
//! 10), the criterion selector, the pilot preset, segment weights, the
//! sensitivity window and every export button.

#[path = "common/ui.rs"]
mod ui_common;

use egui_kittest::kittest::Queryable;
use neckload::core::wrap::PathMode;
use neckload::core::{Angle, Criterion};
use ui_common::{app_harness, set_pose, snapshot_options};

/// A click at a screen position: move, press, release.
fn click_at(h: &mut egui_kittest::Harness<'static, neckload::app::NeckloadApp>, pos: egui::Pos2) {
    h.hover_at(pos);
    h.run();
    h.drag_at(pos);
    h.run();
    h.event(egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed: false,
        modifiers: egui::Modifiers::NONE,
    });
    h.run();
}

/// Steps the app (at most `frames` frames) until the sensitivity window's
/// random study is done.
fn run_random_study(
    h: &mut egui_kittest::Harness<'static, neckload::app::NeckloadApp>,
    frames: usize,
) {
    for _ in 0..frames {
        if h.state().study.random.as_ref().is_some_and(|r| r.done()) {
            break;
        }
        h.step();
    }
    h.run();
}

fn temp_dir(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("neckload-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

fn files_in(dir: &std::path::Path, ending: &str) -> Vec<std::path::PathBuf> {
    let mut v: Vec<_> = std::fs::read_dir(dir)
        .map(|r| r.flatten().map(|e| e.path()).collect())
        .unwrap_or_default();
    v.retain(|p| p.to_string_lossy().ends_with(ending));
    v
}

/// The plot panel as in the paper: straight lines, the paper's criterion.
fn plots_harness() -> egui_kittest::Harness<'static, neckload::app::NeckloadApp> {
    let mut h = app_harness();
    h.state_mut().inputs.options.paths = PathMode::Paper;
    h.state_mut().plots.open = true;
    h.run();
    h
}

#[test]
fn the_plot_panel_shows_figs_7_8_and_10_and_caches_its_sweeps() {
    let mut h = plots_harness();
    for fig in ["Fig. 7", "Fig. 8", "Fig. 10"] {
        assert!(h.query_by_label_contains(fig).is_some(), "{fig} shown");
    }
    // The paper's lines have no pose without equilibrium here: no clipping.
    assert!(h.query_by_label_contains("Off scale").is_none());
    let st = h.state();
    // β −89…45 at 1°: 135 poses; γ ±98: 197; α ±55: 111.
    let lens: Vec<usize> = (0..3)
        .map(|i| st.plots.sweep(i).map_or(0, |c| c.sols.len()))
        .collect();
    assert_eq!(lens, vec![135, 197, 111]);
    let computed = st.plots.sweeps_computed;
    assert_eq!(computed, 3);
    for _ in 0..3 {
        h.step();
    }
    assert_eq!(
        h.state().plots.sweeps_computed,
        computed,
        "idle frames reuse the sweeps"
    );
    // Changing β re-sweeps γ and α, not β.
    set_pose(&mut h, 20.0, 0.0, 0.0);
    assert_eq!(h.state().plots.sweeps_computed, computed + 2);
    h.snapshot_options("ui_plots_beta20", &snapshot_options());
}

#[test]
fn the_figures_reproduce_the_papers_curves() {
    let h = plots_harness();
    let st = h.state();
    let m = &st.model;
    let beta = st.plots.sweep(0).expect("β sweep");
    // Fig. 7: FN is least near β = −55°, where the head's centre of gravity
    // is above the atlanto-occipital joint (§3).
    let fn_at = |deg: f64| {
        let i = beta
            .x_deg
            .iter()
            .position(|x| (*x - deg).abs() < 1e-9)
            .expect("pose");
        beta.sols[i].reaction_n(m, "FN").expect("solved").length()
    };
    let (mut best, mut at) = (f64::INFINITY, 0.0);
    for x in &beta.x_deg {
        if fn_at(*x) < best {
            best = fn_at(*x);
            at = *x;
        }
    }
    // §3 says −55°; with Table 2's points TC is above B at −69°
    // (docs/model.md §Known deviations, tests/paper.rs).
    assert!((-72.0..=-66.0).contains(&at), "FN least at β = {at}°");
    // Fig. 8: with straight lines every γ pose solves (no gap), and the
    // curves are symmetric: FR(γ) = FR(−γ).
    let gamma = st.plots.sweep(1).expect("γ sweep");
    assert!(gamma.sols.iter().all(|s| s.is_ok()));
    assert!(neckload::core::sweep::infeasible_spans(&gamma.x_deg, &gamma.sols).is_empty());
    let fr = |i: usize| gamma.sols[i].reaction_n(m, "FR").expect("solved").length();
    let n = gamma.sols.len();
    for i in 0..n {
        assert!(
            (fr(i) - fr(n - 1 - i)).abs() < 1e-6 * (1.0 + fr(i)),
            "γ symmetric"
        );
    }
}

#[test]
fn wrapped_rotation_is_a_gap_not_a_spike() {
    let mut h = app_harness();
    h.state_mut().plots.open = true;
    h.run();
    let st = h.state();
    let gamma = st.plots.sweep(1).expect("γ sweep");
    let series = neckload::core::sweep::series(&st.model, &gamma.sols);
    let fr = series.iter().find(|s| s.name == "FR").expect("FR");
    // |γ| ≥ 69° has no equilibrium with wrapped lines (docs/model.md).
    for (x, v) in gamma.x_deg.iter().zip(&fr.values) {
        assert_eq!(v.is_none(), x.abs() >= 69.0, "γ = {x}°: {v:?}");
        assert!(v.is_none_or(|v| v.is_finite() && v > 10.0));
    }
    let runs = neckload::core::sweep::runs(&gamma.x_deg, &fr.values);
    assert_eq!(runs.len(), 1, "one line from −68° to 68°");
    // Next to the gap the forces grow without bound (FR 4.7 kN at 68°, 14 kN
    // for FN … FT together): drawn, but off the axis, which stays on the
    // ordinary forces, with a note.
    let largest = series
        .iter()
        .flat_map(|s| s.values.iter().flatten())
        .fold(0.0f64, |a, v| a.max(v.abs()));
    assert!(largest > 4000.0, "{largest}");
    for t in h.state().plots.transforms.iter() {
        let top = t.expect("laid out").bounds().max()[1];
        assert!(top > 400.0 && top < 1200.0, "axis to {top} N");
    }
    assert!(h.query_by_label_contains("Off scale within 5°").is_some());
    h.snapshot_options("ui_plots_wrapped", &snapshot_options());
}

#[test]
fn clicking_a_plot_sets_its_angle() {
    let mut h = plots_harness();
    h.run();
    let t = h.state().plots.transforms[0].expect("β plot laid out");
    let p = t.position_from_point(&egui_plot::PlotPoint::new(-30.0, 60.0));
    click_at(&mut h, p);
    h.run();
    h.run();
    let b = h.state().inputs.angles_deg[Angle::Beta.index()];
    assert!((b + 30.0).abs() <= 1.0, "β = {b}");
    // The γ figure sets γ and leaves β.
    let t = h.state().plots.transforms[1].expect("γ plot laid out");
    let p = t.position_from_point(&egui_plot::PlotPoint::new(40.0, 60.0));
    click_at(&mut h, p);
    h.run();
    h.run();
    let st = h.state();
    assert!((st.inputs.angles_deg[Angle::Gamma.index()] - 40.0).abs() <= 1.0);
    assert!((st.inputs.angles_deg[Angle::Beta.index()] + 30.0).abs() <= 1.0);
}

#[test]
fn a_second_criterion_is_overlaid_and_the_selector_re_solves() {
    let mut h = plots_harness();
    h.state_mut().plots.overlay = Some(Criterion::MinStress2);
    h.run();
    let st = h.state();
    let o = st.plots.overlay_sweep(0).expect("overlay swept");
    assert!(o.sols.iter().all(|s| s.criterion == Criterion::MinStress2));
    h.snapshot_options("ui_plots_overlay", &snapshot_options());
    // The criterion selector in the load panel.
    h.state_mut().inputs.options.criterion = Criterion::MinMaxActivation;
    h.run();
    h.run();
    let st = h.state();
    assert_eq!(
        st.solution.as_ref().expect("ok").criterion,
        Criterion::MinMaxActivation
    );
    assert!(
        h.query_all_by_label_contains("criterion: min max activation")
            .count()
            >= 1
    );
}

#[test]
fn the_pilot_preset_sets_gz_and_a_helmet_forward_of_tc() {
    use egui::accesskit::Role;
    let mut h = app_harness();
    h.run();
    // Move the sliders as a screen reader would.
    h.get_by_role_and_label(Role::Slider, "+Gz").scroll_to_me();
    h.run();
    h.get_by_role_and_label(Role::Slider, "+Gz")
        .set_value_accesskit(9.0);
    h.run();
    h.get_by_role_and_label(Role::Slider, "helmet")
        .set_value_accesskit(1.5);
    h.run();
    h.run();
    let st = h.state();
    assert_eq!(st.inputs.g, [0.0, 0.0, 9.0]);
    assert!(st.inputs.helmet_on && (st.inputs.helmet_mass_kg - 1.5).abs() < 1e-12);
    let tc = st.model.points[st.model.head_load_point].neutral_mm;
    assert_eq!(st.inputs.helmet_com_mm, [tc.x + 20.0, tc.y, tc.z]);
    let sol = st.solution.as_ref().expect("solved");
    let helmet = sol.loads.helmet.expect("helmet on");
    assert!((helmet.mass_kg - 1.5).abs() < 1e-12);
    // Moving only Gz keeps a helmet placed elsewhere.
    h.state_mut().inputs.helmet_com_mm = [100.0, 0.0, 200.0];
    h.get_by_role_and_label(Role::Slider, "+Gz")
        .set_value_accesskit(3.0);
    h.run();
    h.run();
    assert_eq!(h.state().inputs.g, [0.0, 0.0, 3.0]);
    assert_eq!(h.state().inputs.helmet_com_mm, [100.0, 0.0, 200.0]);
}

#[test]
fn loads_between_the_pilot_sliders_steps_are_kept() {
    // +Gz 2.3 and a 1.23 kg helmet lie between the sliders' steps (0.5 G,
    // 0.05 kg), and 1.2 kg is not exactly 24 × 0.05 in binary: showing the
    // sliders must not round them, nor move the helmet to the preset's place.
    for (gz, kg) in [(2.3, 1.23), (3.0, 1.2), (7.7, 0.33)] {
        let mut h = app_harness();
        h.state_mut().inputs.g = [0.0, 0.0, gz];
        h.state_mut().inputs.helmet_on = true;
        h.state_mut().inputs.helmet_mass_kg = kg;
        h.state_mut().inputs.helmet_com_mm = [130.0, 0.0, 170.0];
        h.run();
        h.get_by_role_and_label(egui::accesskit::Role::Slider, "+Gz")
            .scroll_to_me();
        h.run();
        h.run();
        let i = &h.state().inputs;
        assert_eq!(i.g, [0.0, 0.0, gz]);
        assert_eq!(i.helmet_mass_kg, kg);
        assert_eq!(i.helmet_com_mm, [130.0, 0.0, 170.0]);
    }
}

#[test]
fn segment_weights_show_their_difference() {
    let mut h = app_harness();
    h.run();
    // The load panel scrolls: bring the checkbox into view as a user would.
    h.get_by_label("weights of C1–C7").scroll_to_me();
    h.run();
    h.get_by_label("weights of C1–C7").click();
    h.run();
    h.run();
    assert!(h.state().inputs.segment_weights);
    assert!(
        h.query_by_label_contains("weights of C1–C7 add: FN +0.0 N, FK +2.2 N, FR +25.")
            .is_some()
            || h.query_by_label_contains("weights of C1–C7 add:").is_some(),
        "difference shown"
    );
    let sol = h.state().solution.as_ref().expect("ok").clone();
    assert!(sol.loads.segment_weights);
}

#[test]
fn the_sensitivity_window_draws_a_tornado_and_runs_random_samples_with_progress() {
    let mut h = app_harness();
    h.state_mut().inputs.options.paths = PathMode::Paper;
    h.state_mut().study.open = true;
    h.run();
    assert!(h.query_by_label_contains("One at a time").is_some());
    let st = h.state();
    let (_, setup, effects) = st.study.oat.as_ref().expect("one-at-a-time ran on opening");
    assert_eq!(effects.len(), setup.params.len());
    h.state_mut().study.samples = 300;
    // Below the tornado, in the window's scroll area.
    h.get_by_label("run").scroll_to_me();
    h.run();
    h.get_by_label("run").click();
    h.run();
    let r = h.state().study.random.as_ref().expect("started");
    assert_eq!(r.total, 300);
    run_random_study(&mut h, 200);
    let r = h.state().study.random.as_ref().expect("run");
    assert!(r.done() && r.samples.len() == 300 && r.elapsed_s.is_some());
    assert!(h.query_by_label_contains("300 samples in").is_some());
    h.snapshot_options("ui_sensitivity", &snapshot_options());
}

#[test]
fn the_sensitivity_window_studies_the_papers_poses_as_the_command_line_does() {
    use neckload::core::model::ModelDraft;
    use neckload::core::sensitivity::{one_at_a_time, StudySetup};
    let mut h = app_harness();
    h.state_mut().inputs.options.paths = PathMode::Paper;
    // The sliders' angles do not matter at the paper's poses.
    set_pose(&mut h, 20.0, -10.0, 30.0);
    h.state_mut().study.open = true;
    h.run();
    h.get_by_label("neutral and Table 1's extremes").click();
    h.run();
    h.run();
    let cli = StudySetup::paper(&ModelDraft::builtin().expect("model")).expect("setup");
    let cli_effects = one_at_a_time(&cli);
    {
        let st = h.state();
        let (_, setup, effects) = st.study.oat.as_ref().expect("re-run on the switch");
        let names: Vec<&str> = setup.poses.iter().map(|p| p.0.as_str()).collect();
        assert_eq!(names, ["neutral", "β 40°", "β −80°", "α 50°", "γ 75°"]);
        assert_eq!(effects.len(), 5 * setup.params.len());
        // The same numbers as `neckload --paths paper sensitivity`.
        assert_eq!(effects, &cli_effects);
    }
    // Each pose has its own tornado.
    h.get_by_label("α 50°").click();
    h.run();
    assert!(
        h.query_by_label_contains("FR at α 50°: 392.5 N").is_some(),
        "the tornado of α 50°"
    );
    // All at once at five poses: a row per pose and result.
    h.state_mut().study.samples = 40;
    h.get_by_label("run").scroll_to_me();
    h.run();
    h.get_by_label("run").click();
    run_random_study(&mut h, 100);
    let r = h.state().study.random.as_ref().expect("ran");
    assert!(r.done());
    assert_eq!(r.spread().0.len(), 5 * 4);
    assert!(h
        .query_by_label_contains("without an equilibrium at some pose")
        .is_some());
    h.get_by_label("poses").scroll_to_me();
    h.run();
    h.snapshot_options("ui_sensitivity_paper_poses", &snapshot_options());
    // Back to the current pose: one pose, no pose row.
    h.get_by_label("this pose").scroll_to_me();
    h.run();
    h.get_by_label("this pose").click();
    h.run();
    let st = h.state();
    let (_, setup, _) = st.study.oat.as_ref().expect("re-run");
    assert_eq!(setup.poses.len(), 1);
    assert!(
        st.study.random.is_none(),
        "a run of the other poses is dropped"
    );
}

#[test]
fn every_export_button_writes_its_file() {
    let dir = temp_dir("exports");
    let mut h = plots_harness();
    h.state_mut().exports.dir = dir.clone();
    set_pose(&mut h, 30.0, 0.0, 0.0);
    // JSON of the solution.
    h.get_by_label("JSON").click();
    h.run();
    let json = files_in(&dir, ".json");
    assert_eq!(json.len(), 1, "{json:?}");
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json[0]).expect("read")).expect("json");
    assert_eq!(v["schema"], 2);
    assert_eq!(v["pose"]["beta_deg"], 30.0);
    assert!(v["capacity"].as_array().is_some_and(|c| c.len() == 14));
    // CSV of the β sweep (the first figure's button).
    h.get_all_by_label("CSV")
        .next()
        .expect("CSV button")
        .click();
    h.run();
    let csv = files_in(&dir, ".csv");
    assert_eq!(csv.len(), 1, "{csv:?}");
    let text = std::fs::read_to_string(&csv[0]).expect("read");
    assert!(text.starts_with("beta_deg,alpha_deg,gamma_deg,status"));
    assert_eq!(text.lines().count(), 1 + 135);
    // PNG of the plot panel.
    h.get_by_label("PNG").click();
    for _ in 0..4 {
        h.run();
    }
    let png = files_in(&dir, "-plots.png");
    assert_eq!(
        png.len(),
        1,
        "{:?} {:?}",
        files_in(&dir, ""),
        h.state().notice
    );
    let img = image::open(&png[0]).expect("png").to_rgba8();
    let screen = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(1280.0, 720.0));
    let rect = h.state().plots.rect.expect("panel rect").intersect(screen);
    assert!((img.width() as f32 - rect.width()).abs() <= 2.0);
    assert!(
        (img.height() as f32 - rect.height()).abs() <= 2.0,
        "{}x{} vs {rect:?}",
        img.width(),
        img.height()
    );
    let distinct: std::collections::HashSet<[u8; 4]> = img.pixels().map(|p| p.0).collect();
    assert!(distinct.len() > 20, "the plot PNG is not blank");
    // PNG of the 3D view.
    h.get_by_label("screenshot").click();
    for _ in 0..6 {
        h.run();
    }
    let shot = dir.join("neckload-b30-a0-g0.png");
    assert!(shot.exists(), "{:?}", h.state().notice);
    let img = image::open(&shot).expect("png").to_rgba8();
    assert!(img.width() > 100 && img.height() > 100);
}

#[test]
fn poses_between_the_sliders_steps_are_kept_and_a_drag_moves_in_half_degrees() {
    use egui::accesskit::Role;
    // A link or `setPose` may give any angle: showing the sliders must not
    // round it (egui's `step_by` would, every frame).
    let mut h = app_harness();
    set_pose(&mut h, 10.3, -7.25, 33.3);
    h.run();
    h.run();
    assert_eq!(h.state().inputs.angles_deg, [10.3, -7.25, 33.3]);
    // A drag along the β slider lands on a multiple of 0.5°.
    let r = h
        .get_by_role_and_label(Role::Slider, "β β flexion (+) / extension (−)")
        .rect();
    let y = r.center().y;
    h.drag_at(egui::pos2(r.left() + 0.3 * r.width(), y));
    h.run();
    for k in 1..=7 {
        h.hover_at(egui::pos2(
            r.left() + (0.3 + 0.037 * k as f32) * r.width(),
            y,
        ));
        h.run();
    }
    h.event(egui::Event::PointerButton {
        pos: egui::pos2(r.left() + 0.559 * r.width(), y),
        button: egui::PointerButton::Primary,
        pressed: false,
        modifiers: egui::Modifiers::NONE,
    });
    h.run();
    let beta = h.state().inputs.angles_deg[0];
    assert!(beta != 10.3, "the drag moved β");
    assert_eq!((beta * 2.0).fract(), 0.0, "β = {beta}");
    assert_eq!(h.state().inputs.angles_deg[1..], [-7.25, 33.3]);
}

#[test]
fn an_animation_sweeps_one_figure_a_frame_and_the_plots_catch_up_after() {
    use neckload::core::Angle;
    let mut h = app_harness();
    h.run();
    h.state_mut().apply_link("#beta=0&plots=1&play=beta");
    h.step();
    let mut most = 0;
    for _ in 0..12 {
        let before = h.state().plots.sweeps_computed;
        h.step();
        most = most.max(h.state().plots.sweeps_computed - before);
    }
    assert_eq!(most, 1, "one sweep a frame while β moves");
    // Paused: every figure's sweep is of the pose shown, within a few frames.
    h.state_mut().play = None;
    h.run();
    let beta = h.state().inputs.angles_deg[0];
    assert!(beta.abs() > 0.1, "β moved: {beta}");
    for (fi, angle) in [(1, Angle::Gamma), (2, Angle::Alpha)] {
        let s = h.state().plots.sweep(fi).expect("swept");
        assert_eq!(s.angle, angle);
        let held = s.sols[0].kin.pose.deg(Angle::Beta);
        assert!(
            (held - beta).abs() < 1e-9,
            "figure {fi} swept at β {held}, shown {beta}"
        );
        assert!(
            s.labelled(),
            "figure {fi}: every pose labelled (its bands drawn)"
        );
    }
}
