//! The posture panel (β, α, γ sliders and presets) and the table of how the
//! coupling laws share the motion.

use egui::RichText;

use crate::app::inputs::PRESETS;
use crate::app::NeckloadApp;
use crate::core::report;
use crate::core::Angle;

impl NeckloadApp {
    pub(in crate::app) fn posture_panel(&mut self, ui: &mut egui::Ui) {
        if self.lesson.is_none() {
            let start = ui
                .add(
                    egui::Button::new(RichText::new("New here? Start the first lesson").strong())
                        .min_size(egui::vec2(ui.available_width(), 30.0)),
                )
                .on_hover_text("Why the neck carries three head-weights: four steps, each asking for your prediction first (more under Lessons in the top bar)");
            if start.clicked() {
                if let Err(e) = self.start_lesson("neutral", 1) {
                    self.notice = Some(e);
                }
            }
            ui.add_space(4.0);
        }
        ui.heading("Posture");
        let names = [
            "β flexion (+) / extension (−)",
            "α lateral flexion (+ left)",
            "γ axial rotation (+ left)",
        ];
        for a in Angle::ALL {
            let r = self.model.range(a);
            let label = ui.label(names[a.index()]);
            ui.horizontal(|ui| {
                let v = &mut self.inputs.angles_deg[a.index()];
                ui.spacing_mut().slider_width = 190.0;
                // No `step_by`: egui would round every value to the step
                // each frame, so a link's β = 10.3° would become 10.5°.
                // Dragging the slider moves in steps of 0.5°.
                let resp = ui
                    .add(
                        egui::Slider::new(v, r.min_deg..=r.max_deg)
                            .suffix("°")
                            .custom_formatter(|v, _| angle_text(v))
                            .drag_value_speed(0.25)
                            .text(a.symbol()),
                    )
                    .labelled_by(label.id);
                if resp.changed() && resp.dragged() {
                    *v = (*v * 2.0).round() / 2.0;
                }
            });
        }
        ui.horizontal(|ui| {
            if ui.button("reset posture").clicked() {
                self.inputs.angles_deg = [0.0; 3];
                self.play = None;
            }
        });
        self.play_controls(ui);
        ui.label(RichText::new("Presets").strong());
        ui.horizontal_wrapped(|ui| {
            for p in &PRESETS {
                if ui.small_button(p.label).clicked() {
                    self.inputs.angles_deg = [p.beta_deg, p.alpha_deg, p.gamma_deg];
                    self.notice = self.preset_notice(p.label);
                }
            }
        });
    }

    /// Why a preset has no solution with the current settings, and what
    /// would solve it (docs/model.md §Validity: the shoulder check at γ 75°
    /// has no tension-only equilibrium with wrapped lines).
    fn preset_notice(&self, label: &str) -> Option<String> {
        use crate::core::options::PathMode;
        use crate::core::Solution;
        let solves = |options: &crate::core::SolveOptions| {
            Solution::solve_with(
                &self.model,
                self.inputs.pose(),
                self.inputs.loads(),
                options,
                &mut Default::default(),
            )
            .is_ok_and(|s| s.is_ok())
        };
        if solves(&self.inputs.options) {
            return None;
        }
        let paper = self.inputs.options.with_paths(PathMode::Paper);
        Some(
            if self.inputs.options.paths == PathMode::Wrapped && solves(&paper) {
                format!("{label}: with wrapped lines no combination of the muscles balances the head in this pose; with the paper's straight lines one does — choose \"paper\" under Lines of action to see the paper's Table 1 row")
            } else {
                format!("{label}: no tension-only equilibrium with these settings")
            },
        )
    }

    pub(in crate::app) fn coupling_table(&mut self, ui: &mut egui::Ui) {
        ui.label(RichText::new("How the coupling laws share the motion").strong());
        if let Ok(sol) = &self.solution {
            egui::Grid::new("coupling")
                .striped(true)
                .num_columns(2)
                .show(ui, |ui| {
                    for (c, v) in self.model.couplings.iter().zip(&sol.kin.coordinates) {
                        ui.label(&c.label);
                        let unit = if c.unit == crate::core::coupling::CouplingUnit::Degrees {
                            "°"
                        } else {
                            " mm"
                        };
                        ui.label(format!("{:.1}{unit}", report::round_deg(*v)));
                        ui.end_row();
                    }
                    if let Some(head) = self.model.body_id("C0") {
                        ui.label("net head rotation");
                        ui.label(format!(
                            "{:.1}°",
                            sol.kin.net_rotation_rad(head).to_degrees()
                        ));
                        ui.end_row();
                    }
                });
        }
    }
}

/// An angle in degrees for a slider: one decimal, more only where the
/// value has them (a link's 7.25° shows as 7.25, not 7.3).
pub(in crate::app) fn angle_text(v: f64) -> String {
    let r = (v * 1000.0).round() / 1000.0;
    if (r * 10.0 - (r * 10.0).round()).abs() < 1e-9 {
        format!("{r:.1}")
    } else {
        format!("{r}")
    }
}
