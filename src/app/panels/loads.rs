//! The load panel: head weight, acceleration, the pilot preset, the helmet and the segment weights.

use egui::RichText;

use crate::app::inputs::Pilot;
use crate::app::widgets::xyz_drag;
use crate::app::NeckloadApp;

impl NeckloadApp {
    pub(in crate::app) fn load_panel(&mut self, ui: &mut egui::Ui) {
        ui.heading("Load");
        egui::Grid::new("loads").num_columns(2).show(ui, |ui| {
            ui.label("head weight");
            ui.add(
                egui::DragValue::new(&mut self.inputs.head_weight_n)
                    .range(0.0..=500.0)
                    .speed(0.5)
                    .suffix(" N"),
            );
            ui.end_row();
            ui.label("acceleration, G");
            xyz_drag(ui, &mut self.inputs.g, 20.0, 0.05);
            ui.end_row();
        });
        self.pilot_rows(ui);
        ui.checkbox(&mut self.inputs.helmet_on, "helmet");
        ui.add_enabled_ui(self.inputs.helmet_on, |ui| {
            egui::Grid::new("helmet").num_columns(2).show(ui, |ui| {
                ui.label("mass");
                ui.add(
                    egui::DragValue::new(&mut self.inputs.helmet_mass_kg)
                        .range(0.0..=20.0)
                        .speed(0.05)
                        .suffix(" kg"),
                );
                ui.end_row();
                ui.label("centre of mass, mm");
                xyz_drag(ui, &mut self.inputs.helmet_com_mm, 500.0, 0.5);
                ui.end_row();
            });
        });
        ui.checkbox(&mut self.inputs.segment_weights, "weights of C1–C7")
            .on_hover_text(
                "001 Table 4.1: 0.22–0.25 kg each, on the lower steps; the paper leaves them out",
            );
        if ui.button("reset loads").clicked() {
            self.inputs = self.inputs.with_default_loads(&self.model);
            self.pilot = Pilot {
                gz: 1.0,
                helmet_kg: 0.0,
                forward_mm: self.pilot.forward_mm,
            };
        }
    }

    /// The pilot preset: +Gz, helmet mass and how far forward of TC its
    /// centre of mass lies.
    fn pilot_rows(&mut self, ui: &mut egui::Ui) {
        ui.label(RichText::new("Pilot").strong())
            .on_hover_text("a pilot under +Gz with a helmet whose centre of mass lies forward of TC (the paper's F-16 case)");
        // The sliders show the loads as they are (set here or elsewhere).
        let g = self.inputs.g;
        let pure_gz = g[0] == 0.0 && g[1] == 0.0 && (1.0..=9.0).contains(&g[2]);
        if pure_gz {
            self.pilot.gz = g[2];
        } else {
            ui.label(
                RichText::new("the acceleration above is not a +Gz of 1…9; moving +Gz sets it")
                    .small()
                    .italics(),
            );
        }
        self.pilot.helmet_kg = if self.inputs.helmet_on {
            self.inputs.helmet_mass_kg.clamp(0.0, 2.0)
        } else {
            0.0
        };
        let before = self.pilot;
        egui::Grid::new("pilot").num_columns(2).show(ui, |ui| {
            let l = ui.label("+Gz");
            ui.add(egui::Slider::new(&mut self.pilot.gz, 1.0..=9.0).suffix(" G"))
                .labelled_by(l.id);
            ui.end_row();
            let l = ui.label("helmet");
            ui.add(egui::Slider::new(&mut self.pilot.helmet_kg, 0.0..=2.0).suffix(" kg"))
                .labelled_by(l.id);
            ui.end_row();
            let l = ui.label("forward of TC");
            ui.add(egui::Slider::new(&mut self.pilot.forward_mm, 0.0..=80.0).suffix(" mm"))
                .labelled_by(l.id);
            ui.end_row();
        });
        // The sliders have no `step_by`: egui would round the shown value to
        // the step every frame (a +Gz of 2.3 from a link would become 2.5).
        // A value the user moves is rounded here, to 0.5 G, 0.05 kg, 1 mm.
        let snap = |v: f64, per_unit: f64| (v * per_unit).round() / per_unit;
        if self.pilot.gz != before.gz {
            self.pilot.gz = snap(self.pilot.gz, 2.0);
            self.inputs.g = [0.0, 0.0, self.pilot.gz];
        }
        if self.pilot.helmet_kg != before.helmet_kg || self.pilot.forward_mm != before.forward_mm {
            self.pilot.helmet_kg = snap(self.pilot.helmet_kg, 20.0);
            self.pilot.forward_mm = snap(self.pilot.forward_mm, 1.0);
            let g = self.inputs.g;
            self.pilot.apply(&self.model, &mut self.inputs);
            self.inputs.g = g;
        }
    }
}
