//! A lesson in progress: its step, the state each step sets, the pose
//! animation between steps, the student's answers and the model's.

use super::file::{Lesson, Question, Step};
use super::value_of;
use crate::app::Inputs;
use crate::core::wrap::path::PathCache;
use crate::core::{Model, Solution};

/// How long the body takes to move to a step's pose (s).
pub const STEP_ANIMATION_S: f64 = 0.6;
/// "About the same": within this share of the previous value.
pub const SAME_WITHIN: f64 = 0.05;

/// A compare question's answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Trend {
    Higher,
    Lower,
    Same,
}

impl Trend {
    pub const ALL: [Trend; 3] = [Trend::Higher, Trend::Lower, Trend::Same];

    pub fn label(self) -> &'static str {
        match self {
            Trend::Higher => "higher",
            Trend::Lower => "lower",
            Trend::Same => "about the same",
        }
    }

    /// The answer's word in a lesson's language (English where neckload
    /// has none for it): the buttons of a compare question and the start
    /// of its explanation.
    pub fn label_in(self, lang: &str) -> &'static str {
        match (lang, self) {
            ("nl", Trend::Higher) => "hoger",
            ("nl", Trend::Lower) => "lager",
            ("nl", Trend::Same) => "ongeveer gelijk",
            _ => self.label(),
        }
    }

    /// `now` against `before`: the same within [`SAME_WITHIN`].
    pub fn of(now: f64, before: f64) -> Trend {
        if (now - before).abs() <= SAME_WITHIN * before.abs().max(1e-9) {
            Trend::Same
        } else if now > before {
            Trend::Higher
        } else {
            Trend::Lower
        }
    }
}

/// A student's answer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Answer {
    Choice(usize),
    Trend(Trend),
    Number(f64),
}

/// A lesson in progress.
pub struct LessonRun {
    pub lesson: Lesson,
    /// The current step (from 0).
    pub step: usize,
    pub answers: Vec<Option<Answer>>,
    /// Whether each step's answer was revealed.
    pub revealed: Vec<bool>,
    /// Whether each answered step was right, recorded when the step is
    /// left (the current step's is computed live).
    results: Vec<Option<bool>>,
    /// The state before the first step (the app's defaults).
    base: Inputs,
    /// The pose animation: from, to (degrees), start (s).
    anim: Option<([f64; 3], [f64; 3], f64)>,
    /// This step's and the previous step's solutions at their final state.
    pub target: Option<Solution>,
    pub prev: Option<Solution>,
    /// A teacher's own file (dropped or opened), which no link reopens.
    pub from_file: bool,
}

fn solve(model: &Model, i: &Inputs) -> Option<Solution> {
    i.solve(model, &mut PathCache::default()).ok()
}

/// `i` with `step`'s settings applied.
fn apply(i: &mut Inputs, step: &Step) {
    if let Some(p) = step.pose_deg {
        i.angles_deg = p;
    }
    if let Some(gz) = step.gz {
        i.g = [0.0, 0.0, gz];
    }
    if let Some(kg) = step.helmet_kg {
        i.helmet_on = kg > 0.0;
        if kg > 0.0 {
            i.helmet_mass_kg = kg;
        }
    }
    if let Some(c) = step.criterion {
        i.options.criterion = c;
    }
    if let Some(p) = step.paths {
        i.options.paths = p;
    }
}

/// Ease in and out (smoothstep) of t in 0…1.
fn ease(t: f64) -> f64 {
    let t = t.clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

impl LessonRun {
    /// `lesson` from its first step, over the state `base`.
    pub fn new(lesson: Lesson, base: Inputs) -> LessonRun {
        let n = lesson.steps.len();
        LessonRun {
            lesson,
            step: 0,
            answers: vec![None; n],
            revealed: vec![false; n],
            results: vec![None; n],
            base,
            anim: None,
            target: None,
            prev: None,
            from_file: false,
        }
    }

    /// The state of step `k`: the base with steps 0…k applied.
    pub fn inputs_at(&self, k: usize) -> Inputs {
        let mut i = self.base;
        for s in self.lesson.steps.iter().take(k + 1) {
            apply(&mut i, s);
        }
        i
    }

    pub fn current(&self) -> &Step {
        &self.lesson.steps[self.step.min(self.lesson.steps.len() - 1)]
    }

    /// Goes to step `k` (clamped): solves it and the step before, and
    /// starts moving the body from `from_deg` at time `now_s`.
    ///
    /// Returns: the step's state (the pose its end).
    pub fn enter(&mut self, model: &Model, k: usize, from_deg: [f64; 3], now_s: f64) -> Inputs {
        let left = self.step;
        if self.target.is_some() {
            self.results[left] = self.correct(model);
        }
        self.step = k.min(self.lesson.steps.len() - 1);
        let to = self.inputs_at(self.step);
        self.target = solve(model, &to);
        self.prev = (self.step > 0)
            .then(|| solve(model, &self.inputs_at(self.step - 1)))
            .flatten();
        self.anim = (from_deg != to.angles_deg).then_some((from_deg, to.angles_deg, now_s));
        to
    }

    /// The pose to show at `now_s` while the body moves, `None` once it
    /// has arrived.
    pub fn tick(&mut self, now_s: f64) -> Option<[f64; 3]> {
        let (from, to, t0) = self.anim?;
        let t = (now_s - t0) / STEP_ANIMATION_S;
        if t >= 1.0 {
            self.anim = None;
            return Some(to);
        }
        let e = ease(t);
        Some(std::array::from_fn(|k| from[k] + (to[k] - from[k]) * e))
    }

    pub fn animating(&self) -> bool {
        self.anim.is_some()
    }

    /// Shows the lesson in `lang` (its file's text in that language; the
    /// step, the answers and the state kept).
    ///
    /// Returns: whether the lesson has that language.
    pub fn set_language(&mut self, lang: &str) -> bool {
        match self.lesson.in_language(lang) {
            Some(l) => {
                self.lesson = l;
                true
            }
            None => false,
        }
    }

    /// Records the student's answer to this step's question.
    pub fn answer(&mut self, a: Answer) {
        let k = self.step;
        self.answers[k] = Some(a);
    }

    /// The forces this step's question asks about while it is not yet
    /// revealed, hidden wherever they would show ("predict, then reveal"):
    /// a number's or a comparison's quantity; for a choice, the forces
    /// the step points at (its bars would answer "which pulls hardest").
    pub fn hidden(&self) -> Vec<String> {
        let k = self.step;
        if self.revealed[k] {
            return Vec::new();
        }
        match &self.current().question {
            Some(Question::Number { value, .. } | Question::Compare { value, .. }) => {
                vec![value.name.clone()]
            }
            Some(Question::Choice { .. }) => self.current().highlight.clone(),
            None => Vec::new(),
        }
    }

    /// Reveals this step's answer.
    pub fn reveal(&mut self) {
        let k = self.step;
        self.revealed[k] = true;
    }

    /// The model's answer to step `k`'s question at its state: the
    /// choice's index, the trend, or the value.
    pub fn model_answer(&self, model: &Model) -> Option<Answer> {
        match self.current().question.as_ref()? {
            Question::Choice { answer, .. } => Some(Answer::Choice(*answer)),
            Question::Compare { value, .. } => {
                let now = value_of(model, self.target.as_ref()?, value)?;
                let before = value_of(model, self.prev.as_ref()?, value)?;
                Some(Answer::Trend(Trend::of(now, before)))
            }
            Question::Number { value, .. } => Some(Answer::Number(value_of(
                model,
                self.target.as_ref()?,
                value,
            )?)),
        }
    }

    /// Whether the student's answer to this step is right (`None`: not
    /// answered, or the model has no answer here).
    pub fn correct(&self, model: &Model) -> Option<bool> {
        let given = self.answers[self.step]?;
        let want = self.model_answer(model)?;
        Some(match (given, want, self.current().question.as_ref()) {
            (Answer::Number(g), Answer::Number(w), Some(Question::Number { tolerance, .. })) => {
                (g - w).abs() <= *tolerance
            }
            (g, w, _) => g == w,
        })
    }

    /// How many questions were answered right, of how many answered:
    /// the steps left as recorded, this one as it stands (no step is
    /// solved again).
    pub fn score(&self, model: &Model) -> (usize, usize) {
        let (mut right, mut asked) = (0, 0);
        for k in 0..self.lesson.steps.len() {
            let r = if k == self.step {
                self.correct(model)
            } else {
                self.results[k]
            };
            if self.answers[k].is_some() {
                asked += 1;
                right += usize::from(r == Some(true));
            }
        }
        (right, asked)
    }
}
