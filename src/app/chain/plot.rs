//! The chain model's plot: sweep one control — β, α or γ combined, or one
//! coordinate — over its range with the others held, and draw each muscle
//! group's total force and each joint's reaction against it. A pose beyond
//! the model's strength breaks the lines and is shaded.

use egui::{Color32, RichText};
use egui_plot::{Legend, Line, Plot, Span, VLine};

use super::{solve_at, ChainState};
use crate::core::chain::model::ChainModel;
use crate::core::chain::pose::HeadAngles;
use crate::core::chain::statics::{ChainLoads, ChainOptions};
use crate::core::report::chain::{is_welded, joint_label};

/// Poses per sweep.
pub const SWEEP_POSES: usize = 61;

/// What a sweep varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Swept {
    /// β, α or γ of the combined control (0, 1, 2).
    Head(usize),
    /// One coordinate.
    Coordinate(usize),
}

/// One sweep's results: per pose the swept value and, where solved, the
/// group totals and joint forces.
#[derive(Debug, Clone, Default)]
pub struct Sweep {
    pub x_deg: Vec<f64>,
    /// Per pose: β, α, γ of the combined control and the coordinates (°).
    pub poses: Vec<([f64; 3], Vec<f64>)>,
    pub groups: Vec<String>,
    pub joints: Vec<String>,
    /// Per pose: `None` beyond the model's strength.
    pub group_n: Vec<Option<Vec<f64>>>,
    pub joint_n: Vec<Option<Vec<f64>>>,
}

/// What a sweep was computed for: the swept control, the coordinates and
/// head angles it held, the loads and the options.
type SweepKey = (Swept, Vec<f64>, [f64; 3], ChainLoads, ChainOptions);

/// The plot panel's state.
pub struct ChainPlot {
    pub open: bool,
    pub swept: Swept,
    /// The inputs of the last sweep (what it held, the load).
    computed_for: Option<SweepKey>,
    pub sweep: Sweep,
    /// How long the last sweep took, ms.
    pub compute_ms: f64,
    /// The CSV button was pressed (the app saves it).
    pub csv_wanted: bool,
}

impl ChainPlot {
    pub fn new(_model: &ChainModel) -> ChainPlot {
        ChainPlot {
            open: false,
            swept: Swept::Head(0),
            computed_for: None,
            sweep: Sweep::default(),
            compute_ms: 0.0,
            csv_wanted: false,
        }
    }
}

/// The muscle groups in the model's order.
fn groups(model: &ChainModel) -> Vec<String> {
    let mut g: Vec<String> = Vec::new();
    for m in &model.muscles {
        if !g.contains(&m.group) {
            g.push(m.group.clone());
        }
    }
    g
}

/// The coordinates (degrees) with `swept` at `x`, the rest held; `None`
/// where the split cannot place the head.
fn pose_at(
    head: Option<&HeadAngles>,
    swept: Swept,
    x: f64,
    q_deg: &[f64],
    head_deg: [f64; 3],
) -> Option<Vec<f64>> {
    match (swept, head) {
        (Swept::Head(k), Some(h)) => {
            let mut d = head_deg;
            d[k] = x;
            h.coordinates(d[0], d[1], d[2])
                .ok()
                .map(|q| q.iter().map(|r| r.to_degrees()).collect())
        }
        (Swept::Coordinate(k), _) => {
            let mut q = q_deg.to_vec();
            q[k] = x;
            Some(q)
        }
        _ => None,
    }
}

/// Sweeps `swept` over its range, the rest held at `q_deg` / `head_deg`.
pub fn sweep(
    model: &ChainModel,
    head: Option<&HeadAngles>,
    swept: Swept,
    q_deg: &[f64],
    head_deg: [f64; 3],
    loads: &ChainLoads,
    options: &ChainOptions,
) -> Sweep {
    let names = groups(model);
    let (lo, hi) = match (swept, head) {
        (Swept::Head(k), Some(h)) => h.ranges_deg[k],
        (Swept::Coordinate(k), _) => {
            let c = &model.coordinates[k];
            (c.min_rad.to_degrees(), c.max_rad.to_degrees())
        }
        (Swept::Head(_), None) => (0.0, 0.0),
    };
    let mut out = Sweep {
        groups: names.clone(),
        ..Sweep::default()
    };
    for i in 0..SWEEP_POSES {
        let x = lo + (hi - lo) * i as f64 / (SWEEP_POSES - 1) as f64;
        let q = pose_at(head, swept, x, q_deg, head_deg);
        let mut angles = head_deg;
        if let Swept::Head(k) = swept {
            angles[k] = x;
        }
        out.poses
            .push((angles, q.clone().unwrap_or_else(|| q_deg.to_vec())));
        let solved = q.and_then(|q| solve_at(model, &q, loads, options).ok());
        out.x_deg.push(x);
        match solved {
            Some(s) => {
                let moving = s.reactions.iter().filter(|r| !is_welded(model, r.child));
                if out.joints.is_empty() {
                    out.joints = moving
                        .clone()
                        .map(|r| joint_label(model, r.child))
                        .collect();
                }
                let g = names
                    .iter()
                    .map(|n| {
                        model
                            .muscles
                            .iter()
                            .zip(&s.solution.force_n)
                            .filter(|(m, _)| &m.group == n)
                            .map(|(_, f)| f)
                            .sum()
                    })
                    .collect();
                out.group_n.push(Some(g));
                out.joint_n.push(Some(
                    s.reactions.iter().map(|r| r.force_n.length()).collect(),
                ));
            }
            None => {
                out.group_n.push(None);
                out.joint_n.push(None);
            }
        }
    }
    out
}

/// A distinct colour for series `i`.
pub(super) fn series_color(i: usize) -> Color32 {
    const C: [[u8; 3]; 12] = [
        [230, 90, 70],
        [240, 170, 60],
        [220, 220, 90],
        [120, 210, 110],
        [80, 190, 200],
        [90, 140, 240],
        [170, 110, 230],
        [230, 110, 190],
        [200, 200, 200],
        [150, 110, 70],
        [110, 160, 120],
        [250, 130, 120],
    ];
    let c = C[i % C.len()];
    Color32::from_rgb(c[0], c[1], c[2])
}

impl ChainState {
    /// The current sweep as CSV: the columns of `neckload --model-name
    /// hyoid12 sweep` (every muscle, every joint's force, compression and
    /// shear), one row per pose.
    pub fn sweep_csv(&mut self) -> String {
        use crate::core::report::chain::{chain_csv_header, chain_csv_row, csv_joint_names};
        self.update_plot();
        let joints = csv_joint_names(&self.model);
        let mut text = chain_csv_header(&self.model, &joints);
        for (angles, q_deg) in &self.plot.sweep.poses {
            let q: Vec<f64> = q_deg.iter().map(|d| d.to_radians()).collect();
            let solved = solve_at(&self.model, q_deg, &self.loads, &self.options).ok();
            let row = solved
                .as_ref()
                .map(|s| (&s.solution, s.reactions.as_slice()));
            text += &chain_csv_row(&self.model, *angles, &q, row, joints.len());
        }
        text
    }

    /// The name of the current sweep, for file names (`beta`, `pitch1`).
    pub fn swept_name(&self) -> String {
        match self.plot.swept {
            Swept::Head(k) => ["beta", "alpha", "gamma"][k].to_string(),
            Swept::Coordinate(k) => self.model.coordinates[k].name.clone(),
        }
    }

    /// Re-sweeps when what the sweep holds changed.
    pub fn update_plot(&mut self) {
        let key = (
            self.plot.swept,
            self.q_deg.clone(),
            self.head_deg,
            self.loads,
            self.options,
        );
        if self.plot.computed_for.as_ref() == Some(&key) {
            return;
        }
        let t = crate::app::study::now_s();
        self.plot.sweep = sweep(
            &self.model,
            self.head.as_ref(),
            self.plot.swept,
            &self.q_deg,
            self.head_deg,
            &self.loads,
            &self.options,
        );
        self.plot.compute_ms = (crate::app::study::now_s() - t) * 1e3;
        self.plot.computed_for = Some(key);
    }

    /// The swept value of the current pose.
    fn current_x(&self) -> f64 {
        match self.plot.swept {
            Swept::Head(k) => self.head_deg[k],
            Swept::Coordinate(k) => self.q_deg[k],
        }
    }

    /// The plot panel: the choice of what to sweep, then the two plots.
    pub fn plot_panel(&mut self, ui: &mut egui::Ui) {
        if self.motion.open {
            self.motion_plot(ui);
            return;
        }
        self.update_plot();
        let mut csv = false;
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new("Sweep").strong());
            for (k, s) in ["β", "α", "γ"].iter().enumerate() {
                ui.selectable_value(&mut self.plot.swept, Swept::Head(k), *s);
            }
            for (k, c) in self.model.coordinates.iter().enumerate() {
                ui.selectable_value(&mut self.plot.swept, Swept::Coordinate(k), &c.name)
                    .on_hover_text(&c.label);
            }
            let beyond = self.plot.sweep.group_n.iter().filter(|g| g.is_none()).count();
            ui.label(
                RichText::new(format!(
                    "{SWEEP_POSES} poses in {:.0} ms, the rest held; {beyond} beyond the model's strength (shaded); yellow: the current pose",
                    self.plot.compute_ms
                ))
                .small(),
            );
            csv = ui
                .small_button("CSV")
                .on_hover_text("save this sweep: every muscle and every joint, one row per pose")
                .clicked();
        });
        self.plot.csv_wanted |= csv;
        let x_name = match self.plot.swept {
            Swept::Head(k) => ["β", "α", "γ"][k].to_string(),
            Swept::Coordinate(k) => self.model.coordinates[k].name.clone(),
        };
        let height = (ui.available_height() - 8.0).max(80.0);
        let sw = &self.plot.sweep;
        let x_now = self.current_x();
        ui.columns(2, |cols| {
            sweep_plot(
                &mut cols[0],
                "hyoid groups",
                &format!("{x_name} (°)"),
                "muscle group total (N)",
                sw,
                &sw.groups,
                &sw.group_n,
                x_now,
                height,
            );
            sweep_plot(
                &mut cols[1],
                "hyoid joints",
                &format!("{x_name} (°)"),
                "joint reaction (N)",
                sw,
                &sw.joints,
                &sw.joint_n,
                x_now,
                height,
            );
        });
    }
}

/// One plot: a line per series, broken where a pose has no solution.
#[allow(clippy::too_many_arguments)]
fn sweep_plot(
    ui: &mut egui::Ui,
    id: &str,
    x_label: &str,
    y_label: &str,
    sw: &Sweep,
    names: &[String],
    values: &[Option<Vec<f64>>],
    x_now: f64,
    height: f32,
) {
    let (lo, hi) = (
        sw.x_deg.first().copied().unwrap_or(0.0),
        sw.x_deg.last().copied().unwrap_or(0.0),
    );
    fixed_plot(id, height, x_label, y_label)
        // The whole range, the poses beyond strength included.
        .include_x(lo)
        .include_x(hi)
        .show(ui, |p| {
            let step = sw
                .x_deg
                .get(1)
                .zip(sw.x_deg.first())
                .map_or(1.0, |(b, a)| b - a);
            for (i, v) in values.iter().enumerate() {
                if v.is_none() {
                    let x = sw.x_deg[i];
                    p.add(
                        Span::new("beyond strength", (x - step / 2.0)..=(x + step / 2.0))
                            .fill(Color32::from_rgba_unmultiplied(200, 120, 40, 40)),
                    );
                }
            }
            for (s, name) in names.iter().enumerate() {
                let mut run: Vec<[f64; 2]> = Vec::new();
                let color = series_color(s);
                let flush = |run: &mut Vec<[f64; 2]>, p: &mut egui_plot::PlotUi| {
                    if !run.is_empty() {
                        p.line(Line::new(name.as_str(), std::mem::take(run)).color(color));
                    }
                };
                for (x, v) in sw.x_deg.iter().zip(values) {
                    match v {
                        Some(v) => run.push([*x, v[s]]),
                        None => flush(&mut run, p),
                    }
                }
                flush(&mut run, p);
            }
            p.add(VLine::new("current pose", x_now).color(Color32::YELLOW));
        });
}

/// A chain model's plot as both its sweep and its motion plots draw it:
/// from zero up, its axes named, a small legend, and held in place (no
/// drag, zoom or scroll: a click sets the pose or the instant).
pub(super) fn fixed_plot<'a>(id: &str, height: f32, x_label: &str, y_label: &str) -> Plot<'a> {
    Plot::new(id.to_string())
        .height(height)
        .include_y(0.0)
        .x_axis_label(x_label.to_string())
        .y_axis_label(y_label.to_string())
        .legend(
            Legend::default()
                .background_alpha(0.55)
                .text_style(egui::TextStyle::Small),
        )
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
}
