//! Motion mode's controls: the scenario (or a dropped pulse file), the
//! muscles, the limits, the head restraint, playback and the run's
//! criteria against their thresholds.

use egui::RichText;

use super::motion::{CUSTOM, SPEEDS};
use super::ChainState;
use crate::core::chain::injury::{NIC_THRESHOLD_M2_S2, NKM_THRESHOLD};
use crate::core::chain::scenario::{Start, SCENARIOS};

impl ChainState {
    /// The motion controls at the top of the posture panel.
    pub fn motion_controls(&mut self, ui: &mut egui::Ui) {
        let mut open = self.motion.open;
        ui.checkbox(&mut open, RichText::new("Motion: a crash or a G onset").strong())
            .on_hover_text("forward dynamics: T1 is driven by the scenario's pulse, the neck and head follow (docs/model.md §HYOID dynamics)");
        if open != self.motion.open {
            self.set_motion(open);
        }
        if !self.motion.open {
            return;
        }
        let has_muscles = !self.model.muscles.is_empty();
        let m = &mut self.motion;
        {
            let label = ui.label("scenario");
            egui::ComboBox::from_id_salt("scenario")
                .width(250.0)
                .selected_text(match (m.scenario, &m.custom) {
                    (CUSTOM, Some(c)) => format!("pulse file {}", c.name),
                    (i, _) => SCENARIOS[i.min(SCENARIOS.len() - 1)].title.to_string(),
                })
                .show_ui(ui, |ui| {
                    for (i, s) in SCENARIOS.iter().enumerate() {
                        ui.selectable_value(&mut m.scenario, i, s.title)
                            .on_hover_text(s.source);
                    }
                    if let Some(c) = &m.custom {
                        ui.selectable_value(
                            &mut m.scenario,
                            CUSTOM,
                            format!("pulse file {}", c.name),
                        )
                        .on_hover_text("the pulse file dropped on the window");
                    }
                })
                .response
                .labelled_by(label.id);
            #[cfg(not(target_arch = "wasm32"))]
            ui.label(
                RichText::new(
                    "or drop a pulse CSV (t_s,forward_g[,up_g[,t1_extension_rad_s2]]) on the window",
                )
                .small(),
            );
        }
        // A model without muscles (the nine-body chain) has nothing to start.
        if has_muscles {
            ui.horizontal_wrapped(|ui| {
                ui.label("muscles");
                ui.selectable_value(&mut m.start, Start::Excited, "react")
                    .on_hover_text(Start::Excited.muscles_label());
                ui.selectable_value(&mut m.start, Start::Balanced, "hold")
                    .on_hover_text(Start::Balanced.muscles_label());
                ui.selectable_value(&mut m.start, Start::Rest, "off")
                    .on_hover_text(
                        "at rest in neutral with no muscle force: gravity folds the neck at once",
                    );
            });
        }
        ui.horizontal_wrapped(|ui| {
            ui.checkbox(&mut m.limits, "range limits")
                .on_hover_text("a stop at each end of every coordinate's range (docs/model.md §HYOID dynamics, \"Range limits\"); HYOID's file has none");
        });
        self.restraint_controls(ui);
        self.playback_controls(ui);
        self.motion_summary(ui);
    }

    /// The head restraint: on or off, its backset and height.
    fn restraint_controls(&mut self, ui: &mut egui::Ui) {
        let m = &mut self.motion;
        let mut on = m.restraint.is_some();
        ui.checkbox(&mut on, "head restraint")
            .on_hover_text("a pad on the seat behind the head: its backset (the gap to the back of the head) and its top's height above the head's centre of mass (docs/model.md §HYOID dynamics, \"Head restraint\")");
        if !on {
            m.restraint = None;
            return;
        }
        let mut commit = m.restraint.is_none();
        for (k, (label, lo, hi)) in [("backset", 0.0, 120.0), ("height", -150.0, 100.0)]
            .into_iter()
            .enumerate()
        {
            ui.horizontal(|ui| {
                ui.spacing_mut().slider_width = 140.0;
                let r = ui.add(
                    egui::Slider::new(&mut m.restraint_edit[k], lo..=hi)
                        .custom_formatter(|v, _| format!("{v:.0}"))
                        .suffix(" mm")
                        .step_by(5.0)
                        .text(label),
                );
                commit |= r.drag_stopped() || (r.changed() && !r.dragged());
            });
        }
        if commit {
            m.restraint = Some(m.restraint_edit);
        }
    }

    /// Play/pause, step, the speed and the time scrubber.
    fn playback_controls(&mut self, ui: &mut egui::Ui) {
        let step = self.motion.step_s();
        let end = self.motion.duration_s();
        let m = &mut self.motion;
        ui.horizontal_wrapped(|ui| {
            let text = if m.playing { "pause" } else { "play" };
            if ui.button(text).clicked() {
                if !m.playing && m.t_s >= end {
                    m.t_s = 0.0;
                }
                m.playing = !m.playing;
            }
            for (label, sign) in [("step −", -1.0), ("step +", 1.0)] {
                if ui
                    .button(label)
                    .on_hover_text(format!("one output step ({:.0} ms)", step * 1000.0))
                    .clicked()
                {
                    m.playing = false;
                    m.t_s = (m.t_s + sign * step).clamp(0.0, end);
                }
            }
            egui::ComboBox::from_id_salt("speed")
                .width(70.0)
                .selected_text(
                    SPEEDS
                        .iter()
                        .find(|(s, _)| *s == m.speed)
                        .map_or("?", |(_, l)| *l),
                )
                .show_ui(ui, |ui| {
                    for (s, label) in SPEEDS {
                        ui.selectable_value(&mut m.speed, s, label);
                    }
                })
                .response
                .on_hover_text("playback speed: 1/20 × shows 100 ms in 2 s");
        });
        let mut ms = m.t_s * 1000.0;
        ui.horizontal(|ui| {
            ui.spacing_mut().slider_width = 200.0;
            let r = ui.add(
                egui::Slider::new(&mut ms, 0.0..=end * 1000.0)
                    // Shown to the millisecond but not rounded: a
                    // rounded value would count as the user's change.
                    .custom_formatter(|v, _| format!("{v:.0}"))
                    .suffix(" ms")
                    .text("t"),
            );
            if r.changed() {
                m.playing = false;
                m.t_s = ms / 1000.0;
            }
        });
    }

    /// The run's criteria against their thresholds, and its range.
    fn motion_summary(&self, ui: &mut egui::Ui) {
        let m = &self.motion;
        let run = match &m.run {
            Some(Ok(r)) => r,
            Some(Err(e)) => {
                crate::app::widgets::warning(ui, &format!("the simulation stopped: {e}"));
                return;
            }
            None => return,
        };
        let mut lines = vec![
            format!(
                "{} s simulated in {:.0} ms ({} evaluations)",
                run.request.duration_s, m.compute_ms, run.trajectory.evaluations
            ),
            "shown relative to T1: the thorax stays put, the pulse acts as a field".to_string(),
        ];
        if let Some((nic, at)) = run.nic_max {
            lines.push(format!(
                "NIC max {nic:.1} m²/s² at {:.0} ms (threshold {NIC_THRESHOLD_M2_S2})",
                at * 1000.0
            ));
        }
        if let Some((n, at)) = run.nkm_max {
            lines.push(format!(
                "Nkm max {:.2} ({}) at {:.0} ms (threshold {NKM_THRESHOLD})",
                n.value,
                n.kind,
                at * 1000.0
            ));
        }
        if let Some((t, name)) = &run.leaves_range {
            lines.push(match run.request.limits {
                Some(_) => format!("{name} reaches its range limit at {:.0} ms", t * 1000.0),
                None => format!(
                    "{name} leaves its range at {:.0} ms: no limits hold it, and the motion after is no longer a neck's",
                    t * 1000.0
                ),
            });
        }
        for l in lines {
            ui.label(RichText::new(l).small());
        }
    }
}
