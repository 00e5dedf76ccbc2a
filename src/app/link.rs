//! The link (URL hash) of whichever model is shown, both ways, and the
//! actions the JS API shares with the buttons for both models.
//!
//! The paper's model: [`super::hash`]. HYOID 1.2:
//! `#model=hyoid12&beta=20&alpha=0&gamma=10&gz=3&helmet=1.5&helmet_at=60,0,200&passive=1&plots=1`, or, after a
//! coordinate was set on its own, the six coordinates
//! `#model=hyoid12&pitch2=10&roll2=0&yaw2=0&pitch1=5&roll1=0&yaw1=0`.

use super::compare::{compare_value, parse_compare, Pinned};
use super::hash::{fmt as num, parse_hash, to_hash};
use super::NeckloadApp;

impl NeckloadApp {
    /// Applies a link: `model=hyoid12` shows HYOID 1.2 and reads its
    /// settings; without it the paper's model is shown and reads its own.
    ///
    /// Behavior: a value that is not a finite number, or a key the model
    /// does not take, is ignored and named in the notice; a value outside
    /// its range is clamped (and named).
    pub fn apply_link(&mut self, hash: &str) {
        let hash = hash.trim_start_matches('#');
        let parts: Vec<(&str, &str)> = hash
            .split('&')
            .filter(|p| !p.is_empty())
            .map(|p| p.split_once('=').unwrap_or((p, "")))
            .collect();
        let mut notices = Vec::new();
        // Settings of the window, whatever it shows: the zoom and an animation.
        type Parts<'a> = Vec<(&'a str, &'a str)>;
        let (general, parts): (Parts, Parts) = parts
            .into_iter()
            .partition(|(k, _)| matches!(*k, "zoom" | "play" | "lang"));
        let lang_given = general.iter().any(|(k, _)| *k == "lang");
        self.window_settings(&general, &mut notices);
        if let Some((_, id)) = parts.iter().find(|(k, _)| *k == "lesson") {
            let step = parts
                .iter()
                .find(|(k, _)| *k == "step")
                .and_then(|(_, v)| v.parse::<usize>().ok())
                .unwrap_or(1);
            if let Err(e) = self.start_lesson(id, step) {
                notices.push(e);
            }
            if let (Some(run), Some(want)) = (&self.lesson, &self.lang) {
                if run.lesson.lang != *want && lang_given {
                    notices.push(format!(
                        "lang={want}: this lesson is in {}; shown in {}",
                        run.lesson.languages().join(", "),
                        super::lesson::language_name(&run.lesson.lang)
                    ));
                }
            }
            if !notices.is_empty() {
                self.notice = Some(notices.join("; "));
            }
            return;
        }
        if self.lesson.is_some() {
            self.leave_lesson();
        }
        let name = parts
            .iter()
            .find(|(k, _)| *k == "model")
            .map_or(super::SNIJDERS1991, |(_, v)| *v);
        if let Err(e) = self.set_model(name) {
            notices.push(self.unknown_model(name, e));
        }
        let rest: Vec<(&str, &str)> = parts
            .iter()
            .copied()
            .filter(|(k, _)| *k != "model")
            .collect();
        match self.shown_view_mut() {
            Some(v) => {
                notices.extend(v.apply_link(&rest));
                self.view.mark_dirty();
            }
            None => notices.extend(self.apply_paper_link(&parts)),
        }
        if !notices.is_empty() {
            self.notice = Some(notices.join("; "));
        }
    }

    /// The paper's model's part of a link (and compare mode's A); the
    /// notices.
    fn apply_paper_link(&mut self, parts: &[(&str, &str)]) -> Vec<String> {
        let mut notices = Vec::new();
        let rest: Vec<String> = parts
            .iter()
            .filter(|(k, _)| *k != "model" && *k != "compare")
            .map(|(k, v)| format!("{k}={v}"))
            .collect();
        let (st, n) = parse_hash(&self.model, &rest.join("&"));
        super::hash::apply(&st, &mut self.inputs, &mut self.plots.open);
        notices.extend(n);
        // A link sets the whole state: compare mode only if it has A.
        self.compare = None;
        if let Some((_, v)) = parts.iter().find(|(k, _)| *k == "compare") {
            let (a, n) = parse_compare(&self.model, &self.default_inputs, v);
            self.compare = Some(Pinned::new(&self.model, a));
            notices.extend(n);
        }
        self.view.mark_dirty();
        notices
    }

    /// The link of what is shown now (what [`Self::apply_link`] reads),
    /// with the zoom and the animation.
    pub fn link(&self) -> String {
        let mut link = self.model_link();
        let mut extra = Vec::new();
        if (self.zoom - 1.0).abs() > 0.01 {
            extra.push(format!("zoom={}", num(f64::from(self.zoom))));
        }
        if let Some(p) = self.play {
            extra.push(format!("play={}", p.what.name()));
        }
        if !extra.is_empty() {
            if link.len() > 1 {
                link.push('&');
            } else if link.is_empty() {
                link.push('#');
            }
            link += &extra.join("&");
        }
        link
    }

    /// A link's settings of the window, whatever it shows: the zoom, an
    /// animation, the language a lesson opens in.
    fn window_settings(&mut self, general: &[(&str, &str)], notices: &mut Vec<String>) {
        self.play = None;
        for &(k, v) in general {
            match k {
                // The language a lesson opens in (where its file has it).
                "lang" => self.lang = Some(v.to_lowercase()),
                "zoom" => match v.parse::<f32>() {
                    Ok(z) if z.is_finite() && (0.5..=3.0).contains(&z) => {
                        self.zoom_wanted = Some(z)
                    }
                    _ => notices.push(format!("zoom={v} is not a zoom from 0.5 to 3: ignored")),
                },
                _ => match super::play::Played::parse(v) {
                    Some(p) => self.start_play(p),
                    None => {
                        notices.push(format!("play={v} is not beta, alpha, gamma or gz: ignored"))
                    }
                },
            }
        }
    }

    /// The link of the model shown, its lesson or its settings.
    fn model_link(&self) -> String {
        if let Some(run) = &self.lesson {
            let lang = match run.lesson.lang.as_str() {
                super::lesson::DEFAULT_LANG => String::new(),
                l => format!("&lang={l}"),
            };
            return format!("#lesson={}&step={}{lang}", run.lesson.id, run.step + 1);
        }
        let Some(v) = self.shown_view() else {
            let mut link = to_hash(&self.inputs, &self.default_inputs, self.plots.open);
            if let Some(p) = &self.compare {
                link += &format!(
                    "&compare={}",
                    compare_value(&p.inputs, &self.default_inputs)
                );
            }
            return link;
        };
        let mut parts = vec![format!("model={}", v.name())];
        parts.extend(v.link_parts());
        format!("#{}", parts.join("&"))
    }

    /// The notice for a link's `model=` the app cannot show: a file opened
    /// from disk (open it again), or a name the registry does not hold.
    fn unknown_model(&self, name: &str, error: String) -> String {
        match name.strip_prefix("file:") {
            Some(file) => format!("model={name} is a model file opened from disk: a link cannot carry it; open {file} again (the model shown stays)"),
            None if self.registry.entry(name).is_none() => format!(
                "model={name} is not a built-in model: use {}",
                self.registry.names().join(", ")
            ),
            None => format!("cannot show model={name}: {error}"),
        }
    }

    /// Sets β, α, γ (degrees) of the model shown, clamped to its ranges.
    pub fn set_head_deg(&mut self, beta: f64, alpha: f64, gamma: f64) {
        match self.shown_view_mut() {
            Some(v) => {
                let notes = v.set_head_deg([beta, alpha, gamma]);
                if !notes.is_empty() {
                    self.notice = Some(notes.join("; "));
                }
                self.view.mark_dirty();
            }
            None => {
                self.set_pose_deg(beta, alpha, gamma);
                self.update_solution();
            }
        }
    }

    /// Sets coordinate `name` of the model shown (HYOID's `pitch1`, …) to
    /// `deg`, clamped to its range.
    ///
    /// Returns: false if the model shown has no coordinate of that name
    /// (the 1991 model has none) or the value is not a number.
    pub fn set_coordinate_deg(&mut self, name: &str, deg: f64) -> bool {
        let set = self
            .shown_view_mut()
            .is_some_and(|v| v.set_coordinate_deg(name, deg));
        if set {
            self.view.mark_dirty();
        }
        set
    }

    /// The solution of the model shown as JSON (`neckload solve --json`).
    pub fn shown_json(&self) -> String {
        match self.shown_view() {
            Some(v) => v.json(),
            None => self.solution_json(),
        }
    }

    /// Saves the shown model's solution as JSON, as the JSON button.
    pub fn export_shown_json(&mut self) {
        match self.shown_view() {
            Some(_) => self.export_view_json(),
            None => self.export_json(),
        }
    }

    /// Saves the shown view's plot CSV, if its plot asked for it.
    pub fn save_view_csv(&mut self) {
        let Some((name, text)) = self.shown_view_mut().and_then(|v| v.take_csv()) else {
            return;
        };
        self.notice = Some(
            match self.exports.save(&name, text.as_bytes(), "text/csv") {
                Ok(m) => format!("sweep {m}"),
                Err(e) => format!("CSV export failed: {e}"),
            },
        );
    }
}
