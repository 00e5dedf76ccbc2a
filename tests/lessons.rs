//! The guided lessons: every shipped lesson walked through all its steps
//! (each step's state solved, each question answerable, each `{…}`
//! rendered, each comparison's explanation agreeing with the model), bad
//! lesson files named at their `FILE:LINE:COL`, the link and the JS API's
//! calls, and snapshots of a question and its reveal.

#[path = "common/ui.rs"]
mod ui_common;

use egui_kittest::kittest::{NodeT, Queryable};
use neckload::app::lesson::{
    builtin_lessons, parse_lesson, render_text, Answer, LessonRun, Question,
};
use neckload::app::Inputs;
use neckload::core::Model;
use ui_common::{app_harness, at_lesson_step, snapshot_options, Dropped};

fn model() -> Model {
    Model::builtin().expect("the built-in model")
}

#[test]
fn six_lessons_ship_each_with_four_to_eight_steps() {
    let m = model();
    let lessons = builtin_lessons(&m).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(lessons.len(), 6);
    for l in &lessons {
        assert!(
            (4..=8).contains(&l.steps.len()),
            "{}: {} steps",
            l.id,
            l.steps.len()
        );
        assert!(
            l.steps.iter().filter(|s| s.question.is_some()).count() >= 2,
            "{} asks",
            l.id
        );
    }
}

#[test]
fn every_lesson_walks_through_with_live_numbers_and_answerable_questions() {
    let m = model();
    let every: Vec<_> = builtin_lessons(&m)
        .unwrap_or_else(|e| panic!("{e}"))
        .into_iter()
        .flat_map(|l| l.translations)
        .collect();
    assert_eq!(every.len(), 12, "six lessons in English and Dutch");
    for lesson in every {
        let lang = lesson.lang.clone();
        let id = format!("{} ({lang})", lesson.id);
        let mut run = LessonRun::new(lesson, Inputs::defaults(&m));
        for k in 0..run.lesson.steps.len() {
            run.enter(&m, k, [0.0; 3], 0.0);
            let sol = run
                .target
                .as_ref()
                .unwrap_or_else(|| panic!("{id} step {}: no solution", k + 1));
            assert!(
                sol.is_ok(),
                "{id} step {}: the state has no equilibrium",
                k + 1
            );
            let step = run.current().clone();
            for t in std::iter::once(&step.text).chain(step.explain.as_ref()) {
                let r = render_text(t, &m, (Some(sol), run.prev.as_ref()), &lang);
                assert!(
                    !r.contains('{') && !r.contains("not solved"),
                    "{id} step {}: {r}",
                    k + 1
                );
            }
            let Some(q) = &step.question else { continue };
            let want = run
                .model_answer(&m)
                .unwrap_or_else(|| panic!("{id} step {}: the model cannot answer", k + 1));
            if let (Question::Compare { .. }, Answer::Trend(t)) = (q, want) {
                // The explanation opens with the model's own answer.
                let e = step.explain.as_deref().unwrap_or_default().to_lowercase();
                assert!(
                    e.starts_with(t.label_in(&lang)),
                    "{id} step {}: the model says {:?}, the text {e:?}",
                    k + 1,
                    t.label_in(&lang)
                );
            }
            // The model's own answer counts as right.
            run.answer(want);
            assert_eq!(run.correct(&m), Some(true), "{id} step {}", k + 1);
        }
        let (right, asked) = run.score(&m);
        assert_eq!(right, asked, "{id}: the model's answers all count as right");
    }
}

#[test]
fn a_broken_lesson_names_its_line_and_column() {
    let m = model();
    let good = neckload::app::lesson::BUILTIN[1].1;
    let cases = [
        (
            good.replacen("\"FSC2L\"", "\"FSC9L\"", 1),
            "lesson.toml:",
            "\"FSC9L\" is not a force of the model",
        ),
        (
            good.replacen("pose = [40, 0, 0]", "pose = [140, 0, 0]", 1),
            "lesson.toml:",
            "β = 140° is outside",
        ),
        (
            good.replacen("kind = \"compare\"", "kind = \"guess\"", 1),
            "lesson.toml:",
            "is not choice, compare or number",
        ),
        (
            good.replacen("title.en =", "title.en = = ", 1),
            "lesson.toml:4:",
            "",
        ),
        (
            good.replacen("\ntext.nl = \"Nu buigt", "\ntext.de = \"Nu buigt", 1),
            "lesson.toml:",
            "this text has no \"nl\", which the lesson's title has",
        ),
        (
            good.replacen("title.nl =", "title.Dutch =", 1),
            "lesson.toml:",
            "\"Dutch\" is not a language code",
        ),
        (
            good.replacen("FR = {FR},", "FR = {FX},", 1),
            "lesson.toml:",
            "\"FX\" is not a force",
        ),
        (
            good.replacen("view = \"lateral\"", "view = \"sideways\"", 1),
            "lesson.toml:",
            "not a view",
        ),
    ];
    for (text, place, message) in cases {
        let e = parse_lesson(&text, "lesson.toml", &m)
            .expect_err("refused")
            .to_string();
        assert!(e.starts_with(place) && e.contains(message), "{e}");
        // FILE:LINE:COL: a line and a column.
        let parts: Vec<&str> = e.splitn(4, ':').collect();
        assert!(
            parts[1].parse::<usize>().is_ok() && parts[2].parse::<usize>().is_ok(),
            "{e}"
        );
    }
}

#[test]
fn a_link_opens_a_lesson_at_its_step_and_the_answer_reveals() {
    let mut h = app_harness();
    h.run();
    h.state_mut().plots.open = true;
    h.state_mut().apply_link("#lesson=phone&step=3");
    // The body is moving to the step's pose: frames keep coming.
    h.run_steps(3);
    let app = h.state_mut();
    assert_eq!(
        app.lesson.as_ref().map(|l| (l.lesson.id.as_str(), l.step)),
        Some(("phone", 2))
    );
    assert_eq!(app.link(), "#lesson=phone&step=3");
    let state: serde_json::Value = serde_json::from_str(&app.lesson_state_json()).expect("JSON");
    assert_eq!(state["question"], "number");
    assert!(!app.answer_lesson("many"), "not a number");
    assert!(app.answer_lesson("6"));
    let state: serde_json::Value = serde_json::from_str(&app.lesson_state_json()).expect("JSON");
    assert_eq!(state["revealed"], true);
    assert!(
        state["model_answer"].as_f64().is_some_and(|v| v > 3.0),
        "{state}"
    );
    // The step's pose, reached after the animation.
    std::thread::sleep(std::time::Duration::from_millis(700));
    h.run();
    assert_eq!(h.state().inputs.angles_deg, [40.0, 0.0, 0.0]);
    // The view and the plots as the steps up to this one set them.
    assert!(
        !h.state().plots.open,
        "step 1 closes the plots, step 3 leaves them"
    );
    // An unknown lesson: a notice naming the lessons.
    h.state_mut().apply_link("#lesson=nope");
    let n = h.state().notice.clone().unwrap_or_default();
    assert!(n.contains("neutral") && n.contains("pilot"), "{n}");
    // A plain link leaves the lesson.
    h.state_mut().apply_link("#beta=5");
    assert!(h.state().lesson.is_none());
}

#[test]
fn snapshot_a_lesson_question_and_its_reveal() {
    let mut h = at_lesson_step("phone", 2);
    h.snapshot_options("ui_lesson_question", &snapshot_options());
    assert!(h.state_mut().answer_lesson("higher"));
    h.run();
    h.run();
    h.snapshot_options("ui_lesson_reveal", &snapshot_options());
}

#[test]
fn the_first_lesson_is_one_click_from_the_first_screen() {
    use egui_kittest::kittest::Queryable;
    let mut h = app_harness();
    h.run();
    h.get_by_label("New here? Start the first lesson").click();
    h.run_steps(2);
    assert_eq!(
        h.state().lesson.as_ref().map(|l| l.lesson.id.as_str()),
        Some("neutral")
    );
}

#[test]
fn the_lessons_menu_starts_the_first_lesson() {
    use egui_kittest::kittest::Queryable;
    let mut h = app_harness();
    h.run();
    h.get_by_label("Lessons").click();
    h.run();
    h.get_by_label("Why the neck carries three head-weights")
        .click();
    h.run();
    assert_eq!(
        h.state().lesson.as_ref().map(|l| l.lesson.id.as_str()),
        Some("neutral")
    );
    assert!(h.query_by_label_contains("step 1 of").is_some());
    // → and ← change the step.
    h.key_press(egui::Key::ArrowRight);
    h.run_steps(2);
    assert_eq!(h.state().lesson.as_ref().map(|l| l.step), Some(1));
    h.key_press(egui::Key::ArrowLeft);
    h.run_steps(2);
    assert_eq!(h.state().lesson.as_ref().map(|l| l.step), Some(0));
}

#[test]
fn an_animation_sweeps_an_angle_back_and_forth_within_its_range() {
    use neckload::app::play::Played;
    use neckload::core::Angle;
    let mut h = app_harness();
    h.run();
    h.state_mut().start_play(Played::Angle(Angle::Beta));
    if let Some(p) = h.state_mut().play.as_mut() {
        p.speed = 90.0;
    }
    let solves = h.state().solve_count;
    let r = h.state().model.range(Angle::Beta);
    let mut seen = Vec::new();
    for _ in 0..240 {
        h.step();
        seen.push(h.state().inputs.angles_deg[0]);
    }
    let (lo, hi) = seen
        .iter()
        .fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(*v), b.max(*v)));
    assert!(
        lo >= r.min_deg - 1e-9 && hi <= r.max_deg + 1e-9,
        "{lo} … {hi}"
    );
    let turned = seen.windows(3).any(|w| (w[1] - w[0]) * (w[2] - w[1]) < 0.0);
    assert!(
        turned && hi - lo > 40.0,
        "it moves and turns at an end: {lo} … {hi}"
    );
    assert!(
        h.state().solve_count > solves + 100,
        "every frame re-solves"
    );
    // Paused, it stays.
    if let Some(p) = h.state_mut().play.as_mut() {
        p.paused = true;
    }
    let at = h.state().inputs.angles_deg[0];
    h.step();
    h.step();
    assert_eq!(h.state().inputs.angles_deg[0], at);
    // And steps one degree at a time, by its buttons.
    use egui_kittest::kittest::Queryable;
    h.get_by_label("step +").click();
    h.step();
    h.step();
    let want = (at + 1.0).min(r.max_deg);
    assert!((h.state().inputs.angles_deg[0] - want).abs() < 1e-9);
    h.get_by_label("step −").click();
    h.step();
    h.step();
    assert!((h.state().inputs.angles_deg[0] - (want - 1.0)).abs() < 1e-9);
}

#[test]
fn a_link_sets_the_zoom_and_starts_an_animation() {
    let mut h = app_harness();
    h.run();
    h.state_mut().apply_link("#beta=10&zoom=1.5&play=gamma");
    h.step();
    h.step();
    let app = h.state();
    assert_eq!(app.play.map(|p| p.what.name()), Some("gamma"));
    assert!((app.zoom - 1.5).abs() < 1e-6, "zoom {}", app.zoom);
    let link = app.link();
    assert!(
        link.contains("zoom=1.5") && link.contains("play=gamma"),
        "{link}"
    );
    h.state_mut().apply_link("#zoom=9&play=nod");
    let n = h.state().notice.clone().unwrap_or_default();
    assert!(n.contains("zoom=9") && n.contains("play=nod"), "{n}");
}

#[test]
fn a_dropped_lesson_file_starts_or_says_where_it_is_wrong() {
    let mut h = app_harness();
    h.run();
    let good = neckload::app::lesson::BUILTIN[0]
        .1
        .replace("id = \"neutral\"", "id = \"mine\"");
    let bad = good.replacen("\"FTRL\"", "\"FTRX\"", 1);
    h.input_mut()
        .dropped_files
        .push(std::sync::Arc::new(Dropped(
            "my-lesson.toml".into(),
            bad.into_bytes(),
        )));
    h.step();
    let n = h.state().notice.clone().unwrap_or_default();
    assert!(
        n.contains("my-lesson.toml:") && n.contains("\"FTRX\""),
        "{n}"
    );
    assert!(h.state().lesson.is_none(), "nothing started, nothing lost");
    h.input_mut()
        .dropped_files
        .push(std::sync::Arc::new(Dropped(
            "my-lesson.toml".into(),
            good.into_bytes(),
        )));
    h.step();
    assert_eq!(
        h.state().lesson.as_ref().map(|l| l.lesson.id.as_str()),
        Some("mine")
    );
}

/// The app on a phone's screen (390×844 points).
fn phone_harness() -> egui_kittest::Harness<'static, neckload::app::NeckloadApp> {
    ui_common::app_harness_sized([390.0, 844.0])
}

#[test]
fn a_phone_shows_the_body_and_the_lesson_in_tabs() {
    use egui_kittest::kittest::Queryable;
    let mut h = phone_harness();
    h.run();
    // The posture tab first; the forces a tap away.
    assert!(h.query_by_label_contains("Posture").is_some());
    h.get_by_label("forces").click();
    h.run();
    assert!(h
        .query_by_label_contains("every body in equilibrium")
        .is_some());
    h.state_mut().start_lesson("phone", 2).expect("a lesson");
    std::thread::sleep(std::time::Duration::from_millis(700));
    h.run_steps(3);
    h.run();
    assert!(
        h.query_by_label_contains("step 2 of 4").is_some(),
        "the lesson tab shows"
    );
    h.snapshot_options("ui_phone_lesson", &snapshot_options());
}

#[test]
fn two_fingers_pan_and_pinch_the_3d_view() {
    let mut h = app_harness();
    h.run();
    let before = h.state().camera;
    let touch = |id: u64, phase: egui::TouchPhase, x: f32, y: f32| egui::Event::Touch {
        device_id: egui::TouchDeviceId(1),
        id: egui::TouchId(id),
        phase,
        pos: egui::pos2(x, y),
        force: None,
    };
    // As a browser sends them: the first finger is also the pointer.
    h.event(egui::Event::PointerMoved(egui::pos2(560.0, 360.0)));
    h.event(touch(1, egui::TouchPhase::Start, 560.0, 360.0));
    h.event(touch(2, egui::TouchPhase::Start, 660.0, 360.0));
    h.step();
    // Apart (pinch out) and to the right together.
    for k in 1..=6 {
        let d = 10.0 * k as f32;
        h.event(touch(1, egui::TouchPhase::Move, 560.0 + d, 360.0));
        h.event(touch(2, egui::TouchPhase::Move, 660.0 + 3.0 * d, 360.0));
        h.step();
    }
    let after = h.state().camera;
    assert!(
        after.distance_mm < before.distance_mm,
        "pinching out zooms in: {} → {}",
        before.distance_mm,
        after.distance_mm
    );
    assert!(
        (after.target_mm - before.target_mm).length() > 5.0,
        "two fingers pan: {:?} → {:?}",
        before.target_mm,
        after.target_mm
    );
    assert!(
        (after.yaw_rad - before.yaw_rad).abs() < 1e-6,
        "two fingers do not orbit"
    );
}

#[test]
fn a_phone_shows_hyoid_in_tabs_too() {
    use egui_kittest::kittest::Queryable;
    let mut h = phone_harness();
    h.run();
    h.state_mut().set_model("hyoid12").expect("HYOID");
    h.run();
    assert!(h.query_by_label_contains("Posture (HYOID 1.2)").is_some());
    h.get_by_label("forces").click();
    h.run();
    assert!(h.query_by_label_contains("Forces (HYOID 1.2)").is_some());
    h.snapshot_options("ui_phone_hyoid", &snapshot_options());
}

#[test]
fn a_lessons_controls_are_finger_sized() {
    use egui::accesskit::Role;
    use egui_kittest::kittest::Queryable;
    use neckload::app::lesson::LESSON_TARGET_PT;
    // A choice question (radio buttons), and a comparison (three labels to tap).
    for (id, step) in [("neutral", 2), ("phone", 2)] {
        let h = at_lesson_step(id, step);
        let mut seen = 0;
        for role in [
            Role::Button,
            Role::RadioButton,
            Role::CheckBox,
            Role::SpinButton,
        ] {
            for n in h.query_all_by_role(role) {
                let r = n.rect();
                // The lesson panel: left of the 3D view, under the top bar,
                // above the status bar.
                if r.left() < 380.0 && r.top() > 40.0 && r.bottom() < 690.0 {
                    seen += 1;
                    assert!(
                        r.height() >= LESSON_TARGET_PT - 0.5,
                        "{id} step {step}: {:?} {:?} is {:.1} pt tall",
                        role,
                        format!("{n:?}").chars().take(120).collect::<String>(),
                        r.height()
                    );
                }
            }
        }
        assert!(seen >= 5, "{id} step {step}: {seen} controls checked");
    }
}

#[test]
fn copy_link_and_a_lesson_file_opened_from_disk() {
    use egui_kittest::kittest::Queryable;
    let mut h = at_lesson_step("turning", 3);
    h.get_by_label("copy link").click();
    h.run();
    let notice = h.state().notice.clone().unwrap_or_default();
    assert!(
        notice.starts_with("copied #lesson=turning&step=3"),
        "{notice}"
    );
    // In the browser the page's address goes first.
    h.state_mut().page_url = Some("https://example.org/neckload/".into());
    h.get_by_label("copy link").click();
    h.run();
    let notice = h.state().notice.clone().unwrap_or_default();
    assert_eq!(
        notice,
        "copied https://example.org/neckload/#lesson=turning&step=3"
    );
    // A lesson file from disk: a good one starts and has no link; a bad
    // one is named at its line and column and the lesson shown stays.
    let dir = std::env::temp_dir().join(format!("neckload-lesson-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let good = dir.join("mine.toml");
    std::fs::write(&good, neckload::app::lesson::BUILTIN[0].1).expect("write");
    assert!(h.state_mut().open_lesson_file(&good));
    std::thread::sleep(std::time::Duration::from_millis(700));
    h.run_steps(3);
    assert!(h.state().lesson.as_ref().is_some_and(|l| l.from_file));
    // Its "copy link" is disabled: a click copies nothing.
    h.get_by_label("copy link").click();
    h.run();
    assert!(!h
        .state()
        .notice
        .clone()
        .unwrap_or_default()
        .starts_with("copied"));
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "title = \"x\"\ngoal = 3\n").expect("write");
    assert!(!h.state_mut().open_lesson_file(&bad));
    let notice = h.state().notice.clone().unwrap_or_default();
    assert!(notice.contains("bad.toml:2:"), "{notice}");
    assert!(h.state().lesson.as_ref().is_some_and(|l| l.from_file));
    assert!(!h.state_mut().open_lesson_file(&dir.join("missing.toml")));
    assert!(h
        .state()
        .notice
        .clone()
        .unwrap_or_default()
        .starts_with("cannot read"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_tablet_works_in_either_orientation() {
    use egui_kittest::kittest::Queryable;
    // Landscape 1024×768: the side panels beside the 3D view.
    let mut h = ui_common::app_harness_sized([1024.0, 768.0]);
    h.run();
    assert!(h.query_by_label("Forces").is_some() && h.query_by_label("Posture").is_some());
    assert!(!neckload::app::narrow(&h.ctx));
    // Portrait 768×1024: tabs under the 3D view, a lesson one tap away.
    let mut h = ui_common::app_harness_sized([768.0, 1024.0]);
    h.run();
    assert!(neckload::app::narrow(&h.ctx));
    h.get_by_label("forces").click();
    h.run();
    assert!(h.query_by_label("Forces").is_some());
    h.state_mut().start_lesson("turning", 1).expect("a lesson");
    std::thread::sleep(std::time::Duration::from_millis(700));
    h.run_steps(3);
    h.get_by_label("lesson").click();
    h.run_steps(2);
    assert!(h.query_by_label_contains("step 1 of").is_some());
}

#[test]
fn a_lesson_opens_in_dutch_from_its_link_and_switches_language() {
    let mut h = app_harness();
    h.run();
    h.state_mut().apply_link("#lesson=phone&step=3&lang=nl");
    std::thread::sleep(std::time::Duration::from_millis(700));
    for _ in 0..3 {
        h.run();
    }
    let app = h.state();
    let run = app.lesson.as_ref().expect("a lesson");
    assert_eq!((run.lesson.lang.as_str(), run.step), ("nl", 2));
    assert_eq!(app.link(), "#lesson=phone&step=3&lang=nl");
    assert!(h
        .query_by_label_contains("Kijken naar een telefoon")
        .is_some());
    assert!(h
        .query_by_label_contains("Bij 40°, een typische telefoonhouding")
        .is_some());
    // Numbers as Dutch writes them: a decimal comma in FR/W once revealed.
    assert!(h.state_mut().answer_lesson("4"));
    std::thread::sleep(std::time::Duration::from_millis(700));
    h.run_steps(3);
    let explain = h
        .query_by_label_contains("FR = ")
        .and_then(|n| n.accesskit_node().value())
        .unwrap_or_default();
    let ratio = explain
        .split(" = ")
        .nth(2)
        .and_then(|r| r.split(' ').next())
        .unwrap_or_default();
    assert!(ratio.contains(',') && !ratio.contains('.'), "{explain}");
    // The switch shows the English, and the link follows.
    h.get_by_label("English").click();
    h.run_steps(3);
    assert_eq!(h.state().link(), "#lesson=phone&step=3");
    assert!(h
        .query_by_label_contains("At 40°, a typical phone posture")
        .is_some());
    // A language the lesson lacks: English, and a notice that says so.
    h.state_mut().apply_link("#lesson=phone&step=2&lang=fr");
    let n = h.state().notice.clone().unwrap_or_default();
    assert!(n.contains("lang=fr") && n.contains("en, nl"), "{n}");
    // A compare question's buttons in Dutch, its answer in either word.
    h.state_mut().apply_link("#lesson=phone&step=2&lang=nl");
    h.run_steps(3);
    assert!(h.query_by_label("hoger").is_some());
    assert!(h.state_mut().answer_lesson("hoger"));
}
