//! A lesson file (`assets/lessons/*.toml`): read with serde, every name it
//! uses checked against the model, every error a `FILE:LINE:COL` message
//! (as the model file's).
//!
//! ```toml
//! schema = 1
//! id = "phone"
//! title = "Looking at a phone"
//! goal = "Why bending the head forward loads the neck."
//!
//! [[step]]
//! text = "The lowest joint carries {FR}, {FR/W} head weights."
//! pose = [40, 0, 0]            # β, α, γ in degrees
//! view = "lateral"
//! highlight = ["FR", "FSC2L", "FSC2R"]
//! question = { kind = "compare", value = "FR", prompt = "Higher or lower than upright?" }
//! explain = "Higher: {FR} against {FR@prev} upright."
//! ```

use serde::Deserialize;
use toml::Spanned;

use crate::core::error::{line_col, toml_error, ModelError};
use crate::core::options::{Criterion, PathMode};
use crate::core::Model;
use crate::scene::View;

/// The lesson files' schema version.
pub const LESSON_SCHEMA: u32 = 1;

/// A text in one language (a string), or in several (a table keyed by
/// language: `text.en = "…"`, `text.nl = "…"`).
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
enum LocalText<T> {
    One(T),
    Many(std::collections::BTreeMap<String, T>),
}

type Text = Spanned<LocalText<String>>;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawLesson {
    schema: Spanned<u32>,
    id: String,
    title: Text,
    goal: Text,
    #[serde(rename = "step")]
    steps: Vec<RawStep>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawStep {
    text: Text,
    pose: Option<Spanned<[f64; 3]>>,
    gz: Option<Spanned<f64>>,
    helmet_kg: Option<Spanned<f64>>,
    criterion: Option<Spanned<String>>,
    paths: Option<Spanned<String>>,
    view: Option<Spanned<String>>,
    plots: Option<bool>,
    #[serde(default)]
    highlight: Vec<Spanned<String>>,
    question: Option<RawQuestion>,
    explain: Option<Text>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawQuestion {
    kind: Spanned<String>,
    prompt: Text,
    choices: Option<Spanned<LocalText<Vec<String>>>>,
    answer: Option<Spanned<usize>>,
    value: Option<Spanned<String>>,
    tolerance: Option<f64>,
}

/// A value a lesson quotes: a force of the model (a muscle, a joint
/// reaction, the ligament) or the head weight W, optionally over W.
#[derive(Debug, Clone, PartialEq)]
pub struct Quantity {
    /// The model's name of the force, or "W".
    pub name: String,
    /// Over the head weight (`FR/W`).
    pub per_w: bool,
}

/// What a question asks.
#[derive(Debug, Clone, PartialEq)]
pub enum Question {
    /// One of `choices`; `answer` the right one's index.
    Choice {
        prompt: String,
        choices: Vec<String>,
        answer: usize,
    },
    /// Higher, lower or about the same (within 5 %) as at the previous step.
    Compare { prompt: String, value: Quantity },
    /// A number, right within `tolerance` of the model's.
    Number {
        prompt: String,
        value: Quantity,
        tolerance: f64,
    },
}

/// One step: its text, the state it sets (`None`: kept), its question.
#[derive(Debug, Clone, PartialEq)]
pub struct Step {
    pub text: String,
    pub pose_deg: Option<[f64; 3]>,
    pub gz: Option<f64>,
    pub helmet_kg: Option<f64>,
    pub criterion: Option<Criterion>,
    pub paths: Option<PathMode>,
    pub view: Option<View>,
    pub plots: Option<bool>,
    /// Forces and muscles to highlight (model names).
    pub highlight: Vec<String>,
    pub question: Option<Question>,
    pub explain: Option<String>,
}

/// A checked lesson, in one of its languages.
#[derive(Debug, Clone, PartialEq)]
pub struct Lesson {
    pub id: String,
    pub title: String,
    pub goal: String,
    pub steps: Vec<Step>,
    /// The language of these texts (`en`, `nl`, …: the file's keys).
    pub lang: String,
    /// The lesson in every language its file carries, this one included
    /// (each with no `translations` of its own).
    pub translations: Vec<Lesson>,
}

impl Lesson {
    /// The languages the file carries, in its order (English first).
    pub fn languages(&self) -> Vec<&str> {
        self.translations.iter().map(|t| t.lang.as_str()).collect()
    }

    /// This lesson in `lang`, if its file carries it.
    pub fn in_language(&self, lang: &str) -> Option<Lesson> {
        let t = self.translations.iter().find(|t| t.lang == lang)?;
        Some(Lesson {
            translations: self.translations.clone(),
            ..t.clone()
        })
    }
}

/// The language a file's plain strings are in.
pub const DEFAULT_LANG: &str = "en";

/// A language's name in itself, for the lesson's switch.
pub fn language_name(lang: &str) -> &str {
    match lang {
        "en" => "English",
        "nl" => "Nederlands",
        "de" => "Deutsch",
        "fr" => "Français",
        other => other,
    }
}

/// Where a problem is: the file, the text and a byte offset.
struct At<'a> {
    file: &'a str,
    text: &'a str,
}

impl At<'_> {
    fn err(&self, offset: usize, message: String) -> ModelError {
        let (l, c) = line_col(self.text, offset);
        ModelError {
            file: self.file.to_string(),
            line: Some(l),
            column: Some(c),
            message,
        }
    }
}

/// Every name a lesson may quote or highlight: the model's muscles, its
/// joint reactions, its ligaments, and W.
pub fn force_names(model: &Model) -> Vec<String> {
    let mut n: Vec<String> = model.muscles.iter().map(|m| m.name.clone()).collect();
    n.extend(model.steps.iter().map(|s| s.reaction.name.clone()));
    n.extend(model.ligaments.iter().map(|l| l.name.clone()));
    n.push("W".into());
    n
}

/// `FR`, `FR/W` (and `FR@prev` in an explanation) checked against `names`.
fn quantity(s: &str, names: &[String]) -> Result<Quantity, String> {
    let base = s.strip_suffix("@prev").unwrap_or(s);
    let (name, per_w) = match base.strip_suffix("/W") {
        Some(n) => (n, true),
        None => (base, false),
    };
    if names.iter().any(|n| n == name) {
        Ok(Quantity {
            name: name.to_string(),
            per_w,
        })
    } else {
        Err(format!(
            "{name:?} is not a force of the model: use one of {}",
            names.join(", ")
        ))
    }
}

/// Every `{…}` of a text, checked; the error names the first bad one.
fn check_text(at: &At, t: &Text, lang: &Langs, names: &[String]) -> Result<String, ModelError> {
    let s = pick(at, t, lang)?;
    let mut rest = s.as_str();
    while let Some(i) = rest.find('{') {
        let Some(j) = rest[i..].find('}') else {
            return Err(at.err(t.span().start, "a `{` without its `}`".into()));
        };
        quantity(&rest[i + 1..i + j], names).map_err(|m| at.err(t.span().start, m))?;
        rest = &rest[i + j + 1..];
    }
    Ok(s.clone())
}

/// The language being read and every language of the lesson (its
/// title's).
struct Langs<'a> {
    now: &'a str,
    all: &'a [String],
}

/// `t` in the language being read: a plain string in a lesson of one
/// language, its entry in a table otherwise.
///
/// Returns: it, or which language it lacks.
fn pick<'t, T>(at: &At, t: &'t Spanned<LocalText<T>>, lang: &Langs) -> Result<&'t T, ModelError> {
    let every = || lang.all.join(", ");
    match t.get_ref() {
        LocalText::One(v) if lang.all.len() == 1 && lang.all[0] == DEFAULT_LANG => Ok(v),
        LocalText::One(_) => Err(at.err(
            t.span().start,
            format!(
                "the lesson's title is in {}: give this text in each, e.g. text.{} = \"…\"",
                every(),
                lang.now
            ),
        )),
        LocalText::Many(m) => m.get(lang.now).ok_or_else(|| {
            at.err(
                t.span().start,
                format!(
                    "this text has no {:?}, which the lesson's title has: give every text in {}",
                    lang.now,
                    every()
                ),
            )
        }),
    }
}

/// The lesson's languages: its title's keys, English first (a plain title:
/// English alone).
///
/// Returns: them, or which key is not a language code.
fn languages(at: &At, title: &Text) -> Result<Vec<String>, ModelError> {
    let LocalText::Many(m) = title.get_ref() else {
        return Ok(vec![DEFAULT_LANG.to_string()]);
    };
    let mut all: Vec<String> = m.keys().cloned().collect();
    if let Some(bad) = all.iter().find(|l| {
        !(2..=8).contains(&l.len()) || !l.chars().all(|c| c.is_ascii_lowercase() || c == '-')
    }) {
        return Err(at.err(
            title.span().start,
            format!("{bad:?} is not a language code: write e.g. en, nl, de"),
        ));
    }
    all.sort_by_key(|l| (l != DEFAULT_LANG, l.clone()));
    Ok(all)
}

/// Reads and checks a lesson file, in the first of its languages
/// (English where it has English), every other one in `translations`.
///
/// Returns: the lesson, or the first problem at its `FILE:LINE:COL`: a
/// syntax error, an unknown field, a name the model lacks, a pose outside
/// the model's ranges, a question without what it needs, a text missing
/// one of the lesson's languages.
pub fn parse_lesson(text: &str, file: &str, model: &Model) -> Result<Lesson, ModelError> {
    let raw: RawLesson = toml::from_str(text).map_err(|e| toml_error(text, file, &e))?;
    let at = At { file, text };
    if *raw.schema.get_ref() != LESSON_SCHEMA {
        return Err(at.err(
            raw.schema.span().start,
            format!(
                "lesson schema {} is not {LESSON_SCHEMA}",
                raw.schema.get_ref()
            ),
        ));
    }
    if raw.steps.is_empty() {
        return Err(at.err(0, "a lesson needs at least one [[step]]".into()));
    }
    let names = force_names(model);
    let all = languages(&at, &raw.title)?;
    let mut translations = Vec::new();
    for l in &all {
        let lang = Langs { now: l, all: &all };
        let steps = raw
            .steps
            .iter()
            .map(|s| step(&at, s, model, &names, &lang))
            .collect::<Result<_, _>>()?;
        translations.push(Lesson {
            id: raw.id.clone(),
            title: pick(&at, &raw.title, &lang)?.clone(),
            goal: pick(&at, &raw.goal, &lang)?.clone(),
            steps,
            lang: l.clone(),
            translations: Vec::new(),
        });
    }
    let first = translations
        .first()
        .cloned()
        .ok_or_else(|| at.err(0, "a lesson needs a title".into()))?;
    Ok(Lesson {
        translations,
        ..first
    })
}

/// A step's settings checked: its pose within the model's ranges, its
/// words, its highlighted names, its loads within theirs.
fn check_settings(at: &At, s: &RawStep, model: &Model, names: &[String]) -> Result<(), ModelError> {
    if let Some(p) = &s.pose {
        for (a, v) in crate::core::Angle::ALL.iter().zip(p.get_ref()) {
            let r = model.range(*a);
            if !(r.min_deg..=r.max_deg).contains(v) {
                return Err(at.err(
                    p.span().start,
                    format!(
                        "{} = {v}° is outside the model's {}° … {}°",
                        a.symbol(),
                        r.min_deg,
                        r.max_deg
                    ),
                ));
            }
        }
    }
    let word = |w: &Option<Spanned<String>>, what: &str, ok: &dyn Fn(&str) -> bool| match w {
        Some(v) if !ok(v.get_ref()) => {
            Err(at.err(v.span().start, format!("{:?} is not a {what}", v.get_ref())))
        }
        _ => Ok(()),
    };
    word(
        &s.criterion,
        "criterion (paper, min-joint-force, min-stress2, min-max-activation)",
        &|v| Criterion::parse(v).is_some(),
    )?;
    word(&s.paths, "kind of lines of action (paper, wrapped)", &|v| {
        PathMode::parse(v).is_some()
    })?;
    word(&s.view, "view (oblique, lateral, frontal, dorsal)", &|v| {
        View::parse(v).is_some()
    })?;
    for h in &s.highlight {
        quantity(h.get_ref(), names).map_err(|m| at.err(h.span().start, m))?;
    }
    for (v, what, lo, hi) in [
        (&s.gz, "gz", 0.0, 9.0),
        (&s.helmet_kg, "helmet_kg", 0.0, 2.0),
    ] {
        if let Some(v) = v {
            if !(lo..=hi).contains(v.get_ref()) {
                return Err(at.err(
                    v.span().start,
                    format!("{what} = {} is outside {lo} … {hi}", v.get_ref()),
                ));
            }
        }
    }
    Ok(())
}

/// One step checked, in one language.
fn step(
    at: &At,
    s: &RawStep,
    model: &Model,
    names: &[String],
    lang: &Langs,
) -> Result<Step, ModelError> {
    let text = check_text(at, &s.text, lang, names)?;
    let explain = s
        .explain
        .as_ref()
        .map(|e| check_text(at, e, lang, names))
        .transpose()?;
    check_settings(at, s, model, names)?;
    let question = s
        .question
        .as_ref()
        .map(|q| question(at, q, names, lang))
        .transpose()?;
    Ok(Step {
        text,
        pose_deg: s.pose.as_ref().map(|p| *p.get_ref()),
        gz: s.gz.as_ref().map(|v| *v.get_ref()),
        helmet_kg: s.helmet_kg.as_ref().map(|v| *v.get_ref()),
        criterion: s
            .criterion
            .as_ref()
            .and_then(|c| Criterion::parse(c.get_ref())),
        paths: s.paths.as_ref().and_then(|p| PathMode::parse(p.get_ref())),
        view: s.view.as_ref().and_then(|v| View::parse(v.get_ref())),
        plots: s.plots,
        highlight: s.highlight.iter().map(|h| h.get_ref().clone()).collect(),
        question,
        explain,
    })
}

/// A question checked: what its kind needs is there.
fn question(
    at: &At,
    q: &RawQuestion,
    names: &[String],
    lang: &Langs,
) -> Result<Question, ModelError> {
    let prompt = pick(at, &q.prompt, lang)?.clone();
    let choices = match &q.choices {
        Some(c) => pick(at, c, lang)?.clone(),
        None => Vec::new(),
    };
    let kind_at = q.kind.span().start;
    let value = |v: &Option<Spanned<String>>| -> Result<Quantity, ModelError> {
        let v = v.as_ref().ok_or_else(|| {
            at.err(
                kind_at,
                "this question needs a `value`, e.g. \"FR\" or \"FR/W\"".into(),
            )
        })?;
        quantity(v.get_ref(), names).map_err(|m| at.err(v.span().start, m))
    };
    match q.kind.get_ref().as_str() {
        "choice" => {
            let answer = q.answer.as_ref().ok_or_else(|| {
                at.err(
                    kind_at,
                    "a choice question needs `answer`, the right choice's index from 0".into(),
                )
            })?;
            if choices.len() < 2 || *answer.get_ref() >= choices.len() {
                return Err(at.err(
                    answer.span().start,
                    format!(
                        "`answer` {} is not one of the {} choices (from 0)",
                        answer.get_ref(),
                        choices.len()
                    ),
                ));
            }
            Ok(Question::Choice {
                prompt,
                choices,
                answer: *answer.get_ref(),
            })
        }
        "compare" => Ok(Question::Compare {
            prompt,
            value: value(&q.value)?,
        }),
        "number" => Ok(Question::Number {
            prompt,
            value: value(&q.value)?,
            tolerance: q.tolerance.unwrap_or(0.1).abs(),
        }),
        other => Err(at.err(
            kind_at,
            format!("question kind {other:?} is not choice, compare or number"),
        )),
    }
}
