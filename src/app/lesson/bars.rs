//! A lesson's own bars: large bars of the forces a step points at. A
//! force the step's question asks about is drawn without its number or
//! length ("?") until the answer is revealed, then grows from the previous
//! step's value ("predict, then reveal": the answer is not on the screen
//! before the prediction).

use egui::Color32;

use super::{value_of, Quantity};
use crate::app::NeckloadApp;

/// How long a revealed bar takes to grow to its value (s).
const REVEAL_S: f32 = 0.6;

impl NeckloadApp {
    /// Whether the force `name` is hidden now: the running lesson's
    /// question asks about it and is not yet revealed.
    pub(in crate::app) fn lesson_hides(&self, name: &str) -> bool {
        self.lesson
            .as_ref()
            .is_some_and(|run| run.hidden().iter().any(|h| h == name))
    }

    /// Whether the running lesson hides any force now.
    pub(in crate::app) fn lesson_hides_any(&self) -> bool {
        self.lesson
            .as_ref()
            .is_some_and(|run| !run.hidden().is_empty())
    }

    /// Large bars of the forces the step points at.
    pub(super) fn lesson_bars(&self, ui: &mut egui::Ui) {
        let (Some(run), Ok(sol)) = (self.lesson.as_ref(), self.solution.as_ref()) else {
            return;
        };
        let hidden = run.hidden();
        let value = |sol, n: &str| {
            let q = Quantity {
                name: n.to_string(),
                per_w: false,
            };
            value_of(&self.model, sol, &q)
        };
        let rows: Vec<(String, f64, Option<f64>)> = run
            .current()
            .highlight
            .iter()
            .filter_map(|n| {
                let before = run.prev.as_ref().and_then(|p| value(p, n));
                value(sol, n).map(|v| (n.clone(), v, before))
            })
            .collect();
        let w = sol.loads.head_weight_n.max(1e-9);
        let scale = rows.iter().map(|v| v.1).fold(2.0 * w, f64::max);
        let width = ui.available_width().min(320.0);
        for (name, v, before) in rows {
            let id = egui::Id::unique(("lesson-bar", run.lesson.id.as_str(), run.step, &name));
            let hide = hidden.contains(&name);
            // Hidden: held at the previous step's value (or none), so that
            // the reveal grows the bar from there.
            let target = if hide { before.unwrap_or(0.0) } else { v };
            let shown =
                ui.ctx()
                    .animate_value_with_time(id, target as f32, REVEAL_S) as f64;
            let text = match hide {
                true => format!("{name}  ?  (predict first)"),
                false => format!("{name}  {v:.0} N = {:.2} W", v / w),
            };
            let (rect, resp) =
                ui.allocate_exact_size(egui::vec2(width, 30.0), egui::Sense::hover());
            resp.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Label, true, &text));
            let p = ui.painter();
            p.rect_filled(rect, 3.0, Color32::from_gray(40));
            if !hide {
                let bar = egui::Rect::from_min_size(
                    rect.min,
                    egui::vec2(rect.width() * (shown / scale) as f32, rect.height()),
                );
                p.rect_filled(bar, 3.0, Color32::from_rgb(230, 120, 40));
            }
            p.text(
                rect.left_center() + egui::vec2(6.0, 0.0),
                egui::Align2::LEFT_CENTER,
                text,
                egui::FontId::proportional(16.0),
                Color32::WHITE,
            );
            ui.add_space(2.0);
        }
    }
}
