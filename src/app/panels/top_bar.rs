//! The top bar: views, layers, the plot and sensitivity toggles, exports and the notice line.

use egui::{Color32, RichText};

use crate::app::widgets::view_hint;
use crate::app::NeckloadApp;
use crate::scene::{Camera, View};

/// The credit for HYOID 1.2, on hover of the model's name.
const HYOID_CREDIT: &str = "HYOID 1.2: Mortensen, Vasavada and Merryweather, PLOS ONE 13(6): e0199912 (2018), credit Jonathan Mortensen, University of Utah; MIT licence (assets/models/LICENSE-hyoid12). Imported from its OpenSim file by `neckload import-osim` and checked against OpenSim 4.6 (docs/validation.md §HYOID).";

/// The width the top bar needs with the views and layers unfolded, points.
const TOP_BAR_UNFOLDED_PT: f32 = 1500.0;

impl NeckloadApp {
    /// The model switch: every model of the registry, with its credit.
    fn model_switch(&mut self, ui: &mut egui::Ui) {
        let shown = self.shown_name().to_string();
        let mut choice = shown.clone();
        let entries: Vec<(String, String)> = self
            .registry
            .entries()
            .iter()
            .map(|e| (e.name.clone(), e.label.clone()))
            .collect();
        // A model opened from a file is in the switch while it is shown.
        let label_of = |name: &str| {
            entries
                .iter()
                .find(|(n, _)| n == name)
                .map_or_else(|| name.to_string(), |(_, l)| l.clone())
        };
        egui::ComboBox::from_id_salt("model switch")
            .selected_text(label_of(&shown))
            .width(190.0)
            .show_ui(ui, |ui| {
                for (name, label) in &entries {
                    ui.selectable_value(&mut choice, name.clone(), label);
                }
            })
            .response
            .on_hover_text(match shown.as_str() {
                crate::app::SNIJDERS1991 => format!("the static model of the head and cervical spine of Snijders, Hoek van Dijke and Roosch (1991): 14 lines of action, solved body by body. Bone shapes from {HYOID_CREDIT}"),
                "hyoid12" => format!("72 muscles, solved as OpenSim's static optimisation. {HYOID_CREDIT}"),
                other => format!("the model {other}, through neckload's model interface (ARCHITECTURE.md §Models)"),
            });
        if choice != shown {
            if let Err(e) = self.set_model(&choice) {
                self.notice = Some(format!("cannot show {}: {e}", label_of(&choice)));
            }
        }
    }

    /// The standard views, reset, and the muscle and force layers.
    fn view_controls(&mut self, ui: &mut egui::Ui) {
        for v in View::ALL {
            if ui.button(v.name()).on_hover_text(view_hint(v)).clicked() {
                self.camera = Camera::preset(v);
                self.view.mark_dirty();
            }
        }
        if ui.button("reset view").clicked() {
            self.camera = Camera::preset(View::Oblique);
            self.view.mark_dirty();
        }
        ui.separator();
        let before = self.style;
        ui.checkbox(&mut self.style.show_muscles, "muscles");
        ui.checkbox(&mut self.style.show_forces, "joint forces");
        if before != self.style {
            self.view.mark_dirty();
        }
    }

    /// The status bar's line: the zoom, then `text`.
    pub(in crate::app) fn status_line(&mut self, ui: &mut egui::Ui, text: String) {
        ui.horizontal(|ui| {
            self.zoom_control(ui);
            ui.label(RichText::new(text).small());
        });
    }

    /// The zoom of the whole window, for the status bar.
    fn zoom_control(&mut self, ui: &mut egui::Ui) {
        let mut pct = (self.zoom * 100.0).round();
        let resp = ui
            .add(egui::DragValue::new(&mut pct).range(50.0..=300.0).speed(1.0).suffix(" %").prefix("zoom "))
            .on_hover_text("the size of the whole window's text and controls (also Ctrl + and Ctrl −); 150 % suits a projector");
        if resp.changed() {
            self.zoom_wanted = Some(pct / 100.0);
        }
    }

    /// The lessons: one click opens the list, one more starts one.
    fn lessons_menu(&mut self, ui: &mut egui::Ui) {
        let mut start = None;
        ui.menu_button(egui::RichText::new("Lessons").strong(), |ui| {
            // Each in the preferred language where its file has it.
            let lang = self.lang.clone().unwrap_or_default();
            let lessons: Vec<(String, String, String)> = self
                .lessons()
                .iter()
                .map(|l| {
                    let l = l.in_language(&lang).unwrap_or_else(|| l.clone());
                    (l.id, l.title, l.goal)
                })
                .collect();
            if self.shown_view().is_some() {
                ui.label(
                    egui::RichText::new(format!(
                        "{}: starting one shows it",
                        crate::app::views::NO_LESSONS
                    ))
                    .small(),
                );
            }
            for (id, title, goal) in lessons {
                if ui.button(title).on_hover_text(goal).clicked() {
                    start = Some(id);
                    ui.close();
                }
            }
            ui.separator();
            self.lesson_file_ui(ui);
        })
        .response
        .on_hover_text("guided lessons: predict, then see what the model says");
        if let Some(id) = start {
            if let Err(e) = self.start_lesson(&id, 1) {
                self.notice = Some(e);
            }
        }
    }

    /// The Lessons menu's way to a teacher's own lesson file: a path to
    /// open natively; in the browser, dropping the file on the page.
    fn lesson_file_ui(&mut self, ui: &mut egui::Ui) {
        #[cfg(not(target_arch = "wasm32"))]
        {
            ui.label("your own lesson file (TOML, docs/lessons.md):");
            let mut open = false;
            ui.horizontal(|ui| {
                let edit = ui.add(
                    egui::TextEdit::singleline(&mut self.lesson_path)
                        .hint_text("path/to/lesson.toml")
                        .desired_width(220.0),
                );
                open = ui.button("open").clicked()
                    || (edit.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)));
            });
            if open && !self.lesson_path.trim().is_empty() {
                let path = std::path::PathBuf::from(self.lesson_path.trim());
                if self.open_lesson_file(&path) {
                    ui.close();
                }
            }
            ui.label(egui::RichText::new("or drop the file on the window").small());
        }
        #[cfg(target_arch = "wasm32")]
        ui.label("your own lesson: drop its TOML file on the page (docs/lessons.md)");
    }

    /// The plot, sensitivity and strength toggles (HYOID: the plots only).
    fn window_toggles(&mut self, ui: &mut egui::Ui) {
        if let Some(v) = self.shown_view_mut() {
            if let Some(open) = v.plot_open() {
                ui.toggle_value(open, "plots").on_hover_text(
                    "muscle group totals and joint reactions against β, α, γ or one coordinate",
                );
            }
            return;
        }
        ui.toggle_value(&mut self.plots.open, "plots")
            .on_hover_text("the paper's Figs. 7, 8 and 10: forces against β, γ and α");
        ui.toggle_value(&mut self.study.open, "sensitivity")
            .on_hover_text("the paper's §4: every parameter ±10 %");
        ui.toggle_value(&mut self.strength.open, "strength")
            .on_hover_text("the largest moment the neck can exert on the head, per direction, against measured values");
    }

    pub(in crate::app) fn top_bar(&mut self, ui: &mut egui::Ui) {
        egui::Panel::top("top").show(ui, |ui| {
            ui.horizontal_wrapped(|ui| {
                ui.heading(RichText::new("neckload").strong());
                self.model_switch(ui);
                self.lessons_menu(ui);
                ui.separator();
                // Where the bar would not fit on one line, the views and
                // layers fold into a menu.
                if ui.ctx().content_rect().width() < TOP_BAR_UNFOLDED_PT {
                    ui.menu_button("view", |ui| self.view_controls(ui));
                } else {
                    self.view_controls(ui);
                }
                ui.separator();
                self.window_toggles(ui);
                ui.separator();
                if ui
                    .button("screenshot")
                    .on_hover_text("save the 3D view as a PNG")
                    .clicked()
                {
                    self.view.request_screenshot();
                }
                if ui
                    .button("JSON")
                    .on_hover_text("save the current solution as JSON (docs/json.md)")
                    .clicked()
                {
                    self.export_shown_json();
                }
            });
            if let Some(r) = self.view.take_screenshot() {
                self.notice = Some(
                    match r.and_then(|(name, png)| self.exports.save(&name, &png, "image/png")) {
                        Ok(m) => format!("screenshot {m}"),
                        Err(e) => format!("screenshot failed: {e}"),
                    },
                );
            }
            if let Some(n) = self.notice.clone() {
                // Wrapped: a long notice (a lesson file's error) stays on
                // a phone's screen.
                ui.horizontal_wrapped(|ui| {
                    ui.label(
                        RichText::new(format!("Note: {n}")).color(Color32::from_rgb(255, 210, 120)),
                    );
                    if ui.small_button("dismiss").clicked() {
                        self.notice = None;
                    }
                });
            }
        });
    }
}
