//! The link (URL hash) of whichever model is shown, both ways, and the
//! actions the JS API shares with the buttons for both models.
//!
//! The paper's model: [`super::hash`]. HYOID 1.2:
//! `#model=hyoid12&beta=20&alpha=0&gamma=10&gz=3&helmet=1.5&helmet_at=60,0,200&passive=1&plots=1`, or, after a
//! coordinate was set on its own, the six coordinates
//! `#model=hyoid12&pitch2=10&roll2=0&yaw2=0&pitch1=5&roll1=0&yaw1=0`.

use super::compare::{compare_value, parse_compare, Pinned};
use super::hash::{fmt as num, parse_hash, to_hash};
use super::{ModelChoice, NeckloadApp};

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
            .partition(|(k, _)| *k == "zoom" || *k == "play");
        self.play = None;
        for (k, v) in general {
            match k {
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
        if let Some((_, id)) = parts.iter().find(|(k, _)| *k == "lesson") {
            let step = parts
                .iter()
                .find(|(k, _)| *k == "step")
                .and_then(|(_, v)| v.parse::<usize>().ok())
                .unwrap_or(1);
            if let Err(e) = self.start_lesson(id, step) {
                notices.push(e);
            }
            if !notices.is_empty() {
                self.notice = Some(notices.join("; "));
            }
            return;
        }
        if self.lesson.is_some() {
            self.leave_lesson();
        }
        let choice = match parts.iter().find(|(k, _)| *k == "model") {
            Some((_, v)) => ModelChoice::parse(v).unwrap_or_else(|| {
                notices.push(format!(
                    "model={v} is not a built-in model: use snijders1991 or hyoid12"
                ));
                self.model_choice
            }),
            None => ModelChoice::Snijders1991,
        };
        if let Err(e) = self.set_model(choice) {
            notices.push(e);
        }
        if choice == ModelChoice::Hyoid12 {
            notices.extend(self.apply_chain_link(&parts));
        } else {
            notices.extend(self.apply_paper_link(&parts));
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

    /// HYOID's part of a link; the notices.
    fn apply_chain_link(&mut self, parts: &[(&str, &str)]) -> Vec<String> {
        let mut notices = Vec::new();
        let Some(c) = self.chain.as_mut() else {
            return notices;
        };
        // A link leaves out what equals the defaults.
        c.loads = Default::default();
        c.criterion = Default::default();
        c.helmet_kg = 0.0;
        c.helmet_at_mm = super::chain::default_helmet_at_mm(&c.model);
        c.plot.open = false;
        let mut head = [0.0; 3];
        let mut coords: Vec<(usize, f64)> = Vec::new();
        for (key, value) in parts.iter().filter(|(k, _)| *k != "model") {
            if text_setting(c, key, value, &mut notices) {
                continue;
            }
            let Ok(v) = value.parse::<f64>().map_err(|_| ()).and_then(|v: f64| {
                if v.is_finite() {
                    Ok(v)
                } else {
                    Err(())
                }
            }) else {
                notices.push(format!("{key}={value} is not a number: ignored"));
                continue;
            };
            match *key {
                "beta" => head[0] = v,
                "alpha" => head[1] = v,
                "gamma" => head[2] = v,
                "gx" => c.loads.acceleration_g.x = v.clamp(-9.0, 9.0),
                "gy" => c.loads.acceleration_g.y = v.clamp(-9.0, 9.0),
                "gz" => c.loads.acceleration_g.z = v.clamp(0.0, 9.0),
                "helmet" => c.helmet_kg = v.clamp(0.0, 2.0),
                "passive" => c.loads.passive_fibres = v != 0.0,
                "plots" => c.plot.open = v != 0.0,
                k => match c.model.coordinate(k) {
                    Some(i) => coords.push((i, v)),
                    None => notices.push(format!("{key} is not a setting of HYOID 1.2: ignored (it takes beta, alpha, gamma, gx, gy, gz, helmet, helmet_at, passive, fibre_force, criterion, plots and its coordinates)")),
                },
            }
        }
        notices.extend(c.set_head_deg(head));
        for (i, v) in coords {
            let (lo, hi) = c.coordinate_range_deg(i);
            let name = &c.model.coordinates[i].name;
            if v < lo || v > hi {
                notices.push(format!(
                    "{name} = {v}° is outside {lo:.1}° … {hi:.1}°: clamped"
                ));
            }
            c.q_deg[i] = v.clamp(lo, hi);
            c.moved_alone = true;
        }
        c.loads.helmet = (c.helmet_kg > 0.0).then(|| crate::core::chain::statics::ChainHelmet {
            mass_kg: c.helmet_kg,
            com_mm: glam::DVec3::from_array(c.helmet_at_mm),
        });
        c.update();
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

    /// The link of the model shown, its lesson or its settings.
    fn model_link(&self) -> String {
        if let Some(run) = &self.lesson {
            return format!("#lesson={}&step={}", run.lesson.id, run.step + 1);
        }
        let Some(c) = self.active_chain() else {
            let mut link = to_hash(&self.inputs, &self.default_inputs, self.plots.open);
            if let Some(p) = &self.compare {
                link += &format!(
                    "&compare={}",
                    compare_value(&p.inputs, &self.default_inputs)
                );
            }
            return link;
        };
        let mut parts = vec!["model=hyoid12".to_string()];
        if c.moved_alone {
            for (co, q) in c.model.coordinates.iter().zip(&c.q_deg) {
                parts.push(format!("{}={}", co.name, num(*q)));
            }
        } else {
            for (k, v) in ["beta", "alpha", "gamma"].iter().zip(c.head_deg) {
                if v != 0.0 {
                    parts.push(format!("{k}={}", num(v)));
                }
            }
        }
        let a = c.loads.acceleration_g;
        for (k, v, default) in [("gx", a.x, 0.0), ("gy", a.y, 0.0), ("gz", a.z, 1.0)] {
            if v != default {
                parts.push(format!("{k}={}", num(v)));
            }
        }
        if c.helmet_kg > 0.0 {
            parts.push(format!("helmet={}", num(c.helmet_kg)));
            if c.helmet_at_mm != super::chain::default_helmet_at_mm(&c.model) {
                let [x, y, z] = c.helmet_at_mm.map(num);
                parts.push(format!("helmet_at={x},{y},{z}"));
            }
        }
        if c.loads.passive_fibres {
            parts.push("passive=1".into());
        }
        if c.loads.fibre_force != Default::default() {
            parts.push(format!("fibre_force={}", c.loads.fibre_force.name()));
        }
        if c.criterion != Default::default() {
            parts.push(format!("criterion={}", c.criterion.name()));
        }
        if c.plot.open {
            parts.push("plots=1".into());
        }
        format!("#{}", parts.join("&"))
    }

    /// Sets β, α, γ (degrees) of the model shown, clamped to its ranges.
    pub fn set_head_deg(&mut self, beta: f64, alpha: f64, gamma: f64) {
        match self
            .chain
            .as_mut()
            .filter(|_| self.model_choice == ModelChoice::Hyoid12)
        {
            Some(c) => {
                let notes = c.set_head_deg([beta, alpha, gamma]);
                c.update();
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

    /// HYOID 1.2: sets coordinate `name` to `deg`, clamped to its range.
    ///
    /// Returns: false if HYOID is not shown, the name is not one of its
    /// coordinates or the value is not a number.
    pub fn set_coordinate_deg(&mut self, name: &str, deg: f64) -> bool {
        let Some(c) = self
            .chain
            .as_mut()
            .filter(|_| self.model_choice == ModelChoice::Hyoid12)
        else {
            return false;
        };
        let Some(k) = c.model.coordinate(name) else {
            return false;
        };
        if !deg.is_finite() {
            return false;
        }
        let (lo, hi) = c.coordinate_range_deg(k);
        c.q_deg[k] = deg.clamp(lo, hi);
        c.moved_alone = true;
        c.update();
        self.view.mark_dirty();
        true
    }

    /// The solution of the model shown as JSON (`neckload solve --json`).
    pub fn shown_json(&self) -> String {
        match self.active_chain() {
            Some(c) => c.json(),
            None => self.solution_json(),
        }
    }

    /// Saves the shown model's solution as JSON, as the JSON button.
    pub fn export_shown_json(&mut self) {
        match self.active_chain() {
            Some(_) => self.export_chain_json(),
            None => self.export_json(),
        }
    }

    /// Saves HYOID's current sweep as CSV, as the plot's CSV button.
    pub fn export_chain_csv(&mut self) {
        let Some(c) = self
            .chain
            .as_mut()
            .filter(|_| self.model_choice == ModelChoice::Hyoid12)
        else {
            return;
        };
        c.plot.csv_wanted = false;
        let text = c.sweep_csv();
        let name = format!("neckload-hyoid12-sweep-{}.csv", c.swept_name());
        self.notice = Some(
            match self.exports.save(&name, text.as_bytes(), "text/csv") {
                Ok(m) => format!("sweep {m}"),
                Err(e) => format!("CSV export failed: {e}"),
            },
        );
    }
}

/// A HYOID link setting whose value is text (`criterion`, `fibre_force`,
/// `helmet_at`): applied, or a notice; false for any other key.
fn text_setting(
    c: &mut super::chain::ChainState,
    key: &str,
    value: &str,
    notices: &mut Vec<String>,
) -> bool {
    if key == "criterion" {
        use crate::core::chain::criterion::ChainCriterion;
        match ChainCriterion::parse(value) {
            Some(cr) => c.criterion = cr,
            None => notices.push(format!(
                "criterion={value} is not one of HYOID's: use {}",
                ChainCriterion::ALL.map(|c| c.name()).join(", ")
            )),
        }
        return true;
    }
    if key == "fibre_force" {
        use crate::core::chain::statics::FibreForce;
        match FibreForce::parse(value) {
            Some(f) => c.loads.fibre_force = f,
            None => notices.push(format!(
                "fibre_force={value} is not one of {}: ignored",
                FibreForce::ALL.map(|f| f.name()).join(", ")
            )),
        }
        return true;
    }
    if key == "helmet_at" {
        match crate::core::ids::parse_vec3(value).filter(|v| v.is_finite()) {
            Some(v) => c.helmet_at_mm = v.to_array(),
            None => notices.push(format!(
                "helmet_at={value} is not three numbers x,y,z in mm: ignored"
            )),
        }
        return true;
    }
    false
}
