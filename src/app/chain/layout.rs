//! The app's layout when HYOID 1.2 is shown: its posture and load on the
//! left, its forces on the right, its sweep plot below, its 3D view in the
//! centre.

use egui::RichText;

use crate::app::NeckloadApp;

impl NeckloadApp {
    /// The UI with HYOID 1.2 shown (the top bar is drawn already).
    pub(in crate::app) fn draw_chain(
        &mut self,
        ui: &mut egui::Ui,
        render_state: Option<&egui_wgpu::RenderState>,
    ) {
        let Some(chain) = self.chain.as_mut() else {
            return;
        };
        if chain.update() {
            self.view.mark_dirty();
        }
        if crate::app::narrow(ui.ctx()) {
            self.draw_chain_narrow(ui, render_state);
            return;
        }
        let Some(chain) = self.chain.as_mut() else {
            return;
        };
        if chain.plot.open {
            let height = (ui.ctx().content_rect().height() * 0.42).clamp(240.0, 560.0);
            egui::Panel::bottom("hyoid plots")
                .resizable(false)
                .exact_size(height)
                .show(ui, |ui| chain.plot_panel(ui));
        }
        let mut notes = Vec::new();
        egui::Panel::left("posture")
            .resizable(false)
            .exact_size(300.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    notes = chain.posture_panel(ui);
                });
            });
        if !notes.is_empty() {
            self.notice = Some(notes.join("; "));
        }
        if chain.plot.csv_wanted {
            self.export_chain_csv();
        }
        let Some(chain) = self.chain.as_mut() else {
            return;
        };
        // Solve here, after the inputs and before anything shows results.
        if chain.update() {
            self.view.mark_dirty();
        }
        egui::Panel::right("forces")
            .resizable(false)
            .exact_size(360.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| chain.forces_panel(ui));
            });
        egui::Panel::bottom("status").show(ui, |ui| {
            let text = self.hover_text.clone().unwrap_or_else(|| {
                "Drag to orbit · right-drag or Shift-drag to pan · scroll or pinch to zoom · hover a bone or muscle to name it".into()
            });
            self.status_line(ui, text);
        });
        self.central_view(ui, render_state);
    }

    /// HYOID on a narrow screen: the 3D view above, a tab below (posture
    /// and load, forces, plot), as the paper's model.
    fn draw_chain_narrow(
        &mut self,
        ui: &mut egui::Ui,
        render_state: Option<&egui_wgpu::RenderState>,
    ) {
        use crate::app::NarrowTab;
        let height = (ui.ctx().content_rect().height() * 0.5).clamp(200.0, 640.0);
        let mut notes = Vec::new();
        let tab = &mut self.narrow_tab;
        let Some(chain) = self.chain.as_mut() else {
            return;
        };
        egui::Panel::bottom("hyoid narrow tabs")
            .resizable(false)
            .exact_size(height)
            .show(ui, |ui| {
                ui.horizontal_wrapped(|ui| {
                    for (t, label) in [
                        (NarrowTab::Main, "posture and load"),
                        (NarrowTab::Forces, "forces"),
                        (NarrowTab::Plots, "plot"),
                    ] {
                        ui.selectable_value(tab, t, RichText::new(label).size(16.0));
                    }
                });
                ui.separator();
                match *tab {
                    NarrowTab::Plots => chain.plot_panel(ui),
                    NarrowTab::Forces => {
                        egui::ScrollArea::vertical().show(ui, |ui| chain.forces_panel(ui));
                    }
                    _ => {
                        egui::ScrollArea::vertical().show(ui, |ui| notes = chain.posture_panel(ui));
                    }
                }
            });
        if !notes.is_empty() {
            self.notice = Some(notes.join("; "));
        }
        if self.chain.as_mut().is_some_and(|c| c.update()) {
            self.view.mark_dirty();
        }
        self.central_view(ui, render_state);
    }
}
