//! The full UI, rendered off-screen through wgpu: snapshots at three poses,
//! the 3D view is not blank and follows β, bad input is shown, idle frames do
//! not re-solve.

#[path = "common/ui.rs"]
mod ui_common;

use ui_common::{app_harness, set_pose, snapshot_options};

#[test]
fn snapshot_neutral() {
    let mut h = app_harness();
    h.run();
    h.snapshot_options("ui_neutral", &snapshot_options());
}

#[test]
fn snapshot_reading_a_phone() {
    let mut h = app_harness();
    set_pose(&mut h, 40.0, 0.0, 0.0);
    h.snapshot_options("ui_beta40", &snapshot_options());
}

#[test]
fn snapshot_shoulder_check_with_lateral_flexion() {
    let mut h = app_harness();
    set_pose(&mut h, 10.0, 20.0, 60.0);
    h.snapshot_options("ui_combined", &snapshot_options());
}

#[test]
fn idle_frames_neither_solve_nor_render() {
    let mut h = app_harness();
    h.run();
    let (solves, renders) = (h.state().solve_count, h.state().renders());
    for _ in 0..5 {
        h.step();
    }
    assert_eq!(
        h.state().solve_count,
        solves,
        "no re-solve without a change"
    );
    assert_eq!(
        h.state().renders(),
        renders,
        "no re-render without a change"
    );
    set_pose(&mut h, 20.0, 0.0, 0.0);
    assert_eq!(
        h.state().solve_count,
        solves + 1,
        "one solve for one change"
    );
    assert!(h.state().renders() > renders);
}

#[test]
fn an_infeasible_pose_shows_a_warning_and_no_numbers() {
    use egui_kittest::kittest::Queryable;
    let mut h = app_harness();
    h.state_mut().inputs.g = [0.0, 0.0, -1.0];
    set_pose(&mut h, 0.0, 0.0, 98.0);
    assert!(
        h.query_by_label_contains("no tension-only equilibrium")
            .is_some(),
        "warning shown"
    );
    assert!(h.query_by_label_contains("not solved").is_some());
    h.snapshot_options("ui_infeasible", &snapshot_options());
}

#[test]
fn bad_pose_values_are_clamped_or_ignored_with_a_notice() {
    use egui_kittest::kittest::Queryable;
    let mut h = app_harness();
    set_pose(&mut h, f64::NAN, 80.0, 0.0);
    let st = h.state();
    assert_eq!(st.inputs.angles_deg, [0.0, 55.0, 0.0]);
    assert!(
        st.notice.as_deref().is_some_and(|n| n.contains("outside")),
        "{:?}",
        st.notice
    );
    assert!(h.query_by_label_contains("Note:").is_some());
}

/// The middle of the left trapezius's line, projected into the 3D view in
/// the neutral pose and the oblique view (the view's rectangle as laid out
/// at 1280×720, see ui_neutral.png).
fn ftrl_on_screen() -> egui::Pos2 {
    let m = neckload::core::Model::builtin().expect("model");
    let k = neckload::core::Kinematics::new(&m, neckload::core::Pose::NEUTRAL).expect("pose");
    let tr = &m.muscles[m.muscle_id("FTRL").expect("FTRL")];
    let mid = ((k.points_mm[tr.points[0]] + k.points_mm[tr.points[1]]) * 0.5).as_vec3();
    let rect = egui::Rect::from_min_max(egui::pos2(308.0, 34.0), egui::pos2(912.0, 692.0));
    let clip = neckload::scene::Camera::preset(neckload::scene::View::Oblique)
        .clip_from_world(rect.width() / rect.height())
        .project_point3(mid);
    egui::pos2(
        rect.left() + (clip.x + 1.0) * 0.5 * rect.width(),
        rect.top() + (1.0 - clip.y) * 0.5 * rect.height(),
    )
}

#[test]
fn hovering_names_the_bone_or_muscle_under_the_mouse() {
    use egui_kittest::kittest::Queryable;
    let mut h = app_harness();
    h.run();
    // The cranium in the default oblique view (see ui_neutral.png).
    h.hover_at(egui::pos2(640.0, 160.0));
    h.run();
    h.run();
    assert!(
        h.query_all_by_label_contains("skull C0").count() >= 1,
        "hovering the cranium names it"
    );
    // The left trapezius.
    let at = ftrl_on_screen();
    h.hover_at(at);
    h.run();
    h.run();
    assert!(
        h.query_all_by_label_contains("FTRL — m. trapezius left")
            .count()
            >= 1,
        "hovering a muscle names it with its force"
    );
    assert!(h.query_all_by_label_contains(" N").count() >= 1);
}

#[test]
fn a_tap_names_the_muscle_after_the_finger_lifts() {
    use egui_kittest::kittest::Queryable;
    let mut h = app_harness();
    h.run();
    let at = ftrl_on_screen();
    // A tap as a touch screen gives it: press and release in place, then
    // the pointer is gone (no hover).
    let tap = |h: &mut egui_kittest::Harness<'static, neckload::app::NeckloadApp>, pos| {
        h.event(egui::Event::PointerMoved(pos));
        for pressed in [true, false] {
            h.event(egui::Event::PointerButton {
                pos,
                button: egui::PointerButton::Primary,
                pressed,
                modifiers: Default::default(),
            });
            h.run();
        }
        h.event(egui::Event::PointerGone);
        h.run();
        h.run();
    };
    tap(&mut h, at);
    assert!(
        h.query_all_by_label_contains("FTRL — m. trapezius left")
            .count()
            >= 1,
        "a tap names the muscle, and the name stays after the finger lifts"
    );
    // A tap on the background clears it.
    tap(&mut h, egui::pos2(330.0, 60.0));
    assert_eq!(
        h.query_all_by_label_contains("FTRL — m. trapezius left")
            .count(),
        0
    );
}

#[test]
fn tab_reaches_every_kind_of_control_and_arrows_move_a_focused_slider() {
    use egui_kittest::kittest::{By, Queryable};
    let mut h = app_harness();
    h.run();
    let focused = |h: &egui_kittest::Harness<'static, neckload::app::NeckloadApp>| {
        h.query(By::new().predicate(|n| n.is_focused()))
            .map(|n| format!("{n:?}"))
            .unwrap_or_default()
    };
    let mut seen: Vec<String> = Vec::new();
    let mut beta_focused = false;
    for _ in 0..120 {
        h.key_press(egui::Key::Tab);
        h.run();
        let f = focused(&h);
        if f.contains("β flexion") {
            beta_focused = true;
            break;
        }
        seen.push(f);
    }
    let all = seen.join("\n");
    for want in [
        "Lessons",
        "New here? Start the first lesson",
        "view",
        "plots",
        "screenshot",
    ] {
        assert!(
            all.contains(&format!("label: \"{want}\"")),
            "Tab never reached {want}:\n{all}"
        );
    }
    assert!(beta_focused, "Tab never reached the β slider:\n{all}");
    let before = h.state().inputs.angles_deg[0];
    for _ in 0..3 {
        h.key_press(egui::Key::ArrowRight);
        h.run();
    }
    let after = h.state().inputs.angles_deg[0];
    assert!(
        after > before,
        "→ on the focused β slider: {before} → {after}"
    );
    // Further on, the forces panel's compare button.
    let mut rest = Vec::new();
    for _ in 0..60 {
        h.key_press(egui::Key::Tab);
        h.run();
        rest.push(focused(&h));
    }
    assert!(
        rest.iter().any(|f| f.contains("Pin as A (compare)")),
        "Tab never reached the compare button"
    );
}

#[test]
fn the_paths_switch_re_solves_bars_and_picture_at_once() {
    use egui_kittest::kittest::Queryable;
    let mut h = app_harness();
    set_pose(&mut h, 0.0, 0.0, 50.0);
    let wrapped_fk = h
        .state()
        .solution
        .as_ref()
        .ok()
        .and_then(|s| s.reaction_n(&h.state().model, "FK"))
        .map(|v| v.length());
    assert!(h
        .state()
        .solution
        .as_ref()
        .is_ok_and(|s| s.paths.iter().any(|p| p.is_wrapped())));
    let (solves, renders) = (h.state().solve_count, h.state().renders());
    h.get_by_label("paper").click();
    h.run();
    h.run();
    let st = h.state();
    assert_eq!(
        st.inputs.options.paths,
        neckload::core::wrap::PathMode::Paper
    );
    assert!(st.solve_count > solves && st.renders() > renders);
    let s = st.solution.as_ref().expect("solved");
    assert!(s.paths.iter().all(|p| !p.is_wrapped()));
    let paper_fk = s.reaction_n(&st.model, "FK").map(|v| v.length());
    assert!(wrapped_fk.is_some_and(|w| paper_fk.is_some_and(|p| (w - p).abs() > 10.0)));
    // Table 1, γ = 50°: 147.4 N with straight lines (docs/model.md).
    assert!(
        paper_fk.is_some_and(|v| (v - 147.4).abs() < 0.05),
        "{paper_fk:?}"
    );
}

#[test]
fn bars_show_capacity_and_warn_above_100_percent() {
    use egui_kittest::kittest::Queryable;
    let mut h = app_harness();
    set_pose(&mut h, 0.0, 0.0, 0.0);
    assert!(h
        .query_by_label_contains("more than the muscles can give")
        .is_none());
    // A pilot at +5 Gz with the head flexed 40°: the dorsal C2–thorax
    // muscles need 118 % of their capacity (docs/model.md §Muscle capacity).
    h.state_mut().inputs.g = [0.0, 0.0, 5.0];
    set_pose(&mut h, 40.0, 0.0, 0.0);
    h.run();
    assert!(
        h.query_by_label_contains("more than the muscles can give: FSC2L")
            .is_some(),
        "over-capacity warning shown"
    );
    let st = h.state();
    let i = st.model.muscle_id("FSC2L").expect("FSC2L");
    let used = st.capacity[i]
        .expect("capacity")
        .used(st.solution.as_ref().expect("ok").muscle_n[i]);
    assert!(used > 1.0, "{used}");
    // The other maximum stress re-solves the capacities at once.
    let before = st.capacity[i].expect("cap").capacity_n;
    h.get_by_label("46 N/cm²").click();
    h.run();
    h.run();
    let after = h.state().capacity[i].expect("cap").capacity_n;
    assert!((after / before - 0.92).abs() < 1e-12);
}

/// On a software rasteriser (the CI's llvmpipe is one) the app by itself
/// draws the 3D view lighter, says so in the status bar, and still shows
/// the neck.
#[test]
fn a_software_rasteriser_gets_the_lighter_3d_view_and_a_note() {
    use egui_kittest::kittest::Queryable;
    use neckload::render::Quality;
    let mut h = egui_kittest::Harness::builder()
        .with_size(egui::vec2(ui_common::UI_SIZE[0], ui_common::UI_SIZE[1]))
        .wgpu()
        .build_eframe(|cc| neckload::app::NeckloadApp::new(cc).expect("the built-in model loads"));
    h.run();
    let rs_quality = h.state().quality();
    // llvmpipe (CI) is a software adapter; on a GPU the test machine would
    // get full quality, and the note is absent.
    if rs_quality == Quality::Software {
        assert!(h.query_by_label_contains("software renderer").is_some());
    } else {
        assert!(h.query_by_label_contains("software renderer").is_none());
    }
    assert!(h.state().renders() > 0, "the 3D view was rendered");
    // Forced full quality (as the snapshots are): no note.
    let mut full = app_harness();
    full.run();
    assert_eq!(full.state().quality(), Quality::Full);
    assert!(full.query_by_label_contains("software renderer").is_none());
}

/// The software path draws the 3D view through its own blit (not egui's
/// image shader): the window shows the same neck as at full quality, at
/// half the resolution, not a blank or a wrongly coloured view.
#[test]
fn the_software_blit_shows_the_same_view_as_full_quality() {
    use neckload::render::Quality;
    let shot = |quality| {
        let mut h = egui_kittest::Harness::builder()
            .with_size(egui::vec2(ui_common::UI_SIZE[0], ui_common::UI_SIZE[1]))
            .wgpu()
            .build_eframe(move |cc| {
                neckload::app::NeckloadApp::new_at_quality(cc, Some(quality))
                    .expect("the built-in model loads")
            });
        h.run();
        h.render().expect("the UI renders")
    };
    let (full, soft) = (shot(Quality::Full), shot(Quality::Software));
    assert_eq!(full.dimensions(), soft.dimensions());
    // The middle of the window is the 3D view: count the pixels that are
    // not its background, and how far the two pictures are apart there.
    let (w, h) = full.dimensions();
    // The view's background (render::BACKGROUND as egui shows it).
    let background = |p: &[u8; 3]| p.iter().zip([8u8, 9, 12]).all(|(&c, b)| c.abs_diff(b) <= 3);
    let on_screen = |p: &image::Rgba<u8>| [p.0[0], p.0[1], p.0[2]];
    let (mut drawn_full, mut drawn_soft, mut diff, mut n) = (0u32, 0u32, 0u64, 0u64);
    for y in h / 5..h * 4 / 5 {
        for x in w * 2 / 5..w * 3 / 5 {
            let (a, b) = (
                on_screen(full.get_pixel(x, y)),
                on_screen(soft.get_pixel(x, y)),
            );
            drawn_full += u32::from(!background(&a));
            drawn_soft += u32::from(!background(&b));
            diff += (0..3).map(|c| u64::from(a[c].abs_diff(b[c]))).sum::<u64>();
            n += 3;
        }
    }
    let mean = diff as f64 / n as f64;
    assert!(
        drawn_full > 10_000,
        "the full view shows the neck ({drawn_full} pixels)"
    );
    let ratio = f64::from(drawn_soft) / f64::from(drawn_full);
    assert!(
        (0.9..1.1).contains(&ratio),
        "the software view covers as much ({drawn_soft} against {drawn_full})"
    );
    assert!(
        mean < 6.0,
        "the two views agree: mean difference {mean:.2} of 255"
    );
}

/// Every character the program can show (string literals in `src/`, the
/// model file's labels and sources) is in the UI's fonts, so no text shows
/// a missing glyph now that only Ubuntu-Light and egui's icons are embedded.
#[test]
fn the_ui_fonts_have_every_character_the_program_shows() {
    #[path = "common/source.rs"]
    mod source;
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut shown = std::collections::BTreeSet::new();
    let mut take = |line: &str| {
        // The text between quotes of a line that is not a comment.
        if line.trim_start().starts_with("//") {
            return;
        }
        for (k, part) in line.split('"').enumerate() {
            if k % 2 == 1 {
                shown.extend(part.chars().filter(|c| !c.is_ascii()));
            }
        }
    };
    for f in source::rust_files(&root.join("src")) {
        std::fs::read_to_string(f)
            .expect("source")
            .lines()
            .for_each(&mut take);
    }
    std::fs::read_to_string(root.join("assets/models/snijders1991.toml"))
        .expect("model file")
        .lines()
        .for_each(&mut take);
    for (_, text) in neckload::app::lesson::BUILTIN {
        text.lines().for_each(&mut take);
    }
    let ctx = egui::Context::default();
    ctx.set_fonts(neckload::app::fonts());
    let mut out = ctx.run_ui(egui::RawInput::default(), |_| {});
    out.textures_delta.clear();
    let missing: String = shown
        .iter()
        .filter(|c| !ctx.fonts_mut(|f| f.has_glyph(&egui::FontId::proportional(12.0), **c)))
        .collect();
    assert!(shown.len() > 20, "found {} characters", shown.len());
    assert!(missing.is_empty(), "no glyph for: {missing}");
}
