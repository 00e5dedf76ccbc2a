//! The app's layout in a lesson: the lesson and its bars beside the 3D
//! view (the plots below if the step opens them), or, with "all
//! controls", the expert panels with the lesson in a window.

use crate::app::NeckloadApp;

impl NeckloadApp {
    /// The lesson in a window over the expert panels ("all controls").
    pub(in crate::app) fn lesson_window(&mut self, ctx: &egui::Context) {
        if self.lesson.is_some() {
            let title = self
                .lesson
                .as_ref()
                .map(|l| l.lesson.title.clone())
                .unwrap_or_default();
            egui::Window::new(title)
                .id(egui::Id::unique("lesson window"))
                .default_width(340.0)
                .default_pos(egui::pos2(320.0, 60.0))
                .show(ctx, |ui| {
                    egui::ScrollArea::vertical().show(ui, |ui| self.lesson_panel(ui));
                });
        }
    }

    /// The lesson layout: the lesson and its bars, the 3D view, the plots
    /// if the step opens them; the expert panels behind "all controls".
    pub(in crate::app) fn draw_lesson(
        &mut self,
        ui: &mut egui::Ui,
        render_state: Option<&egui_wgpu::RenderState>,
    ) {
        if self.plots.open {
            self.plot_panel(ui);
        }
        let width = (ui.ctx().content_rect().width() * 0.4).clamp(260.0, 380.0);
        egui::Panel::left("lesson")
            .resizable(false)
            .exact_size(width)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| self.lesson_panel(ui));
            });
        egui::Panel::bottom("status").show(ui, |ui| {
            let text = self.hover_text.clone().unwrap_or_else(|| {
                "Drag to orbit · scroll or pinch to zoom · hover a bone or muscle to name it".into()
            });
            self.status_line(ui, text);
        });
        self.central_view(ui, render_state);
    }
}
