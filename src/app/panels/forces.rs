//! The forces panel: the solution's status and warnings, a bar per muscle
//! (left and right side by side) and per joint reaction and ligament, all
//! to one scale.

use egui::{Color32, RichText};

use crate::app::widgets::{base_label, muscle_color, palette, warning, ForceBar};
use crate::app::NeckloadApp;
use crate::core::capacity::{over_capacity, over_capacity_message};
use crate::core::model::{MuscleId, Side, Unknown};
use crate::core::report;
use crate::core::Solution;
use crate::scene::{muscle_solved, Pick};

impl NeckloadApp {
    pub(in crate::app) fn forces_panel(&mut self, ui: &mut egui::Ui) {
        ui.heading("Forces");
        self.compare_row(ui);
        let sol = match &self.solution {
            Ok(s) => s,
            Err(e) => {
                warning(ui, &format!("cannot solve: {e}"));
                return;
            }
        };
        self.forces_status(ui, sol);
        let mut scale = bar_scale_n(self, sol);
        if let Some(a) = self.pinned_solution() {
            scale = scale.max(bar_scale_n(self, a));
        }
        ui.label(
            RichText::new(format!(
                "bars to a common scale of {scale:.0} N; W = head weight {:.0} N",
                sol.loads.head_weight_n
            ))
            .small(),
        );
        for si in 0..self.model.steps.len() {
            self.muscle_bars(ui, sol, si, scale);
        }
        ui.add_space(8.0);
        ui.label(RichText::new("Joint reactions and the ligament").strong());
        self.reaction_bars(ui, sol, scale);
    }

    /// Whether every body is in equilibrium, what is over capacity, the
    /// criterion, and what the segment weights add.
    fn forces_status(&self, ui: &mut egui::Ui, sol: &Solution) {
        let model = &self.model;
        match report::status_message(model, sol) {
            Some(m) => warning(
                ui,
                &format!("Warning: {m}. Bars of the unsolved bodies are greyed."),
            ),
            None => {
                ui.label(
                    RichText::new("every body in equilibrium with muscles that only pull")
                        .color(Color32::from_rgb(120, 220, 140)),
                );
            }
        }
        if let Some(a) = &self.validity {
            if a.validity.credible() {
                ui.label(RichText::new(a.message(model)).small())
                    .on_hover_text("docs/model.md §Validity");
            } else {
                warning(ui, &format!("Not a result: {}.", a.message(model)));
            }
        }
        if let Some(m) = over_capacity_message(model, &over_capacity(model, sol, &self.capacity)) {
            warning(ui, &format!("Warning: {m}."));
        }
        ui.label(
            RichText::new(format!("criterion: {}", sol.criterion.label()))
                .small()
                .strong(),
        )
        .on_hover_text(sol.criterion.description());
        if sol.steps.iter().flatten().any(|r| r.criterion_fallback) {
            warning(
                ui,
                "Warning: the criterion's optimiser failed on a body; it keeps the paper's subset.",
            );
        }
        if let Some(without) = &self.without_segments {
            let diffs: Vec<String> = model
                .steps
                .iter()
                .zip(&sol.steps)
                .zip(without)
                .filter_map(|((st, with), without)| {
                    let d = with.as_ref()?.reaction_n.length() - (*without)?;
                    Some(format!("{} {:+.1} N", st.reaction.name, d))
                })
                .collect();
            ui.label(RichText::new(format!("weights of C1–C7 add: {}", diffs.join(", "))).small());
        }
    }

    /// Step `si`'s heading, its active unknowns and a bar per muscle.
    fn muscle_bars(&self, ui: &mut egui::Ui, sol: &Solution, si: usize, scale: f64) {
        let model = &self.model;
        let step = &model.steps[si];
        let w = sol.loads.head_weight_n;
        let solved = sol.steps[si].is_some();
        ui.add_space(6.0);
        let chosen = sol.steps[si].map(|r| {
            r.chosen
                .iter()
                .map(|u| model.unknown_name(*u).to_string())
                .collect::<Vec<_>>()
                .join(", ")
        });
        ui.label(RichText::new(format!("{} ({})", step.label, step.name)).strong());
        ui.label(
            RichText::new(match &chosen {
                Some(c) if c.is_empty() => "no force needed".into(),
                Some(c) => format!("active: {c}"),
                None => "not solved".into(),
            })
            .small(),
        );
        // Muscles, left and right side by side: one row per muscle name.
        let mut rows: Vec<(String, Vec<MuscleId>)> = Vec::new();
        for u in &step.unknowns {
            if let Unknown::Muscle(i) = *u {
                let base = base_label(&model.muscles[i].label);
                match rows.iter_mut().find(|r| r.0 == base) {
                    Some(r) => r.1.push(i),
                    None => rows.push((base, vec![i])),
                }
            }
        }
        let full = ui.available_width().min(340.0);
        for (label, muscles) in &mut rows {
            muscles.sort_by_key(|i| model.muscles[*i].side != Side::Left);
            ui.label(RichText::new(label.as_str()).small());
            let width = (full - 4.0 * (muscles.len() as f32 - 1.0)) / muscles.len() as f32;
            ui.horizontal(|ui| {
                ui.spacing_mut().item_spacing.x = 4.0;
                for &i in muscles.iter() {
                    let f = sol.muscle_n[i];
                    if self.lesson_hides(&model.muscles[i].name) {
                        hidden_bar(ui, &model.muscles[i].name);
                        continue;
                    }
                    ForceBar {
                        name: &model.muscles[i].name,
                        value_n: f,
                        head_weight_n: w,
                        scale_n: scale,
                        solved,
                        color: muscle_color(f, w),
                        width,
                        capacity: self.capacity.get(i.index()).copied().flatten(),
                        pinned: self.pinned_value(|a| {
                            muscle_solved(model, a, i.index()).then(|| a.muscle_n[i])
                        }),
                    }
                    .show(ui);
                }
            });
        }
    }

    /// A bar per joint reaction (FN, FK, FR) and per ligament force (FT).
    fn reaction_bars(&self, ui: &mut egui::Ui, sol: &Solution, scale: f64) {
        let model = &self.model;
        let w = sol.loads.head_weight_n;
        let full = ui.available_width().min(340.0);
        for (si, step) in model.steps.iter().enumerate() {
            ui.label(RichText::new(&step.reaction.label).small());
            if self.lesson_hides(&step.reaction.name) {
                hidden_bar(ui, &step.reaction.name);
                continue;
            }
            ForceBar {
                name: &step.reaction.name,
                value_n: sol.steps[si].map(|r| r.reaction_n.length()).unwrap_or(0.0),
                head_weight_n: w,
                scale_n: scale,
                solved: sol.steps[si].is_some(),
                color: palette::reaction(si),
                width: full,
                capacity: None,
                pinned: self.pinned_value(|a| a.steps[si].map(|r| r.reaction_n.length())),
            }
            .show(ui);
            if let Some(j) = sol.joint_load(model, si) {
                ui.label(RichText::new(joint_load_text(&j)).small())
                    .on_hover_text("the reaction in the joint's own frame: compression along its axis, shear in its plane (docs/model.md §Joint frames)");
            }
        }
        for (ci, c) in model.ligaments.iter().enumerate() {
            let v = sol.ligament_n[ci];
            let sense = if v >= 0.0 {
                "loads the ligament"
            } else {
                "dens presses the arch"
            };
            ui.label(RichText::new(format!("{} ({sense})", c.label)).small());
            if self.lesson_hides(&c.name) {
                hidden_bar(ui, &c.name);
                continue;
            }
            ForceBar {
                name: &c.name,
                value_n: v.abs(),
                head_weight_n: w,
                scale_n: scale,
                solved: sol.solved(model, Unknown::Ligament(ci)),
                color: palette::ligament(),
                width: full,
                capacity: None,
                pinned: self.pinned_value(|a| {
                    a.solved(model, Unknown::Ligament(ci))
                        .then(|| a.ligament_n[ci].abs())
                }),
            }
            .show(ui);
        }
    }

    /// In compare mode, A's value of one force (`Some(None)` if A did
    /// not solve it); `None` outside compare mode.
    fn pinned_value(&self, f: impl Fn(&Solution) -> Option<f64>) -> Option<Option<f64>> {
        self.compare
            .as_ref()
            .map(|p| p.solution.as_ref().ok().and_then(&f))
    }

    /// What the mouse is over, in words.
    pub(in crate::app) fn describe_pick(&self, p: Pick) -> String {
        match p {
            Pick::Bone(i) => self
                .bones
                .get(i)
                .map(|b| format!("{} — {}", b.name, b.label))
                .unwrap_or_default(),
            Pick::Muscle(i) => {
                let m = &self.model.muscles[i];
                let f = match &self.solution {
                    _ if self.lesson_hides(&m.name) => "? (predict first)".into(),
                    Ok(s) if muscle_solved(&self.model, s, i) => format!("{:.1} N", s.muscle_n[i]),
                    _ => "not solved".into(),
                };
                format!("{} — {} — {f}", m.name, m.label)
            }
        }
    }
}

/// A force the lesson's question asks about, before the reveal: its name
/// and "?", no number, no length.
fn hidden_bar(ui: &mut egui::Ui, name: &str) {
    ui.label(RichText::new(format!("{name}  ?  (the lesson asks: predict first)")).strong());
}

/// A common scale for the bars: the largest force drawn, at least twice
/// the head weight.
/// A force a lesson hides leaves the scale out too (the scale would quote it).
fn bar_scale_n(app: &NeckloadApp, sol: &Solution) -> f64 {
    let model = &app.model;
    let mut scale = (2.0 * sol.loads.head_weight_n).max(1.0);
    for (i, f) in sol.muscle_n.iter().enumerate() {
        if muscle_solved(model, sol, i) && !app.lesson_hides(&model.muscles[i].name) {
            scale = scale.max(*f);
        }
    }
    for (step, r) in model.steps.iter().zip(&sol.steps) {
        if let Some(r) = r.filter(|_| !app.lesson_hides(&step.reaction.name)) {
            scale = scale.max(r.reaction_n.length());
        }
    }
    scale
}

/// "compression 69.9 N · shear 1.2 N anterior, 0.0 N".
pub(in crate::app) fn joint_load_text(j: &crate::core::statics::JointLoad) -> String {
    // A shear that prints as 0.0 has no side.
    let side = |v: f64, plus: &'static str, minus: &'static str| {
        if v.abs() < 0.05 {
            ""
        } else if v > 0.0 {
            plus
        } else {
            minus
        }
    };
    format!(
        "compression {:.1} N · shear {:.1} N{}, {:.1} N{}",
        j.compression_n,
        j.shear_ap_n.abs(),
        side(j.shear_ap_n, " anterior", " posterior"),
        j.shear_lateral_n.abs(),
        side(j.shear_lateral_n, " left", " right"),
    )
}
