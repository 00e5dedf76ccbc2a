//! The app's layout when a model other than the 1991 one is shown (HYOID
//! 1.2, or any model of the registry): its posture and load on the left,
//! its forces on the right, its plot below, its 3D view in the centre —
//! each drawn by its [`ModelView`](crate::app::views::ModelView).

use egui::RichText;

use crate::app::NeckloadApp;

impl NeckloadApp {
    /// The UI with a model view shown (the top bar is drawn already).
    pub(in crate::app) fn draw_view(
        &mut self,
        ui: &mut egui::Ui,
        render_state: Option<&egui_wgpu::RenderState>,
    ) {
        if let Some((name, text)) = self.take_dropped_file(ui.ctx()) {
            self.take_dropped_pulse(&name, text);
        }

        let Some(v) = self.shown.and_then(|i| self.views.get_mut(i)) else {
            return;
        };
        let dt_s = f64::from(ui.input(|i| i.stable_dt));
        if v.advance(dt_s) {
            ui.ctx().request_repaint();
        }
        if v.update() {
            self.view.mark_dirty();
        }
        if crate::app::narrow(ui.ctx()) {
            self.draw_view_narrow(ui, render_state);
            return;
        }
        let Some(v) = self.shown.and_then(|i| self.views.get_mut(i)) else {
            return;
        };
        if v.plot_open().is_some_and(|open| *open) {
            let height = (ui.ctx().content_rect().height() * 0.42).clamp(240.0, 560.0);
            egui::Panel::bottom("hyoid plots")
                .resizable(false)
                .exact_size(height)
                .show(ui, |ui| v.plot_panel(ui));
        }
        let mut notes = Vec::new();
        egui::Panel::left("posture")
            .resizable(false)
            .exact_size(300.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    notes = v.posture_panel(ui);
                });
            });
        if !notes.is_empty() {
            self.notice = Some(notes.join("; "));
        }
        self.save_view_csv();
        let Some(v) = self.shown.and_then(|i| self.views.get_mut(i)) else {
            return;
        };
        // Solve here, after the inputs and before anything shows results.
        if v.update() {
            self.view.mark_dirty();
        }
        egui::Panel::right("forces")
            .resizable(false)
            .exact_size(360.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| v.forces_panel(ui));
            });
        let draws_scene = v.draws_scene();
        egui::Panel::bottom("status").show(ui, |ui| {
            let text = self.hover_text.clone().unwrap_or_else(|| match draws_scene {
                true => "Drag to orbit · right-drag or Shift-drag to pan · scroll or pinch to zoom · hover a bone or muscle to name it".into(),
                false => "this model draws no 3D view".into(),
            });
            self.status_line(ui, text);
        });
        self.central_view(ui, render_state);
    }

    /// A file dropped while a model view is shown: a pulse CSV runs in the
    /// chain model's motion mode; anything else is named in the notice.
    #[cfg(target_arch = "wasm32")]
    fn take_dropped_pulse(&mut self, name: &str, _text: Result<String, String>) {
        // The web build stays under its size budget without the pulse
        // reader: the window and the command line (--pulse) read them.
        self.notice = Some(format!(
            "{name}: a pulse file runs in the desktop window or with `neckload simulate --pulse`; here, pick a scenario"
        ));
    }

    /// A file dropped while a model view is shown: a pulse CSV runs in the
    /// chain model's motion mode; anything else is named in the notice.
    #[cfg(not(target_arch = "wasm32"))]
    fn take_dropped_pulse(&mut self, name: &str, text: Result<String, String>) {
        let text = match text {
            Ok(t) => t,
            Err(e) => {
                self.notice = Some(format!("cannot read {name}: {e}"));
                return;
            }
        };
        let Some(c) = self.chain_state_shown_mut() else {
            self.notice = Some(format!(
                "{name}: this model takes no dropped file (lessons take the 1991 model)"
            ));
            return;
        };
        match c.motion.load_pulse(name, &text) {
            Ok(summary) => {
                c.set_motion(true);
                c.motion.scenario = crate::app::chain::CUSTOM;
                c.motion.t_s = 0.0;
                c.motion.playing = true;
                self.notice = Some(summary);
            }
            Err(e) => self.notice = Some(format!("this pulse file cannot be used: {e}")),
        }
        self.view.mark_dirty();
    }

    /// The chain model's state when it is the model shown.
    #[cfg(not(target_arch = "wasm32"))]
    fn chain_state_shown_mut(&mut self) -> Option<&mut crate::app::chain::ChainState> {
        self.shown_view_mut()?.as_any_mut().downcast_mut()
    }

    /// A model view on a narrow screen: the 3D view above, a tab below
    /// (posture and load, forces, plot), as the paper's model.
    fn draw_view_narrow(
        &mut self,
        ui: &mut egui::Ui,
        render_state: Option<&egui_wgpu::RenderState>,
    ) {
        use crate::app::NarrowTab;
        let height = (ui.ctx().content_rect().height() * 0.5).clamp(200.0, 640.0);
        let mut notes = Vec::new();
        let tab = &mut self.narrow_tab;
        let Some(v) = self.shown.and_then(|i| self.views.get_mut(i)) else {
            return;
        };
        let has_plot = v.plot_open().is_some();
        egui::Panel::bottom("hyoid narrow tabs")
            .resizable(false)
            .exact_size(height)
            .show(ui, |ui| {
                ui.horizontal_wrapped(|ui| {
                    let tabs = [
                        (NarrowTab::Main, "posture and load"),
                        (NarrowTab::Forces, "forces"),
                        (NarrowTab::Plots, "plot"),
                    ];
                    for (t, label) in tabs
                        .into_iter()
                        .filter(|(t, _)| has_plot || *t != NarrowTab::Plots)
                    {
                        ui.selectable_value(tab, t, RichText::new(label).size(16.0));
                    }
                });
                ui.separator();
                match *tab {
                    NarrowTab::Plots if has_plot => v.plot_panel(ui),
                    NarrowTab::Forces => {
                        egui::ScrollArea::vertical().show(ui, |ui| v.forces_panel(ui));
                    }
                    _ => {
                        egui::ScrollArea::vertical().show(ui, |ui| notes = v.posture_panel(ui));
                    }
                }
            });
        if !notes.is_empty() {
            self.notice = Some(notes.join("; "));
        }
        if self.shown_view_mut().is_some_and(|v| v.update()) {
            self.view.mark_dirty();
        }
        self.central_view(ui, render_state);
    }
}
