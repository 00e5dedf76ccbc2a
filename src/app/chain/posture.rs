//! The chain model's posture and load panel: β, α, γ as a combined
//! control, the six coordinates each on its own, and gravity (+Gz).

use egui::RichText;

use super::ChainState;
use crate::app::panels::posture::angle_text;
use crate::core::chain::statics::ChainHelmet;

/// The combined control's labels (the paper's model's signs).
const HEAD_LABELS: [&str; 3] = [
    "β flexion (+) / extension (−)",
    "α lateral flexion (+ left)",
    "γ axial rotation (+ left)",
];

impl ChainState {
    /// The posture panel.
    ///
    /// Returns: notes for the notice line (a value clamped).
    pub fn posture_panel(&mut self, ui: &mut egui::Ui) -> Vec<String> {
        ui.heading(format!("Posture ({})", self.model.short_name()));
        self.motion_controls(ui);
        if self.motion.open {
            ui.label(
                RichText::new("the pose follows the simulation: leave motion to pose the head")
                    .small(),
            );
            return Vec::new();
        }
        ui.separator();
        ui.label(
            RichText::new("Head: each angle spread over the joints that turn the head, in proportion to their ranges (docs/model.md §HYOID posture)")
                .small(),
        );
        let mut head = self.head_deg;
        for (k, label) in HEAD_LABELS.iter().enumerate() {
            let (lo, hi) = self.head_range_deg(k);
            let text = ui.label(*label);
            ui.horizontal(|ui| {
                ui.spacing_mut().slider_width = 190.0;
                let resp = ui
                    .add(
                        egui::Slider::new(&mut head[k], lo..=hi)
                            .suffix("°")
                            .custom_formatter(|v, _| angle_text(v))
                            .drag_value_speed(0.25)
                            .text(["β", "α", "γ"][k]),
                    )
                    .labelled_by(text.id);
                if resp.changed() && resp.dragged() {
                    head[k] = (head[k] * 2.0).round() / 2.0;
                }
            });
        }
        let mut notes = Vec::new();
        if head != self.head_deg {
            notes = self.set_head_deg(head);
        }
        if ui.button("reset posture").clicked() {
            notes = self.set_head_deg([0.0; 3]);
        }
        ui.separator();
        self.coordinate_sliders(ui);
        ui.separator();
        ui.label(RichText::new("Load").strong());
        self.load_controls(ui);
        ui.checkbox(&mut self.options.passive_fibres, "passive fibre force")
            .on_hover_text("each muscle's passive force at its fibre length (Millard's curve, OpenSim's default) acts beside the active force the optimisation chooses; OpenSim's static optimisation leaves it out (off)");
        {
            use crate::core::chain::statics::FibreForce;
            let mut along = self.options.fibre_force == FibreForce::AlongTendon;
            if ui
                .checkbox(&mut along, "fibre force along the tendon")
                .on_hover_text("each muscle's force at full activation times the true cos(pennation) of its fibres; off: as OpenSim 4.6 computes it, with cos(pennation) ≈ 1 (docs/model.md §HYOID statics)")
                .changed()
            {
                self.options.fibre_force = if along {
                    FibreForce::AlongTendon
                } else {
                    FibreForce::OpenSim
                };
            }
        }
        ui.label(RichText::new("Load sharing (criterion)").strong());
        egui::ComboBox::from_id_salt("hyoid criterion")
            .selected_text(self.options.criterion.label())
            .width(200.0)
            .show_ui(ui, |ui| {
                for c in crate::core::chain::criterion::ChainCriterion::ALL {
                    ui.selectable_value(&mut self.options.criterion, c, c.label())
                        .on_hover_text(c.description());
                }
            })
            .response
            .on_hover_text(self.options.criterion.description());
        notes
    }

    /// Acceleration and helmet.
    fn load_controls(&mut self, ui: &mut egui::Ui) {
        let a = &mut self.loads.acceleration_g;
        ui.add(egui::Slider::new(&mut a.z, 0.0..=9.0).suffix(" G").text("+Gz"))
            .on_hover_text("the acceleration along the trunk in G: 1 is gravity, a pilot pulls up to +9 Gz; every mass weighs that many times its weight");
        ui.horizontal(|ui| {
            ui.label("forward, left (G)");
            ui.add(egui::DragValue::new(&mut a.x).range(-9.0..=9.0).speed(0.05).prefix("x "));
            ui.add(egui::DragValue::new(&mut a.y).range(-9.0..=9.0).speed(0.05).prefix("y "));
        })
        .response
        .on_hover_text("the acceleration's other parts in G, model frame (x forward, y left): + x weighs every mass backwards, as braking");
        ui.horizontal(|ui| {
            let label = ui.label("helmet");
            ui.add(egui::Slider::new(&mut self.helmet_kg, 0.0..=2.0).suffix(" kg"))
                .labelled_by(label.id);
        });
        if self.helmet_kg > 0.0 {
            ui.horizontal(|ui| {
                ui.label("at (mm)");
                for (v, axis) in self.helmet_at_mm.iter_mut().zip(["x ", "y ", "z "]) {
                    ui.add(egui::DragValue::new(v).range(-300.0..=400.0).speed(0.5).prefix(axis));
                }
            })
            .response
            .on_hover_text("the helmet's centre of mass at neutral, HYOID's frame (origin the T1–C7 joint centre, x forward, y left, z up); it moves with the skull. Default: the skull's centre of mass, 20 mm forward");
        }
        self.loads.helmet = (self.helmet_kg > 0.0).then(|| ChainHelmet {
            mass_kg: self.helmet_kg,
            com_mm: glam::DVec3::from_array(self.helmet_at_mm),
        });
    }

    /// One slider per independent coordinate.
    fn coordinate_sliders(&mut self, ui: &mut egui::Ui) {
        egui::CollapsingHeader::new(RichText::new("Coordinates, each on its own").strong())
            .id_salt("hyoid coordinates")
            .default_open(true)
            .show(ui, |ui| {
                for k in 0..self.q_deg.len() {
                    let (lo, hi) = self.coordinate_range_deg(k);
                    let c = &self.model.coordinates[k];
                    let text = ui.label(RichText::new(&c.label).small());
                    ui.horizontal(|ui| {
                        ui.spacing_mut().slider_width = 150.0;
                        let resp = ui
                            .add(
                                egui::Slider::new(&mut self.q_deg[k], lo..=hi)
                                    .suffix("°")
                                    .custom_formatter(|v, _| angle_text(v))
                                    .drag_value_speed(0.25)
                                    .text(&c.name),
                            )
                            .labelled_by(text.id);
                        if resp.changed() {
                            self.moved_alone = true;
                        }
                    });
                }
                if self.moved_alone {
                    ui.label(
                        RichText::new("set one by one: β, α, γ above set them all again")
                            .small()
                            .italics(),
                    );
                }
            });
    }
}
