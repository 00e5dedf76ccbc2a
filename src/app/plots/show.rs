//! Drawing the plot panel: the legend and toggles, then the three figures
//! (Figs. 7, 8, 10), each with its reactions and its muscles, to common
//! force axes.

use egui::{Color32, RichText};
use egui_plot::{Line, LineStyle, Plot, Span, VLine};

use super::{
    current_points, force_steps, muscle_color, near_limit, reaction_color, snap, Action, AxisRange,
    Computed, PlotPanel, FIGURES, NEAR_LIMIT_STEPS, STEP_DEG,
};
use crate::app::Inputs;
use crate::core::statics::ForceKind;
use crate::core::sweep::{self, JointReading};
use crate::core::validity::Validity;
use crate::core::{Angle, Criterion, Model, Solution};

impl PlotPanel {
    /// Draws the panel: the legend and toggles, then per figure its two
    /// plots (reactions, muscles) to common force axes. Returns what the
    /// user asked for (an angle from a click, an export).
    pub fn show(
        &mut self,
        ui: &mut egui::Ui,
        model: &Model,
        inputs: &Inputs,
        current: Option<&Solution>,
        pinned: Option<(&Inputs, &Solution)>,
    ) -> Option<Action> {
        self.rect = Some(ui.max_rect());
        let mut action = self.header(ui, model, inputs);
        if let Some(e) = &self.error {
            ui.colored_label(
                Color32::from_rgb(255, 120, 120),
                format!("cannot sweep: {e}"),
            );
            return action;
        }
        let (react, musc) = self.axis_ranges(model);
        if react.clipped || musc.clipped {
            ui.label(
                RichText::new(format!(
                    "Off scale within {}° of a pose without equilibrium, where the forces grow without bound: up to {:.0} N (reactions) and {:.0} N (muscles). The CSV has every value.",
                    NEAR_LIMIT_STEPS as f64 * STEP_DEG,
                    react.largest_n,
                    musc.largest_n
                ))
                .small()
                .italics(),
            );
        }
        let height = ((ui.available_height() - 30.0) / 2.0).max(60.0);
        let figure = Figure {
            model,
            inputs,
            current,
            pinned,
            react,
            musc,
            height,
        };
        ui.columns(3, |cols| {
            for (fi, col) in cols.iter_mut().enumerate().take(FIGURES.len()) {
                if let Some(a) = self.figure(col, fi, &figure) {
                    action = Some(a);
                }
            }
        });
        action
    }

    /// The legend, the muscle toggles, the overlay criterion and the PNG
    /// button.
    fn header(&mut self, ui: &mut egui::Ui, model: &Model, inputs: &Inputs) -> Option<Action> {
        let mut action = None;
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new("Plots").strong())
                .on_hover_text("click or drag on a plot to set its angle; the yellow line is the current pose; red bands have no tension-only equilibrium; orange bands are beyond the model's muscles (they would need more than their capacity: docs/model.md §Validity)");
            for (i, name) in model.steps.iter().map(|s| s.reaction.name.as_str()).chain(model.ligaments.iter().map(|c| c.name.as_str())).enumerate() {
                ui.label(RichText::new(name).small().strong().color(reaction_color(i)));
            }
            ui.separator();
            for (i, m) in model.muscles.iter().enumerate() {
                if let Some(on) = self.shown.get_mut(i) {
                    ui.toggle_value(on, RichText::new(&m.name).small().color(muscle_color(i)))
                        .on_hover_text(format!("{}: show in the muscle plots", m.label));
                }
            }
            ui.label(RichText::new("no equilibrium").small().color(Color32::from_rgb(230, 90, 90)));
            ui.label(RichText::new("beyond the muscles").small().color(Color32::from_rgb(235, 160, 60)))
                .on_hover_text("the muscles would need more than their capacity to hold these poses (docs/model.md §Validity)");
            ui.separator();
            ui.label(RichText::new("joints").small())
                .on_hover_text("the joint reactions as magnitude, or in each joint's frame: compression along its axis, shear in its plane (docs/model.md §Joint frames)");
            for r in JointReading::ALL {
                ui.selectable_value(&mut self.reading, r, RichText::new(r.label()).small());
            }
            ui.separator();
            let l = ui.label(RichText::new("overlay").small());
            egui::ComboBox::from_id_salt("overlay")
                .selected_text(self.overlay.map_or("none", |c| c.label()))
                .show_ui(ui, |ui| {
                    ui.selectable_value(&mut self.overlay, None, "none");
                    for c in Criterion::ALL {
                        if c != inputs.options.criterion {
                            ui.selectable_value(&mut self.overlay, Some(c), c.label())
                                .on_hover_text(c.description());
                        }
                    }
                })
                .response
                .labelled_by(l.id)
                .on_hover_text(format!("draw a second criterion dashed beside {}", inputs.options.criterion.label()));
            if ui
                .small_button("PNG")
                .on_hover_text("save the plot panel as a PNG")
                .clicked()
            {
                action = Some(Action::Png);
            }
        });
        action
    }

    /// Common y ranges (reactions, muscles), so the three figures compare at
    /// a glance.
    fn axis_ranges(&self, model: &Model) -> (AxisRange, AxisRange) {
        let mut react = Vec::new();
        let mut musc = Vec::new();
        for c in self.main.iter().chain(self.second.iter()).flatten() {
            let near = near_limit(&c.sols);
            for s in sweep::series_as(model, &c.sols, self.reading) {
                let to = match s.kind {
                    ForceKind::Muscle => {
                        let i = model.muscle_id(&s.name).map_or(usize::MAX, |m| m.index());
                        if !self.shown.get(i).copied().unwrap_or(false) {
                            continue;
                        }
                        &mut musc
                    }
                    _ => &mut react,
                };
                to.extend(
                    s.values
                        .iter()
                        .zip(&near)
                        .filter_map(|(v, n)| v.filter(|v| v.is_finite()).map(|v| (v, *n))),
                );
            }
        }
        (AxisRange::of(&react), AxisRange::of(&musc))
    }

    /// Figure `fi`: its title and CSV button, and its two plots.
    fn figure(&mut self, ui: &mut egui::Ui, fi: usize, f: &Figure) -> Option<Action> {
        let (angle, fig, title) = &FIGURES[fi];
        let (model, inputs, current, pinned) = (f.model, f.inputs, f.current, f.pinned);
        let (react, musc, height) = (&f.react, &f.musc, f.height);
        let mut action = None;
        ui.horizontal(|ui| {
            ui.label(
                RichText::new(format!(
                    "{fig} — {title}; criterion {}",
                    inputs.options.criterion.label()
                ))
                .strong()
                .small(),
            );
            if ui
                .small_button("CSV")
                .on_hover_text(format!("save this sweep of {} as CSV", angle.symbol()))
                .clicked()
            {
                action = Some(Action::Csv(fi));
            }
        });
        let current_deg = inputs.angles_deg[angle.index()];
        let reactions = match self.reading {
            JointReading::Magnitude => "reactions",
            JointReading::Compression => "compression",
            JointReading::Shear => "shear",
        };
        for (pi, (what, range)) in [(reactions, react), ("muscles", musc)]
            .into_iter()
            .enumerate()
        {
            let id = format!("plot {fig} {what}");
            let plot = plot_frame(&id, model, *angle, range, pi, what, height);
            let main = self.main[fi].as_ref();
            let second = self.second[fi].as_ref();
            let shown = &self.shown;
            let reading = self.reading;
            let resp = plot.show(ui, |pui| {
                for (c, dashed) in [(main, false), (second, true)] {
                    if let Some(c) = c {
                        draw_curves(pui, model, c, dashed, pi, shown, reading);
                    }
                }
                pui.add(
                    VLine::new("current pose", current_deg)
                        .color(Color32::from_rgb(255, 220, 90))
                        .width(1.5),
                );
                if let Some((a_inputs, a)) = pinned {
                    let a_deg = a_inputs.angles_deg[angle.index()];
                    let points = current_points(model, a, pi, shown, a_deg, reading);
                    draw_pinned(pui, a_deg, points);
                }
                if let Some(sol) = current {
                    let points = current_points(model, sol, pi, shown, current_deg, reading);
                    if !points.is_empty() {
                        pui.add(
                            egui_plot::Points::new("current pose", points)
                                .radius(3.0)
                                .color(Color32::from_rgb(255, 220, 90)),
                        );
                    }
                }
                pui.pointer_coordinate()
            });
            if pi == 0 {
                self.transforms[fi] = Some(resp.transform);
            }
            if resp.response.clicked() || resp.response.dragged() {
                if let Some(p) = resp.inner {
                    action = Some(Action::SetAngle(*angle, snap(p, model, *angle)));
                }
            }
        }
        action
    }
}

/// Compare mode's A on a plot: a dashed line at its angle, and its forces.
fn draw_pinned(pui: &mut egui_plot::PlotUi, a_deg: f64, points: Vec<[f64; 2]>) {
    let mark = crate::app::palette::PINNED_MARK;
    pui.add(
        VLine::new("A (pinned)", a_deg)
            .color(mark)
            .style(LineStyle::dashed_loose())
            .width(1.5),
    );
    if !points.is_empty() {
        pui.add(
            egui_plot::Points::new("A (pinned)", points)
                .radius(3.0)
                .color(mark),
        );
    }
}

/// What every figure of one frame shares.
struct Figure<'a> {
    model: &'a Model,
    inputs: &'a Inputs,
    current: Option<&'a Solution>,
    /// Compare mode's A: its inputs and solution.
    pinned: Option<(&'a Inputs, &'a Solution)>,
    react: AxisRange,
    musc: AxisRange,
    height: f32,
}

/// The curves of one computed sweep in plot `pi` (0 reactions, 1 muscles):
/// red bands where there is no equilibrium (main sweep only), one line per
/// run of solved poses, dashed for the overlay criterion.
fn draw_curves(
    pui: &mut egui_plot::PlotUi,
    model: &Model,
    c: &Computed,
    dashed: bool,
    pi: usize,
    shown: &[bool],
    reading: JointReading,
) {
    if !dashed {
        let beyond: Vec<bool> = c
            .validity
            .iter()
            .zip(&c.sols)
            .map(|(v, s)| s.is_ok() && *v == Some(Validity::BeyondMuscles))
            .collect();
        for (a, b) in sweep::spans_where(&c.x_deg, &beyond) {
            pui.add(
                Span::new("beyond the model's muscles", a..=b)
                    .fill(Color32::from_rgba_unmultiplied(230, 150, 40, 36)),
            );
        }
        for (a, b) in sweep::infeasible_spans(&c.x_deg, &c.sols) {
            pui.add(
                Span::new("no equilibrium", a..=b)
                    .fill(Color32::from_rgba_unmultiplied(200, 60, 60, 40)),
            );
        }
    }
    for (si, s) in sweep::series_as(model, &c.sols, reading)
        .into_iter()
        .enumerate()
    {
        let (keep, color) = match s.kind {
            ForceKind::Muscle => {
                let i = model.muscle_id(&s.name).map_or(usize::MAX, |m| m.index());
                (
                    pi == 1 && shown.get(i).copied().unwrap_or(false),
                    muscle_color(i),
                )
            }
            _ => (pi == 0, reaction_color(si)),
        };
        if !keep {
            continue;
        }
        let name = if dashed {
            format!("{} · {}", s.name, c.key.criterion.label())
        } else {
            s.name.clone()
        };
        for (k, run) in sweep::runs(&c.x_deg, &s.values).into_iter().enumerate() {
            let mut line = Line::new(name.clone(), run)
                .color(color)
                .width(if dashed { 1.2 } else { 1.8 })
                .id((name.as_str(), k));
            if dashed {
                line = line.style(LineStyle::dashed_dense());
            }
            pui.line(line);
        }
    }
}

/// The empty plot `pi` (0 reactions, 1 muscles) of `angle`'s figure: the
/// angle's whole range, the common force axis, no zoom or drag (a click
/// sets the angle).
fn plot_frame<'a>(
    id: &'a str,
    model: &Model,
    angle: Angle,
    range: &AxisRange,
    pi: usize,
    what: &str,
    height: f32,
) -> Plot<'a> {
    let r = model.range(angle);
    Plot::new(id)
        .height(height)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .allow_double_click_reset(false)
        .default_x_bounds(r.min_deg, r.max_deg)
        .default_y_bounds(
            range.lo_n - 0.05 * (range.hi_n - range.lo_n),
            range.hi_n * 1.08,
        )
        .x_axis_label(if pi == 1 {
            format!("{} (°)", angle.symbol())
        } else {
            String::new()
        })
        .y_axis_label(format!("{what}, N"))
        .y_axis_min_width(40.0)
        .x_grid_spacer(egui_plot::uniform_grid_spacer(|_| [5.0, 15.0, 45.0]))
        .y_grid_spacer(egui_plot::uniform_grid_spacer(|g| {
            force_steps(g.base_step_size, g.bounds.1 - g.bounds.0)
        }))
}
