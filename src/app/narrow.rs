//! The layout of a narrow screen (a phone, a tablet upright): below
//! [`NARROW_BELOW_PX`] the side panels fold into tabs under the 3D view,
//! so that the body and one panel are always in sight without scrolling
//! sideways.

use egui::RichText;

use super::NeckloadApp;

/// Narrower than this (points), the side panels fold into tabs.
pub const NARROW_BELOW_PX: f32 = 900.0;

/// Whether the window is narrow.
pub fn narrow(ctx: &egui::Context) -> bool {
    ctx.content_rect().width() < NARROW_BELOW_PX
}

/// The tab a narrow screen shows under the 3D view.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum NarrowTab {
    /// The lesson when one runs, else the posture.
    #[default]
    Main,
    Forces,
    Plots,
    Settings,
}

impl NeckloadApp {
    /// The paper's model on a narrow screen: the 3D view above, a tab
    /// below (the lesson or the posture, the forces, the plots, the model
    /// and loads).
    pub(in crate::app) fn draw_narrow(
        &mut self,
        ui: &mut egui::Ui,
        render_state: Option<&egui_wgpu::RenderState>,
    ) {
        let height = (ui.ctx().content_rect().height() * 0.5).clamp(200.0, 640.0);
        egui::Panel::bottom("narrow tabs")
            .resizable(false)
            .exact_size(height)
            .show(ui, |ui| {
                ui.horizontal_wrapped(|ui| {
                    let main = if self.lesson.is_some() {
                        "lesson"
                    } else {
                        "posture"
                    };
                    for (tab, label) in [
                        (NarrowTab::Main, main),
                        (NarrowTab::Forces, "forces"),
                        (NarrowTab::Plots, "plots"),
                        (NarrowTab::Settings, "model and loads"),
                    ] {
                        ui.selectable_value(
                            &mut self.narrow_tab,
                            tab,
                            RichText::new(label).size(16.0),
                        );
                    }
                });
                ui.separator();
                if self.narrow_tab == NarrowTab::Plots {
                    self.update_plots(ui.ctx());
                    if let Some(a) = self.plots_ui(ui) {
                        self.plot_action(ui.ctx(), a);
                    }
                    return;
                }
                egui::ScrollArea::vertical().show(ui, |ui| match self.narrow_tab {
                    NarrowTab::Main if self.lesson.is_some() => self.lesson_panel(ui),
                    NarrowTab::Main => self.posture_panel(ui),
                    NarrowTab::Forces => self.forces_panel(ui),
                    NarrowTab::Settings => {
                        self.model_panel(ui);
                        ui.separator();
                        self.load_panel(ui);
                    }
                    NarrowTab::Plots => {}
                });
            });
        self.update_solution();
        self.central_view(ui, render_state);
    }
}
