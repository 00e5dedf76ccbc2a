//! Guided lessons: a lesson file's steps set the state (pose, loads,
//! criterion, lines of action, view, plots, highlighted forces), quote live
//! values from the solution, and ask a question before revealing the
//! model's answer ("predict, then reveal").
//!
//! A step's state is the lessons' defaults (the app's inputs at start)
//! with every earlier step's settings applied in order, so that a step
//! opened by a link is the same as one reached by "next".

mod bars;
pub mod file;
mod layout;
mod opening;
mod panel;
pub use panel::LESSON_TARGET_PT;
pub mod run;

pub use file::{language_name, parse_lesson, Lesson, Quantity, Question, Step, DEFAULT_LANG};
pub use run::{Answer, LessonRun, Trend};

use crate::core::error::ModelError;
use crate::core::{Model, Solution};

/// A dropped file's name and text (or why it could not be read), once the
/// browser has read it.
pub type DroppedSlot = std::sync::Arc<std::sync::Mutex<Option<(String, Result<String, String>)>>>;

/// The built-in lessons: file name and text (`assets/lessons/`).
pub const BUILTIN: [(&str, &str); 6] = [
    (
        "assets/lessons/neutral.toml",
        include_str!("../../../assets/lessons/neutral.toml"),
    ),
    (
        "assets/lessons/phone.toml",
        include_str!("../../../assets/lessons/phone.toml"),
    ),
    (
        "assets/lessons/looking_up.toml",
        include_str!("../../../assets/lessons/looking_up.toml"),
    ),
    (
        "assets/lessons/turning.toml",
        include_str!("../../../assets/lessons/turning.toml"),
    ),
    (
        "assets/lessons/pilot.toml",
        include_str!("../../../assets/lessons/pilot.toml"),
    ),
    (
        "assets/lessons/sharing.toml",
        include_str!("../../../assets/lessons/sharing.toml"),
    ),
];

/// The built-in lessons, checked against `model`.
///
/// Returns: the first broken file's error (a test rules that out for the
/// built-in model).
pub fn builtin_lessons(model: &Model) -> Result<Vec<Lesson>, ModelError> {
    BUILTIN
        .iter()
        .map(|(file, text)| parse_lesson(text, file, model))
        .collect()
}

/// The value of `q` in `sol` (N, or a multiple of W): `None` where its
/// body is not solved.
pub fn value_of(model: &Model, sol: &Solution, q: &Quantity) -> Option<f64> {
    use crate::core::model::Unknown;
    let w = sol.loads.head_weight_n;
    let v = if q.name == "W" {
        Some(w)
    } else if let Some(m) = model.muscle_id(&q.name) {
        sol.solved(model, Unknown::Muscle(m))
            .then(|| sol.muscle_n[m.index()])
    } else if let Some(si) = model.steps.iter().position(|s| s.reaction.name == q.name) {
        sol.steps[si].map(|r| r.reaction_n.length())
    } else {
        model
            .ligaments
            .iter()
            .position(|l| l.name == q.name)
            .filter(|ci| sol.solved(model, Unknown::Ligament(*ci)))
            .map(|ci| sol.ligament_n[ci].abs())
    }?;
    Some(if q.per_w { v / w.max(1e-9) } else { v })
}

/// A value for a text in the lesson's language: newtons without decimals,
/// multiples of W with two, the decimal comma where the language writes
/// one (nl, de, fr).
pub fn format_value(q: &Quantity, v: Option<f64>, lang: &str) -> String {
    let comma = matches!(lang, "nl" | "de" | "fr");
    match v {
        None if lang == "nl" => "— (hier niet opgelost)".into(),
        None => "— (not solved here)".into(),
        Some(v) if q.per_w && comma => format!("{v:.2}").replace('.', ","),
        Some(v) if q.per_w => format!("{v:.2}"),
        Some(v) => format!("{v:.0} N"),
    }
}

/// `text` with every `{X}`, `{X/W}` and `{X@prev}` replaced by its value in
/// `now` (or `prev`, the previous step's solution), written as `lang`
/// writes numbers.
pub fn render_text(
    text: &str,
    model: &Model,
    (now, prev): (Option<&Solution>, Option<&Solution>),
    lang: &str,
) -> String {
    let names = file::force_names(model);
    let mut out = String::new();
    let mut rest = text;
    while let Some(i) = rest.find('{') {
        out.push_str(&rest[..i]);
        let Some(j) = rest[i..].find('}') else {
            break;
        };
        let token = &rest[i + 1..i + j];
        let (token_now, sol) = match token.strip_suffix("@prev") {
            Some(t) => (t, prev),
            None => (token, now),
        };
        let q = Quantity {
            name: token_now.trim_end_matches("/W").to_string(),
            per_w: token_now.ends_with("/W"),
        };
        if names.contains(&q.name) {
            out.push_str(&format_value(
                &q,
                sol.and_then(|s| value_of(model, s, &q)),
                lang,
            ));
        } else {
            out.push_str(&rest[i..i + j + 1]);
        }
        rest = &rest[i + j + 1..];
    }
    out.push_str(rest);
    out
}
