//! The model panel: load-sharing criterion, muscle stress, lines of action and the wrap surfaces.

use egui::RichText;

use crate::app::NeckloadApp;
use crate::core::capacity::Stress;
use crate::core::wrap::PathMode;
use crate::core::Criterion;

impl NeckloadApp {
    pub(in crate::app) fn model_panel(&mut self, ui: &mut egui::Ui) {
        ui.heading("Model");
        ui.label(RichText::new("Load sharing (criterion)").strong());
        egui::ComboBox::from_id_salt("criterion")
            .selected_text(self.inputs.options.criterion.label())
            .width(200.0)
            .show_ui(ui, |ui| {
                for c in Criterion::ALL {
                    ui.selectable_value(&mut self.inputs.options.criterion, c, c.label())
                        .on_hover_text(c.description());
                }
            })
            .response
            .on_hover_text(self.inputs.options.criterion.description());
        ui.separator();
        ui.horizontal(|ui| {
            ui.label(RichText::new("Muscle stress").strong());
            for st in Stress::ALL {
                ui.selectable_value(&mut self.inputs.options.stress, st, st.short_label())
                    .on_hover_text(format!("{}: maximum stress × cross-section (003 Table B3) × force–length = capacity; bars show the % used", st.label()));
            }
        });
        ui.checkbox(&mut self.inputs.options.bounded, "muscles within capacity")
            .on_hover_text("capacity-bounded: every criterion keeps each muscle between 0 and its capacity; a body that cannot be balanced so is shown without a solution (docs/model.md §Validity)");
        ui.horizontal(|ui| {
            ui.label(RichText::new("Muscle curve").strong());
            for c in crate::core::options::ForceLength::ALL {
                ui.selectable_value(&mut self.inputs.options.force_length, c, c.short_label())
                    .on_hover_text(c.description());
            }
        });
        if !self.model.surfaces.is_empty() {
            ui.horizontal(|ui| {
                ui.label(RichText::new("Lines of action").strong());
                for mode in PathMode::ALL {
                    ui.selectable_value(&mut self.inputs.options.paths, mode, mode.name())
                        .on_hover_text(match mode {
                            PathMode::Paper => "straight lines, as in the paper",
                            PathMode::Wrapped => "muscles wrap over the wrap surfaces (shortest paths on their own side)",
                        });
                }
            });
            let before = self.style;
            ui.checkbox(&mut self.style.show_surfaces, "show wrap surfaces and tangent points")
                .on_hover_text("the translucent column, C2 body and occiput; blue dots where a muscle meets and leaves them");
            if before != self.style {
                self.view.mark_dirty();
            }
        }
    }
}
