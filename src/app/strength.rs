//! The strength window: the largest moment the neck's muscles can exert on
//! the head in the sliders' pose, every joint in balance (core::strength),
//! as a table of the six principal directions and a polar chart per plane
//! against the measured bands (docs/validation.md §Strength).

use egui::RichText;
use egui_plot::{Line, Plot, PlotPoint, PlotPoints, Points, Text};

use super::widgets::palette;
use super::Inputs;
use crate::core::model::Model;
use crate::core::strength::{measured, DirectionStrength, Plane, Principal, Push, StrengthSetup};

/// Directions per polar chart.
const PER_PLANE: usize = 48;

/// The strength of one pose, computed once per change of the inputs.
struct Computed {
    for_inputs: Inputs,
    principal: Vec<DirectionStrength>,
    /// Per plane: the strength (N·m) at each of `PER_PLANE` angles.
    planes: Vec<(Plane, Vec<Option<f64>>)>,
    error: Option<String>,
}

/// The window's state.
#[derive(Default)]
pub struct StrengthPanel {
    pub open: bool,
    computed: Option<Computed>,
}

impl StrengthPanel {
    /// Recomputes if the inputs changed since the last time.
    fn update(&mut self, model: &Model, inputs: &Inputs) {
        if self
            .computed
            .as_ref()
            .is_some_and(|c| c.for_inputs == *inputs)
        {
            return;
        }
        let setup = StrengthSetup::new(
            model,
            inputs.pose(),
            inputs.loads(),
            &inputs.options,
            Push::Moment,
        );
        self.computed = Some(match setup {
            Ok(s) => Computed {
                for_inputs: *inputs,
                principal: Principal::ALL.iter().map(|p| s.principal(*p)).collect(),
                planes: Plane::ALL
                    .iter()
                    .map(|pl| {
                        let v = pl
                            .directions(PER_PLANE)
                            .iter()
                            .map(|u| s.chain_only(*u).ok())
                            .collect();
                        (*pl, v)
                    })
                    .collect(),
                error: None,
            },
            Err(e) => Computed {
                for_inputs: *inputs,
                principal: Vec::new(),
                planes: Vec::new(),
                error: Some(e.to_string()),
            },
        });
    }

    /// The window's contents.
    pub fn show(&mut self, ui: &mut egui::Ui, model: &Model, inputs: &Inputs) {
        self.update(model, inputs);
        let Some(c) = &self.computed else { return };
        ui.label(
            "The largest moment the muscles can exert on the head in this pose, as a dynamometer measures it: \
             every joint (C0–C1, C2–C3, C7–T1) in balance, each muscle at most at its capacity, the head's own weight included.",
        );
        if let Some(e) = &c.error {
            ui.colored_label(palette::WARNING, e);
            return;
        }
        principal_table(ui, model, &c.principal);
        ui.add_space(6.0);
        ui.horizontal_wrapped(|ui| {
            for (plane, values) in &c.planes {
                ui.vertical(|ui| polar_chart(ui, *plane, values));
            }
        });
        ui.label(
            RichText::new("Blue: the model's strength in each direction (N·m). Grey bars: measured mean ± SD (Fice et al. 2014, Vasavada et al. 2001). docs/validation.md explains the difference.")
                .small(),
        );
    }
}

/// The six principal directions: strength, where it is limited, measured.
fn principal_table(ui: &mut egui::Ui, model: &Model, rows: &[DirectionStrength]) {
    egui::Grid::new("strength table")
        .striped(true)
        .show(ui, |ui| {
            for h in [
                "direction",
                "model (N·m)",
                "measured (N·m)",
                "limited at",
                "by",
            ] {
                ui.label(RichText::new(h).strong());
            }
            ui.end_row();
            for d in rows {
                let Some(p) = d.principal else { continue };
                ui.label(p.label());
                match d.chain_nm() {
                    Some(v) => ui.label(format!("{v:.1}")),
                    None => ui.colored_label(palette::WARNING, "cannot hold the pose"),
                };
                let m: Vec<String> = measured(p)
                    .filter(|m| m.sd_nm.is_some())
                    .map(|m| m.value_label())
                    .collect();
                ui.label(m.join(", "));
                ui.label(match (&d.chain, d.limiting_joint) {
                    (Err(_), _) => "—".to_string(),
                    (Ok(_), Some(k)) => model.steps[k].reaction.label.clone(),
                    (Ok(_), None) => "several joints".to_string(),
                });
                let by: Vec<&str> = d
                    .limiting_muscles
                    .iter()
                    .map(|m| model.muscles[*m].label.as_str())
                    .collect();
                ui.label(if by.is_empty() {
                    "—".to_string()
                } else {
                    by.join(" + ")
                });
                ui.end_row();
            }
        });
}

/// One plane's envelope against the measured bands.
fn polar_chart(ui: &mut egui::Ui, plane: Plane, values: &[Option<f64>]) {
    let n = values.len().max(1);
    let mut envelope: Vec<[f64; 2]> = values
        .iter()
        .enumerate()
        .filter_map(|(i, v)| {
            let th = std::f64::consts::TAU * i as f64 / n as f64;
            v.map(|r| [r * th.cos(), r * th.sin()])
        })
        .collect();
    if let Some(first) = envelope.first().copied() {
        envelope.push(first);
    }
    ui.label(RichText::new(plane.label()).small());
    Plot::new(("strength polar", plane.label()))
        .width(235.0)
        .height(235.0)
        .data_aspect(1.0)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .show_axes([false, false])
        .show_grid([false, false])
        .include_x(-88.0)
        .include_x(88.0)
        .include_y(-75.0)
        .include_y(75.0)
        .show(ui, |plot| {
            rings_and_axes(plot, plane);
            measured_bands(plot, plane);
            plot.line(
                Line::new("model", PlotPoints::from(envelope))
                    .color(palette::MODEL)
                    .width(2.0),
            );
        });
}

/// Rings at 20, 40, 60 N·m and the plane's two axes, named at both ends.
fn rings_and_axes(plot: &mut egui_plot::PlotUi, plane: Plane) {
    for ring in [20.0, 40.0, 60.0] {
        let pts: Vec<[f64; 2]> = (0..=72)
            .map(|i| {
                let th = std::f64::consts::TAU * i as f64 / 72.0;
                [ring * th.cos(), ring * th.sin()]
            })
            .collect();
        plot.line(
            Line::new("rings", PlotPoints::from(pts))
                .color(palette::GRID)
                .width(0.8),
        );
        let at = ring * std::f64::consts::FRAC_1_SQRT_2;
        plot.text(
            Text::new(
                "rings",
                PlotPoint::new(at, at),
                RichText::new(format!("{ring:.0} N·m")).small(),
            )
            .color(palette::GRID_LABEL),
        );
    }
    let (a, b) = plane.axes();
    for (x, y, p) in [(1.0, 0.0, a), (0.0, 1.0, b)] {
        plot.line(
            Line::new(
                "axes",
                PlotPoints::from(vec![[-70.0 * x, -70.0 * y], [70.0 * x, 70.0 * y]]),
            )
            .color(palette::GRID)
            .width(0.8),
        );
        let opposite = Principal::ALL
            .into_iter()
            .find(|q| q.moment_dir() == -p.moment_dir())
            .unwrap_or(p);
        for (sign, q) in [(1.0, p), (-1.0, opposite)] {
            let pos = PlotPoint::new(
                sign * x * 60.0,
                sign * y * 70.0 + if y == 0.0 { 6.0 } else { 0.0 },
            );
            plot.text(
                Text::new("axes", pos, RichText::new(q.short_label()).small())
                    .color(palette::GRID_LABEL),
            );
        }
    }
}

/// The measured mean ± SD of each principal direction in the plane.
fn measured_bands(plot: &mut egui_plot::PlotUi, plane: Plane) {
    let (a, b) = plane.axes();
    for p in Principal::ALL {
        let u = p.moment_dir();
        let (ca, cb) = (u.dot(a.moment_dir()), u.dot(b.moment_dir()));
        if ca.abs() + cb.abs() < 0.5 {
            continue;
        }
        for m in measured(p) {
            let Some(sd) = m.sd_nm else { continue };
            let seg = vec![
                [ca * (m.mean_nm - sd), cb * (m.mean_nm - sd)],
                [ca * (m.mean_nm + sd), cb * (m.mean_nm + sd)],
            ];
            plot.line(
                Line::new("measured", PlotPoints::from(seg))
                    .color(palette::MEASURED)
                    .width(6.0),
            );
            plot.points(
                Points::new("measured mean", vec![[ca * m.mean_nm, cb * m.mean_nm]])
                    .color(palette::MEASURED_MEAN)
                    .radius(3.0),
            );
        }
    }
}
