//! What the buttons and the JS API do, shared by both: exports of the
//! solution, a sweep's CSV and the plot panel's PNG, and setting an angle
//! from a plot.

use super::{export, plots, NeckloadApp};
use crate::core::report::csv::sweep_csv;

impl NeckloadApp {
    /// Saves the current solution as JSON.
    pub fn export_json(&mut self) {
        let name = format!("{}.json", export::pose_stem(self.inputs.angles_deg));
        self.notice = Some(
            match self
                .exports
                .save(&name, self.solution_json().as_bytes(), "application/json")
            {
                Ok(m) => format!("solution {m}"),
                Err(e) => format!("JSON export failed: {e}"),
            },
        );
    }

    /// Saves HYOID's current solution as JSON (docs/json.md §Chain models).
    pub fn export_view_json(&mut self) {
        let Some(v) = self.shown_view() else {
            return;
        };
        let name = v.shot_name().replace(".png", ".json");
        let text = v.json();
        self.notice = Some(
            match self
                .exports
                .save(&name, text.as_bytes(), "application/json")
            {
                Ok(m) => format!("solution {m}"),
                Err(e) => format!("JSON export failed: {e}"),
            },
        );
    }

    /// Does what the plot panel asked for.
    pub fn plot_action(&mut self, ctx: &egui::Context, a: plots::Action) {
        match a {
            plots::Action::SetAngle(angle, v) => {
                let mut d = self.inputs.angles_deg;
                d[angle.index()] = v;
                self.set_pose_deg(d[0], d[1], d[2]);
            }
            plots::Action::Csv(fi) => {
                let Some(c) = self.plots.sweep(fi) else {
                    self.notice = Some("nothing to save yet: the sweep is not computed".into());
                    return;
                };
                let mut text = sweep_csv(&self.model, &c.sols);
                if let Some(o) = self.plots.overlay_sweep(fi) {
                    // The overlay's rows follow, told apart by the criterion column.
                    let rows = sweep_csv(&self.model, &o.sols);
                    text.extend(rows.lines().skip(1).map(|l| format!("{l}\n")));
                }
                let name = format!(
                    "{}-sweep-{}.csv",
                    export::pose_stem(self.inputs.angles_deg),
                    c.angle.name()
                );
                self.notice = Some(
                    match self.exports.save(&name, text.as_bytes(), "text/csv") {
                        Ok(m) => format!("sweep {m}"),
                        Err(e) => format!("CSV export failed: {e}"),
                    },
                );
            }
            plots::Action::Png => {
                self.plot_png_rect = self.plots.rect;
                let slot = self.plot_png.clone();
                let repaint = ctx.clone();
                ctx.send_viewport_cmd(egui::ViewportCommand::Screenshot(
                    egui::ScreenshotCallback::new(move |img| {
                        if let Ok(mut s) = slot.lock() {
                            *s = Some(img);
                        }
                        repaint.request_repaint();
                    }),
                ));
            }
        }
    }

    /// Saves the plot panel's PNG once the window's screenshot arrives.
    pub(super) fn receive_plot_png(&mut self, ctx: &egui::Context) {
        let Some(img) = self.plot_png.lock().ok().and_then(|mut s| s.take()) else {
            return;
        };
        let Some(rect) = self.plot_png_rect.take() else {
            return;
        };
        let name = format!("{}-plots.png", export::pose_stem(self.inputs.angles_deg));
        self.notice = Some(
            match export::png_of_region(&img, rect, ctx.pixels_per_point())
                .and_then(|png| self.exports.save(&name, &png, "image/png"))
            {
                Ok(m) => format!("plot panel {m}"),
                Err(e) => format!("plot PNG failed: {e}"),
            },
        );
    }
}
