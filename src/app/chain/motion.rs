//! The chain model's motion mode: pick a scenario (a rear impact, a
//! pilot's G onset, an ejection), run it (`core::chain::run`), and watch
//! it in slow motion — the body, the muscles and the joint-load arrows at
//! the current instant, a time scrubber, play/pause/step, and plots
//! against time (`motion_plot`) with the instant marked; the frame of an
//! instant is `motion_frame`'s. The link keeps
//! it: `#model=hyoid12&scenario=rear8&t=0.12&speed=0.05`.

use egui::RichText;

use super::motion_frame::frame_at;
use super::ChainState;
use crate::core::chain::injury::{NIC_THRESHOLD_M2_S2, NKM_THRESHOLD};
use crate::core::chain::limits::DEFAULT_LIMITS;
use crate::core::chain::model::ChainModel;
use crate::core::chain::restraint::HeadRestraint;
use crate::core::chain::run::{run_motion, MotionRequest, MotionRun};
use crate::core::chain::scenario::{Start, SCENARIOS};

/// The playback speeds offered: (factor of real time, label).
pub const SPEEDS: [(f64, &str); 5] = [
    (0.05, "1/20 ×"),
    (0.1, "1/10 ×"),
    (0.25, "1/4 ×"),
    (0.5, "1/2 ×"),
    (1.0, "1 ×"),
];

/// What the motion plot draws against time.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    HeadExtension,
    Retraction,
    Nic,
    Nkm,
    Compression,
    Shear,
    Pulse,
}

impl Quantity {
    pub const ALL: [Quantity; 7] = [
        Quantity::HeadExtension,
        Quantity::Retraction,
        Quantity::Nic,
        Quantity::Nkm,
        Quantity::Compression,
        Quantity::Shear,
        Quantity::Pulse,
    ];

    /// Its label on its button and its plot's y axis.
    pub fn label(self) -> &'static str {
        match self {
            Quantity::HeadExtension => "head extension (°)",
            Quantity::Retraction => "head retraction (mm)",
            Quantity::Nic => "NIC (m²/s²)",
            Quantity::Nkm => "Nkm",
            Quantity::Compression => "joint compression (N)",
            Quantity::Shear => "joint AP shear (N)",
            Quantity::Pulse => "T1's pulse (G)",
        }
    }
}

/// What a run was computed for: the scenario, the start, the limits.
type RunKey = (usize, Start, bool, Option<[f64; 2]>);

/// The motion mode's state.
pub struct MotionMode {
    pub open: bool,
    /// Its scenario, an index into [`SCENARIOS`].
    pub scenario: usize,
    pub start: Start,
    pub limits: bool,
    /// A head restraint's backset and height (mm), or none; and the values
    /// its sliders show while one is dragged (applied on release: each is
    /// a new run).
    pub restraint: Option<[f64; 2]>,
    pub restraint_edit: [f64; 2],
    /// The last run, or why it failed.
    pub run: Option<Result<MotionRun, String>>,
    run_for: Option<RunKey>,
    /// How long the last run took (ms).
    pub compute_ms: f64,
    /// The instant shown (s) and whether it advances.
    pub t_s: f64,
    pub playing: bool,
    /// The playback speed, a factor of real time.
    pub speed: f64,
    pub quantity: Quantity,
    /// The instant the shown frame is of, and the run it is of.
    frame_for: Option<(f64, RunKey)>,
    /// A link named a scenario (applied once the link is read).
    pub(super) scenario_wanted: bool,
}

impl Default for MotionMode {
    fn default() -> Self {
        MotionMode {
            open: false,
            scenario: 0,
            start: Start::Excited,
            limits: true,
            restraint: None,
            restraint_edit: [40.0, 50.0],
            run: None,
            run_for: None,
            compute_ms: 0.0,
            t_s: 0.0,
            playing: false,
            speed: 0.05,
            quantity: Quantity::HeadExtension,
            frame_for: None,
            scenario_wanted: false,
        }
    }
}

impl MotionMode {
    fn key(&self) -> RunKey {
        (self.scenario, self.start, self.limits, self.restraint)
    }

    /// The scenario's name (`rear8`).
    pub fn scenario_name(&self) -> &'static str {
        SCENARIOS[self.scenario.min(SCENARIOS.len() - 1)].name
    }

    /// The run, when it ran.
    pub fn ok_run(&self) -> Option<&MotionRun> {
        self.run.as_ref()?.as_ref().ok()
    }

    /// The run's duration (s), 0 before it ran.
    pub fn duration_s(&self) -> f64 {
        self.ok_run()
            .and_then(|r| r.trajectory.time_s.last().copied())
            .unwrap_or(0.0)
    }

    /// Runs the scenario if its settings changed. Returns: whether it ran.
    pub fn ensure_run(&mut self, model: &ChainModel) -> bool {
        if self.run_for == Some(self.key()) {
            return false;
        }
        let mut request = MotionRequest::of(&SCENARIOS[self.scenario.min(SCENARIOS.len() - 1)]);
        request.start = self.start;
        request.limits = self.limits.then_some(DEFAULT_LIMITS);
        request.restraint = self.restraint.map(|[b, h]| HeadRestraint::new(b, h));
        let t = crate::app::study::now_s();
        self.run = Some(run_motion(model, request));
        self.compute_ms = (crate::app::study::now_s() - t) * 1e3;
        self.run_for = Some(self.key());
        self.t_s = self.t_s.clamp(0.0, self.duration_s());
        self.frame_for = None;
        true
    }

    /// Advances the instant by `dt_s` of real time at the speed; stops at
    /// the end. Returns: whether it is still playing.
    pub fn advance(&mut self, dt_s: f64) -> bool {
        if !(self.open && self.playing) {
            return false;
        }
        if self.run_for != Some(self.key()) {
            // Not run yet (this frame's update runs it): nothing to move.
            return true;
        }
        let end = self.duration_s();
        self.t_s = (self.t_s + dt_s.clamp(0.0, 0.1) * self.speed).min(end);
        if self.t_s >= end {
            self.playing = false;
        }
        true
    }

    /// The output step of the run (s).
    fn step_s(&self) -> f64 {
        self.ok_run().map_or(0.001, |r| r.request.dt_out_s)
    }

    /// The link's settings of motion mode (none when it is off): the
    /// scenario, what differs from the defaults, and the instant unless it
    /// plays.
    pub fn link_parts(&self) -> Vec<String> {
        if !self.open {
            return Vec::new();
        }
        let d = MotionMode::default();
        let mut parts = vec![format!("scenario={}", self.scenario_name())];
        if self.start != d.start {
            parts.push(format!("start={}", self.start.name()));
        }
        if self.limits != d.limits {
            parts.push(format!("limits={}", u8::from(self.limits)));
        }
        if let Some([b, h]) = self.restraint {
            let f = crate::app::hash::fmt;
            parts.push(format!("restraint={},{}", f(b), f(h)));
        }
        if !self.playing {
            parts.push(format!("t={}", crate::app::hash::fmt(self.t_s)));
        }
        if self.speed != d.speed {
            parts.push(format!("speed={}", crate::app::hash::fmt(self.speed)));
        }
        parts
    }

    /// Whether the frame shown is out of date.
    fn frame_stale(&self) -> bool {
        self.frame_for != Some((self.t_s, self.key()))
    }
}

impl ChainState {
    /// Runs and builds the frame of the instant, when motion mode is on.
    ///
    /// Returns: whether the frame changed.
    pub(super) fn update_motion(&mut self) -> bool {
        let ran = self.motion.ensure_run(&self.model);
        if !ran && !self.motion.frame_stale() {
            return false;
        }
        self.solved = match &self.motion.run {
            Some(Ok(run)) => Ok(frame_at(&self.model, run, self.motion.t_s)),
            Some(Err(e)) => Err(e.clone()),
            None => Err("not run yet".into()),
        };
        self.motion.frame_for = Some((self.motion.t_s, self.motion.key()));
        self.solve_count += 1;
        true
    }

    /// Turns motion mode on (running its scenario, the plots open, playing
    /// from the start) or off (back to the pose it left).
    pub fn set_motion(&mut self, open: bool) {
        if open && !self.motion.open {
            self.motion.t_s = 0.0;
            self.motion.playing = true;
            self.plot.open = true;
        }
        self.motion.open = open;
        self.motion.frame_for = None;
        self.solved_for = None;
    }

    /// The caption of the forces panel in motion mode.
    pub fn motion_caption(&self) -> Option<String> {
        if !self.motion.open {
            return None;
        }
        let run = self.motion.ok_run()?;
        Some(format!(
            "{} at t = {:.0} ms (forward dynamics): {}; the joint loads include the bodies' inertia",
            self.motion.scenario_name(),
            self.motion.t_s * 1000.0,
            run.request.muscles_words()
        ))
    }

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
        let m = &mut self.motion;
        {
            let label = ui.label("scenario");
            egui::ComboBox::from_id_salt("scenario")
                .width(250.0)
                .selected_text(SCENARIOS[m.scenario].title)
                .show_ui(ui, |ui| {
                    for (i, s) in SCENARIOS.iter().enumerate() {
                        ui.selectable_value(&mut m.scenario, i, s.title)
                            .on_hover_text(s.source);
                    }
                })
                .response
                .labelled_by(label.id);
        }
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
