//! The chain model's motion mode: pick a scenario (a rear impact, a
//! pilot's G onset, an ejection), run it (`core::chain::run`), and watch
//! it in slow motion — the body, the muscles and the joint-load arrows at
//! the current instant, a time scrubber, play/pause/step, and plots
//! against time (`motion_plot`) with the instant marked; the frame of an
//! instant is `motion_frame`'s. The link keeps
//! it: `#model=hyoid12&scenario=rear8&t=0.12&speed=0.05`.

use super::motion_frame::frame_at;
use super::ChainState;
use crate::core::chain::limits::DEFAULT_LIMITS;
use crate::core::chain::model::ChainModel;
use crate::core::chain::restraint::HeadRestraint;
use crate::core::chain::run::{run_motion, MotionRequest, MotionRun, PulseSource};
use crate::core::chain::scenario::{Start, SCENARIOS};
use crate::core::chain::simulate::{parse_pulse_csv, Pulse, PulseSample, MAX_DURATION_S};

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
type RunKey = (usize, Start, bool, Option<[f64; 2]>, u64);

/// The scenario index of a dropped pulse file (after the named ones).
pub const CUSTOM: usize = SCENARIOS.len();

/// A pulse from a file dropped on the window.
#[derive(Debug, Clone, PartialEq)]
pub struct CustomPulse {
    pub name: String,
    pub samples: Vec<PulseSample>,
    /// How many files were dropped before (a new one runs again).
    generation: u64,
}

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
    /// A pulse file dropped on the window, if any (scenario [`CUSTOM`]).
    pub custom: Option<CustomPulse>,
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
            custom: None,
        }
    }
}

impl MotionMode {
    fn key(&self) -> RunKey {
        let generation = match (self.scenario, &self.custom) {
            (CUSTOM, Some(c)) => c.generation,
            _ => 0,
        };
        (
            self.scenario,
            self.start,
            self.limits,
            self.restraint,
            generation,
        )
    }

    /// The scenario's name (`rear8`).
    pub fn scenario_name(&self) -> &'static str {
        match self.scenario {
            CUSTOM => "pulse-file",
            i => SCENARIOS[i.min(SCENARIOS.len() - 1)].name,
        }
    }

    /// Takes a dropped pulse file (`t_s,forward_g[,up_g[,t1_extension_rad_s2]]`) as the motion
    /// to run.
    ///
    /// Returns: what it read, in words, or the file's first problem
    /// (`NAME:LINE: …`); the motion shown stays then.
    pub fn load_pulse(&mut self, name: &str, text: &str) -> Result<String, String> {
        let samples = parse_pulse_csv(text, name)?;
        let generation = self.custom.as_ref().map_or(1, |c| c.generation + 1);
        let dv = Pulse::Table(&samples).delta_v_m_s(9.80665, f64::INFINITY);
        let summary = format!(
            "{name}: {} samples to {:.3} s, Δv {:.1} km/h forward and {:.1} km/h up; a link cannot carry a dropped pulse",
            samples.len(),
            samples.last().map_or(0.0, |s| s.t_s),
            dv.x * 3.6,
            dv.z * 3.6
        );
        self.custom = Some(CustomPulse {
            name: name.to_string(),
            samples,
            generation,
        });
        self.scenario = CUSTOM;
        Ok(summary)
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
        let mut request = match (self.scenario, &self.custom) {
            (CUSTOM, Some(c)) => MotionRequest {
                scenario: None,
                pulse: PulseSource::Table(c.samples.clone()),
                duration_s: (c.samples.last().map_or(0.0, |s| s.t_s) + 0.2)
                    .clamp(0.05, MAX_DURATION_S),
                helmet_kg: 0.0,
                ..MotionRequest::of(&SCENARIOS[0])
            },
            (i, _) => MotionRequest::of(&SCENARIOS[i.min(SCENARIOS.len() - 1)]),
        };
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
    pub(super) fn step_s(&self) -> f64 {
        self.ok_run().map_or(0.001, |r| r.request.dt_out_s)
    }

    /// The link's settings of motion mode (none when it is off): the
    /// scenario, what differs from the defaults, and the instant unless it
    /// plays.
    pub fn link_parts(&self) -> Vec<String> {
        if !self.open || self.scenario == CUSTOM {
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
            run.muscles_words
        ))
    }
}
