//! Predict, then reveal: until a lesson step's question is revealed, the
//! value it asks about shows nowhere — not in the lesson's bars, not in
//! the expert panels behind "all controls", not in the plots — and after
//! the reveal it does. One walk per kind of question (a number, a
//! comparison, a choice), read from the accessibility tree as a screen
//! reader would.

#[path = "common/ui.rs"]
mod ui_common;

use egui_kittest::kittest::NodeT;
use egui_kittest::Harness;
use neckload::app::NeckloadApp;
use ui_common::at_lesson_step;

/// Every text on the screen a screen reader reads: each node's label and
/// value (egui gives a text label its text as the value).
fn labels(h: &Harness<'static, NeckloadApp>) -> Vec<String> {
    let root = h.root();
    std::iter::once(root)
        .chain(root.children_recursive())
        .flat_map(|n| {
            let a = n.accesskit_node();
            [a.label(), a.value()]
        })
        .flatten()
        .collect()
}

/// Answers, waits out the bar's growth, and returns the screen's labels.
fn reveal(h: &mut Harness<'static, NeckloadApp>, answer: &str) -> Vec<String> {
    assert!(h.state_mut().answer_lesson(answer), "{answer:?} answers it");
    std::thread::sleep(std::time::Duration::from_millis(700));
    for _ in 0..3 {
        h.run();
    }
    labels(h)
}

/// `name`'s lesson bar at step `step` (from 1): "?" before the reveal and nothing on the screen
/// quotes its newtons; after it, its value.
fn hidden_then_shown(id: &str, step: usize, name: &str, answer: &str, all_controls: bool) {
    let mut h = at_lesson_step(id, step);
    if all_controls {
        h.state_mut().all_controls = true;
        h.state_mut().plots.open = true;
        h.run();
        h.run();
    }
    let before = labels(&h);
    let bar = format!("{name}  ?");
    assert!(
        before.iter().any(|l| l.starts_with(&bar)),
        "{id} step {step}: no {bar:?} in {before:?}"
    );
    let after = reveal(&mut h, answer);
    let shown = after
        .iter()
        .find(|l| l.starts_with(&format!("{name}  ")) && l.contains(" N = "))
        .unwrap_or_else(|| panic!("{id}: {name}'s bar after the reveal in {after:?}"));
    // "FR  389 N = 8.64 W": neither number was on the screen before.
    let newtons = shown.split("  ").nth(1).and_then(|v| v.split(" = ").next());
    let newtons = newtons.expect("a value in newtons");
    let per_w = shown.rsplit(" = ").next().expect("a multiple of W");
    for l in &before {
        assert!(
            !l.contains(newtons) && !l.contains(per_w),
            "{id} step {step}: {l:?} shows {name} ({shown:?}) before the reveal"
        );
    }
    assert!(!after.iter().any(|l| l.starts_with(&bar)), "{bar:?} stays");
}

#[test]
fn a_number_question_hides_its_value_until_revealed() {
    // The pilot at +3 Gz: "By what factor does FR grow?"
    hidden_then_shown("pilot", 2, "FR", "3", false);
}

#[test]
fn behind_all_controls_too_the_forces_panel_and_the_plots_hide_it() {
    hidden_then_shown("pilot", 2, "FR", "3", true);
    let mut h = at_lesson_step("pilot", 2);
    h.state_mut().all_controls = true;
    h.state_mut().plots.open = true;
    h.run();
    h.run();
    let before = labels(&h);
    assert!(
        before.iter().any(|l| l.contains("FR  ?  (the lesson asks")),
        "{before:?}"
    );
    assert!(before
        .iter()
        .any(|l| l.contains("plots return once you have predicted")));
}

#[test]
fn a_comparison_hides_its_value_until_revealed() {
    // Looking at a phone: "Compared with upright, the force at the lowest
    // joint is…"
    hidden_then_shown("phone", 2, "FR", "higher", false);
}

#[test]
fn a_choice_hides_the_forces_it_points_at_until_revealed() {
    // Turning the head: "Which muscle now pulls hardest of these four?"
    let run = at_lesson_step("turning", 2);
    let names = run
        .state()
        .lesson
        .as_ref()
        .expect("a lesson")
        .current()
        .highlight
        .clone();
    drop(run);
    assert!(names.len() >= 2, "{names:?}");
    for name in &names {
        hidden_then_shown("turning", 2, name, "1", false);
    }
}

/// No step's own text quotes what its question asks (the text shows
/// before the prediction; the explanation after it).
#[test]
fn no_step_text_gives_away_its_own_answer() {
    let model = neckload::core::Model::builtin().expect("the built-in model");
    let lessons = neckload::app::lesson::builtin_lessons(&model).expect("the lessons");
    for l in &lessons {
        for (k, step) in l.steps.iter().enumerate() {
            let asked = match &step.question {
                Some(
                    neckload::app::lesson::Question::Number { value, .. }
                    | neckload::app::lesson::Question::Compare { value, .. },
                ) => &value.name,
                _ => continue,
            };
            assert!(
                !step.text.contains(&format!("{{{asked}")),
                "{} step {}: its text quotes {asked}, which its question asks",
                l.id,
                k + 1
            );
        }
    }
}
