//! The lesson panel and what the app does for a lesson: start one, move
//! between steps (the body moving there), the question, the reveal, the
//! recap, and a few large bars of the forces the step points at.

use egui::{Color32, RichText};

use super::{builtin_lessons, render_text, Answer, LessonRun, Question, Trend};
use crate::app::NeckloadApp;
use crate::scene::{Camera, Emphasis};

impl NeckloadApp {
    /// The built-in lessons (read the first time they are needed).
    pub fn lessons(&mut self) -> &[super::Lesson] {
        if self.lessons.is_none() {
            self.lessons = Some(builtin_lessons(&self.model).unwrap_or_else(|e| {
                self.notice = Some(format!("the lessons cannot be read: {e}"));
                Vec::new()
            }));
        }
        self.lessons.as_deref().unwrap_or_default()
    }

    /// Starts lesson `id` at step `step` (from 1).
    ///
    /// Returns: an error naming the lessons there are when `id` is none.
    pub fn start_lesson(&mut self, id: &str, step: usize) -> Result<(), String> {
        let Some(lesson) = self.lessons().iter().find(|l| l.id == id).cloned() else {
            let ids: Vec<String> = self.lessons().iter().map(|l| l.id.clone()).collect();
            return Err(format!(
                "no lesson {id:?}: the lessons are {}",
                ids.join(", ")
            ));
        };
        let lesson = self
            .lang
            .as_deref()
            .and_then(|l| lesson.in_language(l))
            .unwrap_or(lesson);
        let _ = self.set_model(crate::app::SNIJDERS1991);
        self.lesson = Some(LessonRun::new(lesson, self.default_inputs));
        self.narrow_tab = crate::app::NarrowTab::Main;
        self.go_to_step(step.saturating_sub(1));
        Ok(())
    }

    /// Goes to step `k` (from 0) of the lesson: its state, its view, the
    /// body moving to its pose.
    pub fn go_to_step(&mut self, k: usize) {
        let now = crate::app::study::now_s();
        let from = self.inputs.angles_deg;
        let Some(run) = self.lesson.as_mut() else {
            return;
        };
        let to = run.enter(&self.model, k, from, now);
        let step = run.current().clone();
        // The view and the plots as the last step up to this one set them.
        let upto = &run.lesson.steps[..=run.step];
        let view = upto.iter().rev().find_map(|s| s.view);
        let plots = upto.iter().rev().find_map(|s| s.plots);
        self.inputs = to;
        self.inputs.angles_deg = from;
        if let Some(v) = view {
            self.camera = Camera::preset(v);
        }
        if let Some(p) = plots {
            self.plots.open = p;
        }
        self.style.emphasis =
            (!step.highlight.is_empty()).then(|| Emphasis::of_names(&self.model, &step.highlight));
        self.view.mark_dirty();
    }

    /// Ends the lesson; the state stays as it is.
    pub fn leave_lesson(&mut self) {
        self.lesson = None;
        self.style.emphasis = None;
        self.view.mark_dirty();
    }

    /// Moves the body along between steps; asks for the next frame while
    /// it moves.
    pub(in crate::app) fn lesson_tick(&mut self, ctx: &egui::Context) {
        let Some(run) = self.lesson.as_mut() else {
            return;
        };
        if let Some(p) = run.tick(crate::app::study::now_s()) {
            self.inputs.angles_deg = p;
            ctx.request_repaint();
        }
    }

    /// Ends a step's animation at once, at its pose (off-screen pictures
    /// show where the step goes).
    pub fn finish_step_animation(&mut self) {
        if let Some(p) = self.lesson.as_mut().and_then(|r| r.tick(f64::INFINITY)) {
            self.inputs.angles_deg = p;
        }
    }

    /// The lesson panel.
    pub(in crate::app) fn lesson_panel(&mut self, ui: &mut egui::Ui) {
        let Some(run) = self.lesson.as_ref() else {
            return;
        };
        let (n, k) = (run.lesson.steps.len(), run.step);
        // Every control of a lesson is at least 32 points tall: a finger's
        // target on a tablet or a phone.
        ui.spacing_mut().interact_size.y = LESSON_TARGET_PT;
        ui.spacing_mut().button_padding.y = 6.0;
        ui.heading(&run.lesson.title);
        ui.label(RichText::new(&run.lesson.goal).italics());
        self.language_switch(ui);
        let Some(run) = self.lesson.as_ref() else {
            return;
        };
        ui.label(RichText::new(format!("step {} of {n}", k + 1)).strong());
        ui.separator();
        let sol = self.solution.as_ref().ok();
        let lang = run.lesson.lang.as_str();
        let text = render_text(
            &run.current().text,
            &self.model,
            (sol, run.prev.as_ref()),
            lang,
        );
        ui.label(RichText::new(text).size(15.0));
        ui.add_space(6.0);
        self.question_ui(ui);
        ui.add_space(8.0);
        self.lesson_bars(ui);
        ui.add_space(8.0);
        self.step_buttons(ui);
    }

    /// The lesson's languages, one button each, where it has several: a
    /// click shows its text in that language (and the link keeps it).
    fn language_switch(&mut self, ui: &mut egui::Ui) {
        let Some(run) = self.lesson.as_mut() else {
            return;
        };
        let langs: Vec<String> = run
            .lesson
            .languages()
            .iter()
            .map(|l| l.to_string())
            .collect();
        if langs.len() < 2 {
            return;
        }
        let mut chosen = None;
        ui.horizontal_wrapped(|ui| {
            for l in &langs {
                let on = run.lesson.lang == *l;
                if ui.selectable_label(on, super::language_name(l)).clicked() && !on {
                    chosen = Some(l.clone());
                }
            }
        });
        if let Some(l) = chosen {
            run.set_language(&l);
            self.lang = Some(l);
        }
    }

    /// The question, its choices, "reveal", and the explanation after it.
    fn question_ui(&mut self, ui: &mut egui::Ui) {
        let model = &self.model;
        let Some(run) = self.lesson.as_mut() else {
            return;
        };
        let k = run.step;
        let Some(q) = run.current().question.clone() else {
            return;
        };
        let revealed = run.revealed[k];
        egui::Frame::group(ui.style()).show(ui, |ui| {
            let prompt = match &q {
                Question::Choice { prompt, .. }
                | Question::Compare { prompt, .. }
                | Question::Number { prompt, .. } => prompt,
            };
            ui.label(
                RichText::new(format!("Predict: {prompt}"))
                    .strong()
                    .size(15.0),
            );
            ui.add_enabled_ui(!revealed, |ui| answer_widgets(ui, run, &q));
            if !revealed
                && ui
                    .add_enabled(run.answers[k].is_some(), egui::Button::new("reveal"))
                    .clicked()
            {
                run.reveal();
            }
            if revealed {
                reveal_ui(ui, run, model, &q);
            }
        });
    }

    /// Back, next, the recap at the end, and leaving.
    fn step_buttons(&mut self, ui: &mut egui::Ui) {
        let Some(run) = self.lesson.as_ref() else {
            return;
        };
        let (n, k) = (run.lesson.steps.len(), run.step);
        let from_file = run.from_file;
        let big = |t: &str| {
            egui::Button::new(RichText::new(t).size(16.0)).min_size(egui::vec2(90.0, 34.0))
        };
        let mut go = None;
        ui.horizontal(|ui| {
            if ui.add_enabled(k > 0, big("< back")).clicked() {
                go = Some(k - 1);
            }
            if ui.add_enabled(k + 1 < n, big("next >")).clicked() {
                go = Some(k + 1);
            }
        });
        if k + 1 == n {
            let (right, asked) = run.score(&self.model);
            ui.label(
                RichText::new(format!(
                    "The end: {right} of your {asked} predictions were right."
                ))
                .strong(),
            );
        }
        // ← and → change the step when no text field has the keys.
        if ui.ctx().memory(|m| m.focused().is_none()) {
            let (left, right) = ui.input(|i| {
                (
                    i.key_pressed(egui::Key::ArrowLeft),
                    i.key_pressed(egui::Key::ArrowRight),
                )
            });
            if left && k > 0 {
                go = Some(k - 1);
            } else if right && k + 1 < n {
                go = Some(k + 1);
            }
        }
        if let Some(k) = go {
            self.go_to_step(k);
        }
        ui.horizontal(|ui| {
            if ui.button("leave the lesson").clicked() {
                self.leave_lesson();
            }
            let copy = ui
                .add_enabled(!from_file, egui::Button::new("copy link"))
                .on_hover_text("a link to this step, to share with a class")
                .on_disabled_hover_text("a lesson from a file has no link: share the file");
            if copy.clicked() {
                self.copy_link(ui.ctx());
            }
            ui.toggle_value(&mut self.all_controls, "all controls")
                .on_hover_text("the expert panels: every slider and force");
        });
    }
}

/// The least height of a lesson's controls, points.
pub const LESSON_TARGET_PT: f32 = 32.0;

/// The widgets to give an answer.
fn answer_widgets(ui: &mut egui::Ui, run: &mut LessonRun, q: &Question) {
    let k = run.step;
    match q {
        Question::Choice { choices, .. } => {
            for (i, c) in choices.iter().enumerate() {
                let on = run.answers[k] == Some(Answer::Choice(i));
                if ui.radio(on, RichText::new(c).size(15.0)).clicked() {
                    run.answer(Answer::Choice(i));
                }
            }
        }
        Question::Compare { .. } => {
            ui.horizontal(|ui| {
                for t in Trend::ALL {
                    let on = run.answers[k] == Some(Answer::Trend(t));
                    if ui
                        .selectable_label(
                            on,
                            RichText::new(t.label_in(&run.lesson.lang)).size(15.0),
                        )
                        .clicked()
                    {
                        run.answer(Answer::Trend(t));
                    }
                }
            });
        }
        Question::Number { value, .. } => {
            let mut v = match run.answers[k] {
                Some(Answer::Number(v)) => v,
                _ => 0.0,
            };
            let unit = if value.per_w { " W" } else { " N" };
            let resp = ui.add(
                egui::DragValue::new(&mut v)
                    .speed(0.1)
                    .suffix(unit)
                    .prefix("my guess: "),
            );
            if resp.changed() || run.answers[k].is_none() && resp.lost_focus() {
                run.answer(Answer::Number(v));
            }
        }
    }
}

/// After the reveal: the student's answer beside the model's, and why.
fn reveal_ui(ui: &mut egui::Ui, run: &LessonRun, model: &crate::core::Model, q: &Question) {
    let k = run.step;
    let say = |a: Option<Answer>| match (a, q) {
        (Some(Answer::Choice(i)), Question::Choice { choices, .. }) => {
            choices.get(i).cloned().unwrap_or_default()
        }
        (Some(Answer::Trend(t)), _) => t.label_in(&run.lesson.lang).to_string(),
        (Some(Answer::Number(v)), Question::Number { value, .. }) => {
            super::format_value(value, Some(v), &run.lesson.lang)
        }
        _ => "—".into(),
    };
    let right = run.correct(model);
    let mark = match right {
        Some(true) => RichText::new("right").color(Color32::from_rgb(120, 220, 140)),
        Some(false) => RichText::new("not quite").color(Color32::from_rgb(255, 150, 120)),
        None => RichText::new(""),
    };
    ui.horizontal_wrapped(|ui| {
        ui.label(format!(
            "You said: {} · the model: {}",
            say(run.answers[k]),
            say(run.model_answer(model))
        ));
        ui.label(mark.strong());
    });
    if let Some(e) = &run.current().explain {
        ui.label(
            RichText::new(render_text(
                e,
                model,
                (run.target.as_ref(), run.prev.as_ref()),
                &run.lesson.lang,
            ))
            .size(15.0),
        );
    }
}

impl NeckloadApp {
    /// Answers the current step's question and reveals it: `"higher"`,
    /// `"lower"` or `"same"` for a comparison, a choice's index (from 0),
    /// or a number.
    ///
    /// Returns: false without a lesson, a question, or an answer of its kind.
    pub fn answer_lesson(&mut self, text: &str) -> bool {
        let Some(run) = self.lesson.as_mut() else {
            return false;
        };
        let t = text.trim().to_lowercase();
        if t.is_empty() {
            // No answer given (an empty text would match every label's end).
            return false;
        }
        let a = match run.current().question {
            Some(Question::Compare { .. }) => Trend::ALL
                .into_iter()
                .find(|tr| {
                    [tr.label(), tr.label_in(&run.lesson.lang)]
                        .iter()
                        .any(|l| *l == t || l.ends_with(t.as_str()))
                })
                .map(Answer::Trend),
            Some(Question::Choice { ref choices, .. }) => t
                .parse::<usize>()
                .ok()
                .filter(|i| *i < choices.len())
                .map(Answer::Choice),
            Some(Question::Number { .. }) => t
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .map(Answer::Number),
            None => None,
        };
        let Some(a) = a else {
            return false;
        };
        run.answer(a);
        run.reveal();
        true
    }

    /// The lesson's state as JSON: `{ "lesson", "step" (from 1), "steps",
    /// "question", "answered", "revealed", "correct", "model_answer" }`,
    /// or `null` without a lesson.
    pub fn lesson_state_json(&self) -> String {
        let Some(run) = &self.lesson else {
            return "null".into();
        };
        let k = run.step;
        let kind = run.current().question.as_ref().map(|q| match q {
            Question::Choice { .. } => "choice",
            Question::Compare { .. } => "compare",
            Question::Number { .. } => "number",
        });
        let show = |a: Option<Answer>| match a {
            Some(Answer::Choice(i)) => serde_json::json!(i),
            Some(Answer::Trend(t)) => serde_json::json!(t.label()),
            Some(Answer::Number(v)) => serde_json::json!(v),
            None => serde_json::Value::Null,
        };
        serde_json::json!({
            "lesson": run.lesson.id,
            "step": k + 1,
            "steps": run.lesson.steps.len(),
            "question": kind,
            "answered": show(run.answers[k]),
            "revealed": run.revealed[k],
            "correct": run.correct(&self.model),
            "model_answer": if run.revealed[k] { show(run.model_answer(&self.model)) } else { serde_json::Value::Null },
            "lang": run.lesson.lang,
            "text": render_text(&run.current().text, &self.model, (self.solution.as_ref().ok(), run.prev.as_ref()), &run.lesson.lang),
        })
        .to_string()
    }
}
