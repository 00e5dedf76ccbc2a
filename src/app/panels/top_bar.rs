//! The top bar: views, layers, the plot and sensitivity toggles, exports and the notice line.

use egui::{Color32, RichText};

use crate::app::widgets::view_hint;
use crate::app::NeckloadApp;
use crate::scene::{Camera, View};

impl NeckloadApp {
    pub(in crate::app) fn top_bar(&mut self, ui: &mut egui::Ui) {
        egui::Panel::top("top").show(ui, |ui| {
            ui.horizontal_wrapped(|ui| {
                ui.heading(RichText::new("neckload").strong());
                ui.label("forces in the neck (Snijders et al. 1991)")
                    .on_hover_text("the static model of the head and cervical spine of Snijders, Hoek van Dijke and Roosch (1991). Bone shapes: the HYOID 1.2 model of Mortensen, Vasavada and Merryweather, PLOS ONE 13(6): e0199912 (2018), credit Jonathan Mortensen, University of Utah, MIT licence (assets/bones/LICENSE-hyoid12); its muscles and mechanics are on the command line (--model-name hyoid12).");
                ui.separator();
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
                ui.separator();
                ui.toggle_value(&mut self.plots.open, "plots")
                    .on_hover_text("the paper's Figs. 7, 8 and 10: forces against β, γ and α");
                ui.toggle_value(&mut self.study.open, "sensitivity")
                    .on_hover_text("the paper's §4: every parameter ±10 %");
                ui.toggle_value(&mut self.strength.open, "strength")
                    .on_hover_text("the largest moment the neck can exert on the head, per direction, against measured values");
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
                    self.export_json();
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
                ui.horizontal(|ui| {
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
