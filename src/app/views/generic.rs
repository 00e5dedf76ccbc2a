//! The view of any model of the registry without one of its own: sliders
//! for the head angles it moves and for +Gz, its solution's table as the
//! CLI prints it, its JSON for the JS API and the JSON button, and a link.
//! It draws no 3D scene (the centre says so).

use egui::RichText;

use super::ModelView;
use crate::app::hash::fmt as num;
use crate::core::ids::Angle;
use crate::core::models::{NeckModel, Request};
use crate::scene::anatomy::Bone;
use crate::scene::{Pick, Scene, SceneStyle};

/// A model seen through the model interface alone.
pub struct GenericView {
    model: Box<dyn NeckModel>,
    pub request: Request,
    solved_for: Option<Request>,
    /// The solution's (JSON, text), or why there is none.
    pub solved: Result<(String, String), String>,
    solve_count: u64,
}

impl GenericView {
    pub fn new(model: Box<dyn NeckModel>) -> GenericView {
        let mut v = GenericView {
            model,
            request: Request::default(),
            solved_for: None,
            solved: Err("not solved yet".into()),
            solve_count: 0,
        };
        v.update();
        v
    }

    /// The angles the model moves (a range wider than a point).
    fn moving_angles(&self) -> Vec<(Angle, f64, f64)> {
        Angle::ALL
            .iter()
            .map(|&a| {
                let (lo, hi) = self.model.head_range_deg(a);
                (a, lo, hi)
            })
            .filter(|(_, lo, hi)| hi > lo)
            .collect()
    }
}

impl ModelView for GenericView {
    fn name(&self) -> &str {
        self.model.name()
    }
    fn update(&mut self) -> bool {
        if self.solved_for.as_ref() == Some(&self.request) {
            return false;
        }
        self.solved = self
            .model
            .solve(&self.request)
            .and_then(|s| Ok((s.json()?, s.text())));
        self.solved_for = Some(self.request.clone());
        self.solve_count += 1;
        true
    }
    fn solve_count(&self) -> u64 {
        self.solve_count
    }
    fn posture_panel(&mut self, ui: &mut egui::Ui) -> Vec<String> {
        ui.label(RichText::new(self.model.label()).strong());
        ui.label(RichText::new("Posture").strong());
        for (a, lo, hi) in self.moving_angles() {
            let v = &mut self.request.head_deg[a.index()];
            ui.add(
                egui::Slider::new(v, lo..=hi)
                    .text(format!("{} {}", a.symbol(), a.name()))
                    .suffix("°"),
            );
        }
        ui.separator();
        ui.label(RichText::new("Load").strong());
        let gz = &mut self.request.loads.acceleration_g.z;
        ui.add(egui::Slider::new(gz, 0.0..=9.0).text("+Gz").suffix(" G"));
        Vec::new()
    }
    fn forces_panel(&mut self, ui: &mut egui::Ui) {
        ui.label(RichText::new("Forces").strong());
        match &self.solved {
            Ok((_, text)) => {
                ui.label(RichText::new(text).monospace());
            }
            Err(e) => {
                ui.colored_label(crate::app::palette::WARNING, e);
            }
        }
    }
    fn plot_open(&mut self) -> Option<&mut bool> {
        None
    }
    fn plot_panel(&mut self, _: &mut egui::Ui) {}
    fn ask_csv(&mut self) -> bool {
        false
    }
    fn take_csv(&mut self) -> Option<(String, String)> {
        None
    }
    fn draws_scene(&self) -> bool {
        false
    }
    fn has_scene(&self) -> bool {
        false
    }
    fn scene(&self, _: SceneStyle, _: Option<Pick>) -> Option<Scene> {
        None
    }
    fn describe(&self, _: Pick, _: &[Bone]) -> String {
        String::new()
    }
    fn shot_name(&self) -> String {
        let [b, a, g] = self.request.head_deg.map(|v| v.round() as i64);
        format!(
            "neckload-{}-b{b}-a{a}-g{g}.png",
            self.name().replace(':', "-")
        )
    }
    fn json(&self) -> String {
        match &self.solved {
            Ok((json, _)) => json.clone(),
            Err(e) => serde_json::json!({
                "schema": crate::core::report::JSON_SCHEMA, "model": self.name(),
                "status": "error", "message": e,
            })
            .to_string(),
        }
    }
    fn link_parts(&self) -> Vec<String> {
        let mut parts = Vec::new();
        for (a, v) in Angle::ALL.iter().zip(self.request.head_deg) {
            if v != 0.0 {
                parts.push(format!("{}={}", a.name(), num(v)));
            }
        }
        let gz = self.request.loads.acceleration_g.z;
        if gz != 1.0 {
            parts.push(format!("gz={}", num(gz)));
        }
        parts
    }
    fn apply_link(&mut self, parts: &[(&str, &str)]) -> Vec<String> {
        let mut notices = Vec::new();
        self.request = Request::default();
        let mut head = [0.0; 3];
        for (key, value) in parts {
            let Some(v) = value.parse::<f64>().ok().filter(|v| v.is_finite()) else {
                notices.push(format!("{key}={value} is not a number: ignored"));
                continue;
            };
            match Angle::ALL.iter().find(|a| a.name() == *key) {
                Some(a) => head[a.index()] = v,
                None if *key == "gz" => self.request.loads.acceleration_g.z = v.clamp(0.0, 9.0),
                None => notices.push(format!(
                    "{key} is not a setting of {}: ignored (it takes beta, alpha, gamma and gz)",
                    self.name()
                )),
            }
        }
        notices.extend(self.set_head_deg(head));
        notices
    }
    fn set_head_deg(&mut self, deg: [f64; 3]) -> Vec<String> {
        let mut notices = Vec::new();
        for (a, v) in Angle::ALL.iter().zip(deg) {
            if !v.is_finite() {
                notices.push(format!("{} = {v} is not a number: ignored", a.symbol()));
                continue;
            }
            let (lo, hi) = self.model.head_range_deg(*a);
            let c = v.clamp(lo, hi);
            if c != v {
                notices.push(format!(
                    "{} = {v}° is outside {lo:.1}° … {hi:.1}° for {}: set to {c:.1}°",
                    a.symbol(),
                    self.name()
                ));
            }
            self.request.head_deg[a.index()] = c;
        }
        self.update();
        notices
    }
    fn set_coordinate_deg(&mut self, _: &str, _: f64) -> bool {
        false
    }
    fn as_any(&self) -> &dyn std::any::Any {
        self
    }
    fn as_any_mut(&mut self) -> &mut dyn std::any::Any {
        self
    }
}
