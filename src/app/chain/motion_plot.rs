//! The motion mode's plot: one quantity against time (the head's
//! extension or retraction, NIC or Nkm with its threshold, every joint's
//! compression or shear, T1's pulse), the current instant marked; a click
//! or a drag on it moves the instant.

use egui::{Color32, RichText};
use egui_plot::{HLine, Line, VLine};

use super::motion::Quantity;
use super::ChainState;
use crate::core::chain::injury::{NIC_THRESHOLD_M2_S2, NKM_THRESHOLD};
use crate::core::chain::run::MotionRun;
use crate::core::report::chain::{is_welded, joint_label};

impl ChainState {
    /// The joints the plot draws: (index into a run's reactions, label).
    fn motion_joints(&self) -> Vec<(usize, String)> {
        let Some(run) = self.motion.ok_run() else {
            return Vec::new();
        };
        run.loads.first().map_or_else(Vec::new, |l| {
            l.reactions
                .iter()
                .enumerate()
                .filter(|(_, r)| !is_welded(&self.model, r.child))
                .map(|(i, r)| {
                    let label = joint_label(&self.model, r.child);
                    (i, label.split(' ').next().unwrap_or_default().to_string())
                })
                .collect()
        })
    }

    /// The plot panel in motion mode.
    pub fn motion_plot(&mut self, ui: &mut egui::Ui) {
        let mut csv = false;
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new("Against time").strong());
            for q in Quantity::ALL {
                ui.selectable_value(&mut self.motion.quantity, q, q.label());
            }
            csv = ui
                .small_button("CSV")
                .on_hover_text("save the whole motion: every coordinate, the head, NIC, Nkm and every joint, one row per millisecond")
                .clicked();
        });
        self.plot.csv_wanted |= csv;
        let joints = self.motion_joints();
        let Some(run) = self.motion.ok_run() else {
            ui.label("no run to plot");
            return;
        };
        let q = self.motion.quantity;
        let series: Vec<(String, usize)> = match q {
            Quantity::Compression | Quantity::Shear => {
                joints.iter().map(|(j, l)| (l.clone(), *j)).collect()
            }
            _ => vec![(q.label().to_string(), 0)],
        };
        let t_now = self.motion.t_s;
        let i_now = run
            .trajectory
            .time_s
            .partition_point(|t| *t <= t_now)
            .max(1)
            - 1;
        let readout: Vec<String> = series
            .iter()
            .take(3)
            .map(|(name, j)| format!("{name} {:.1}", value_at(run, q, i_now, *j)))
            .collect();
        ui.label(
            RichText::new(format!(
                "at {:.0} ms: {}{}  ·  click or drag on the plot to move the instant",
                t_now * 1000.0,
                readout.join(" · "),
                if series.len() > 3 { " …" } else { "" }
            ))
            .small(),
        );
        let clicked = draw_plot(ui, run, q, &series, t_now);
        if let Some(at_s) = clicked {
            let end = self.motion.duration_s();
            self.motion.playing = false;
            self.motion.t_s = at_s.clamp(0.0, end);
        }
    }
}
/// The plot of `q` against time with the instant `t_now` marked.
///
/// Returns: the instant a click or a drag on it asks for (s).
fn draw_plot(
    ui: &mut egui::Ui,
    run: &MotionRun,
    q: Quantity,
    series: &[(String, usize)],
    t_now: f64,
) -> Option<f64> {
    let height = (ui.available_height() - 8.0).max(80.0);
    let times = &run.trajectory.time_s;
    let threshold = match q {
        Quantity::Nic => Some(("NIC threshold (Boström 1996)", NIC_THRESHOLD_M2_S2)),
        Quantity::Nkm => Some(("Nkm threshold (Schmitt 2002)", NKM_THRESHOLD)),
        _ => None,
    };
    let response =
        super::plot::fixed_plot("hyoid motion", height, "t (ms)", q.label()).show(ui, |p| {
            for (s, (name, j)) in series.iter().enumerate() {
                let pts: Vec<[f64; 2]> = times
                    .iter()
                    .enumerate()
                    .map(|(i, t)| [t * 1000.0, value_at(run, q, i, *j)])
                    .collect();
                p.line(Line::new(name.as_str(), pts).color(super::plot::series_color(s)));
            }
            if let Some((name, y)) = threshold {
                p.add(HLine::new(name, y).color(Color32::from_rgb(230, 90, 70)));
            }
            p.add(VLine::new("now", t_now * 1000.0).color(Color32::YELLOW));
            p.pointer_coordinate()
        });
    let r = &response.response;
    if r.clicked() || r.dragged() {
        return response.inner.map(|at| at.x / 1000.0);
    }
    None
}

/// A value of the run at output `i` for the plot and the readout.
pub fn value_at(run: &MotionRun, q: Quantity, i: usize, joint: usize) -> f64 {
    match q {
        Quantity::HeadExtension => run.head.get(i).map_or(0.0, |h| h.extension_deg),
        Quantity::Retraction => run.head.get(i).map_or(0.0, |h| h.retraction_mm),
        Quantity::Nic => run.nic_m2_s2.get(i).copied().unwrap_or(0.0),
        Quantity::Nkm => run.nkm.get(i).map_or(0.0, |n| n.value),
        Quantity::Compression => run.loads[i].joint_loads[joint].compression_n,
        Quantity::Shear => run.loads[i].joint_loads[joint].shear_ap_n,
        Quantity::Pulse => {
            let a = run
                .request
                .pulse
                .pulse()
                .acceleration_g(run.trajectory.time_s[i]);
            a.x + a.z
        }
    }
}
