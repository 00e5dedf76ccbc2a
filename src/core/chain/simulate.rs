//! Forward simulation of a chain model: its equations of motion
//! (`dynamics`) integrated by Dormand–Prince 5(4) with an adaptive step
//! (the `ode_solvers` crate), under gravity and a pulse on T1 (the thorax
//! accelerated forward, as a rear impact does; a negative peak is a
//! frontal one), with the muscles off or at given tensions.
//!
//! Layer: analyses (tests/layers.rs reads this line).

use std::cell::RefCell;

use glam::DVec3;
use ode_solvers::{DVector, Dopri5, Rk4, System};

use super::dynamics::{acceleration_rad_s2, DynamicsError, MotionForces};
use super::limits::RangeLimits;
use super::model::ChainModel;
use super::statics::ChainLoads;

/// The integrator's tolerances: relative, and absolute in radians (and
/// rad/s). Chosen in docs/model.md §HYOID dynamics.
pub const RTOL: f64 = 1e-7;
pub const ATOL: f64 = 1e-9;

/// The longest simulation one call runs (s) and the finest output step.
pub const MAX_DURATION_S: f64 = 10.0;
pub const MIN_DT_OUT_S: f64 = 1e-5;

/// The largest pulse a simulation takes (G), either way.
pub const MAX_PULSE_G: f64 = 30.0;

/// The direction of a pulse on T1 in the thorax's frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PulseAxis {
    /// +x: T1 driven forward (a rear impact; a negative peak is a frontal
    /// one).
    Forward,
    /// +z: T1 driven up along the trunk (a pilot's +Gz, an ejection seat).
    Up,
}

impl PulseAxis {
    fn unit(self) -> DVec3 {
        match self {
            PulseAxis::Forward => DVec3::X,
            PulseAxis::Up => DVec3::Z,
        }
    }
}

/// One sample of a pulse table: T1's acceleration at a time (G, on top
/// of gravity's 1 G).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PulseSample {
    pub t_s: f64,
    pub forward_g: f64,
    pub up_g: f64,
}

/// T1's acceleration against time (G, in the thorax's frame, on top of
/// gravity's 1 G: the simulation's field is their sum).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Pulse<'a> {
    /// No pulse: gravity only.
    None,
    /// `peak_g · sin(π t / duration)` for `0 ≤ t ≤ duration`, then 0 (a
    /// sled's half-sine: 3.6 G for 100 ms is Δv = 8.1 km/h).
    HalfSine {
        peak_g: f64,
        duration_s: f64,
        axis: PulseAxis,
    },
    /// A ramp from 0 at t = 0 to `to_g` at `rise_s`, held after (a pilot's
    /// G onset: `to_g` 8 along `Up` takes 1 G to 9 G).
    Onset {
        to_g: f64,
        rise_s: f64,
        axis: PulseAxis,
    },
    /// Samples, times increasing: linear between them, 0 before the first
    /// and after the last (a pulse from a CSV file, [`parse_pulse_csv`]).
    Table(&'a [PulseSample]),
}

/// The JARI volunteers' rear impact: a 3.6 G, 100 ms half-sine on T1
/// (Δv 8.1 km/h).
pub const REAR_8_KM_H: Pulse<'static> = Pulse::HalfSine {
    peak_g: 3.6,
    duration_s: 0.1,
    axis: PulseAxis::Forward,
};

/// A pulse file's header, without and with the upward column.
pub const PULSE_HEADERS: [&str; 2] = ["t_s,forward_g", "t_s,forward_g,up_g"];

/// A pulse file's samples: a header `t_s,forward_g` (or
/// `t_s,forward_g,up_g`), then a line per sample, times strictly
/// increasing from 0 or later, at most [`MAX_DURATION_S`], accelerations
/// within ±[`MAX_PULSE_G`] G.
///
/// Returns: the samples, or the first problem as `ORIGIN:LINE: what to
/// change`.
pub fn parse_pulse_csv(text: &str, origin: &str) -> Result<Vec<PulseSample>, String> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let at = |i: usize| format!("{origin}:{}", i + 1);
    let columns = match lines.next() {
        Some((i, h)) => {
            let h = h.trim().replace(' ', "");
            match PULSE_HEADERS.iter().position(|x| *x == h) {
                Some(p) => p + 2,
                None => return Err(format!(
                    "{}: the header is {h:?}: write `t_s,forward_g` or `t_s,forward_g,up_g` (T1's acceleration in G, on top of gravity, against time in s; its rotation is not in yet)",
                    at(i),
                )),
            }
        }
        None => {
            return Err(format!(
                "{origin}: the pulse file is empty: write `t_s,forward_g` and a line per sample"
            ))
        }
    };
    let mut out: Vec<PulseSample> = Vec::new();
    for (i, l) in lines {
        let cells: Vec<&str> = l.split(',').map(str::trim).collect();
        if cells.len() != columns {
            return Err(format!(
                "{}: {} values: write {} per line, as the header",
                at(i),
                cells.len(),
                if columns == 2 {
                    "TIME_S,FORWARD_G"
                } else {
                    "TIME_S,FORWARD_G,UP_G"
                }
            ));
        }
        let values: Vec<f64> = cells.iter().filter_map(|c| c.parse::<f64>().ok()).collect();
        if values.len() != columns {
            return Err(format!("{}: {l:?} is not {columns} numbers", at(i)));
        }
        let t = values[0];
        if !(t.is_finite() && (0.0..=MAX_DURATION_S).contains(&t)) {
            return Err(format!(
                "{}: a time of {t} s: give one from 0 to {MAX_DURATION_S} s",
                at(i)
            ));
        }
        if let Some(g) = values[1..]
            .iter()
            .find(|g| !(g.is_finite() && g.abs() <= MAX_PULSE_G))
        {
            return Err(format!(
                "{}: {g} G: give one within ±{MAX_PULSE_G} G",
                at(i)
            ));
        }
        if out.last().is_some_and(|last| t <= last.t_s) {
            return Err(format!(
                "{}: the time {t} s does not come after the line before's",
                at(i)
            ));
        }
        out.push(PulseSample {
            t_s: t,
            forward_g: values[1],
            up_g: values.get(2).copied().unwrap_or(0.0),
        });
    }
    if out.len() < 2 {
        return Err(format!(
            "{origin}: {} samples: give at least two",
            out.len()
        ));
    }
    Ok(out)
}

impl Pulse<'_> {
    /// T1's acceleration at `t_s` (G, x forward, z up; on top of gravity).
    pub fn acceleration_g(&self, t_s: f64) -> DVec3 {
        match *self {
            Pulse::None => DVec3::ZERO,
            Pulse::HalfSine {
                peak_g,
                duration_s,
                axis,
            } => {
                if (0.0..=duration_s).contains(&t_s) {
                    axis.unit() * peak_g * (std::f64::consts::PI * t_s / duration_s).sin()
                } else {
                    DVec3::ZERO
                }
            }
            Pulse::Onset { to_g, rise_s, axis } => {
                axis.unit() * to_g * (t_s / rise_s).clamp(0.0, 1.0)
            }
            Pulse::Table(samples) => {
                let i = samples.partition_point(|s| s.t_s <= t_s);
                let g = |s: &PulseSample| DVec3::new(s.forward_g, 0.0, s.up_g);
                match (
                    i.checked_sub(1).and_then(|j| samples.get(j)),
                    samples.get(i),
                ) {
                    (Some(a), Some(b)) => g(a) + (g(b) - g(a)) * ((t_s - a.t_s) / (b.t_s - a.t_s)),
                    (Some(a), None) if t_s == a.t_s => g(a),
                    _ => DVec3::ZERO,
                }
            }
        }
    }

    /// T1's forward acceleration at `t_s` (G).
    pub fn forward_g(&self, t_s: f64) -> f64 {
        self.acceleration_g(t_s).x
    }

    /// The change of T1's velocity over the pulse, up to `until_s` (m/s,
    /// x forward, z up): a half-sine's `2 peak g T / π`.
    pub fn delta_v_m_s(&self, g_m_s2: f64, until_s: f64) -> DVec3 {
        match *self {
            Pulse::None => DVec3::ZERO,
            Pulse::HalfSine {
                peak_g,
                duration_s,
                axis,
            } => {
                let t = until_s.clamp(0.0, duration_s);
                let area = peak_g * duration_s / std::f64::consts::PI
                    * (1.0 - (std::f64::consts::PI * t / duration_s).cos());
                axis.unit() * area * g_m_s2
            }
            Pulse::Onset { to_g, rise_s, axis } => {
                let t = until_s.max(0.0);
                let area = if t <= rise_s {
                    0.5 * to_g * t * t / rise_s
                } else {
                    to_g * (t - 0.5 * rise_s)
                };
                axis.unit() * area * g_m_s2
            }
            Pulse::Table(samples) => {
                let area: DVec3 = samples
                    .windows(2)
                    .filter(|w| w[0].t_s < until_s)
                    .map(|w| {
                        let g = |s: &PulseSample| DVec3::new(s.forward_g, 0.0, s.up_g);
                        let end = w[1].t_s.min(until_s);
                        let at_end = g(&w[0])
                            + (g(&w[1]) - g(&w[0])) * ((end - w[0].t_s) / (w[1].t_s - w[0].t_s));
                        0.5 * (g(&w[0]) + at_end) * (end - w[0].t_s)
                    })
                    .sum();
                area * g_m_s2
            }
        }
    }
}

/// What a simulation runs.
#[derive(Debug, Clone, Copy)]
pub struct Simulation<'a> {
    pub model: &'a ChainModel,
    /// Gravity (its `acceleration_g`, the thorax's frame) and a helmet; the
    /// pulse adds T1's acceleration to it as a field.
    pub loads: ChainLoads,
    pub pulse: Pulse<'a>,
    /// Each muscle's tension, held (N), or none: the muscles off.
    pub muscle_force_n: Option<&'a [f64]>,
    pub bushing_damping: bool,
    /// Range limits on the coordinates (none: as HYOID's file, and
    /// OpenSim's comparison).
    pub limits: Option<RangeLimits>,
}

impl<'a> Simulation<'a> {
    /// `model` under 1 G and `pulse`, the muscles off, the bushings damped,
    /// no range limits.
    pub fn passive(model: &'a ChainModel, pulse: Pulse<'a>) -> Simulation<'a> {
        Simulation {
            model,
            loads: ChainLoads::default(),
            pulse,
            muscle_force_n: None,
            bushing_damping: true,
            limits: None,
        }
    }
}

impl Simulation<'_> {
    /// The loads at `t_s`: gravity and the helmet with the pulse's
    /// acceleration added to the field.
    pub fn loads_at(&self, t_s: f64) -> ChainLoads {
        let mut loads = self.loads;
        loads.acceleration_g += self.pulse.acceleration_g(t_s);
        loads
    }
}

/// The coordinates and their rates at each output time.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    pub time_s: Vec<f64>,
    pub q_rad: Vec<Vec<f64>>,
    pub qdot_rad_s: Vec<Vec<f64>>,
    /// The integrator's work: right-hand sides evaluated, steps accepted
    /// and rejected.
    pub evaluations: u32,
    pub accepted_steps: u32,
    pub rejected_steps: u32,
}

/// Why a simulation did not run to its end.
#[derive(Debug, Clone, PartialEq)]
pub enum SimulationError {
    /// A duration or output step out of its range, or a state that does
    /// not fit the model.
    Input(String),
    /// The equations failed at a state (e.g. a singular mass matrix).
    Dynamics { time_s: f64, error: DynamicsError },
    /// The integrator stopped (too many steps, the step underflowed).
    Integrator(String),
}

impl std::fmt::Display for SimulationError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SimulationError::Input(m) => write!(f, "{m}"),
            SimulationError::Dynamics { time_s, error } => {
                write!(f, "at t = {:.4} s: {error}", time_s)
            }
            SimulationError::Integrator(m) => write!(f, "the integrator stopped: {m}"),
        }
    }
}

impl std::error::Error for SimulationError {}

/// The first-order system y = (q, q̇) → (q̇, q̈).
struct Equations<'a> {
    sim: Simulation<'a>,
    /// The first evaluation that failed (the integrator's trait has no
    /// error to return).
    failed: &'a RefCell<Option<(f64, DynamicsError)>>,
}

impl System<f64, DVector<f64>> for Equations<'_> {
    fn system(&self, t: f64, y: &DVector<f64>, dy: &mut DVector<f64>) {
        let k = y.len() / 2;
        let (q, v) = (&y.as_slice()[..k], &y.as_slice()[k..]);
        let loads = self.sim.loads_at(t);
        let forces = MotionForces {
            loads: &loads,
            muscle_force_n: self.sim.muscle_force_n,
            bushing_damping: self.sim.bushing_damping,
            limits: self.sim.limits,
        };
        match acceleration_rad_s2(self.sim.model, q, v, &forces) {
            Ok(a) => {
                for i in 0..k {
                    dy[i] = v[i];
                    dy[k + i] = a[i];
                }
            }
            Err(e) => {
                self.failed.borrow_mut().get_or_insert((t, e));
                dy.fill(f64::NAN);
            }
        }
    }

    /// Stops at the first failed evaluation.
    fn solout(&mut self, _: f64, _: &DVector<f64>, _: &DVector<f64>) -> bool {
        self.failed.borrow().is_some()
    }
}

/// How the equations are integrated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Method {
    /// Dormand–Prince 5(4), adaptive, to [`RTOL`] and [`ATOL`]; dense
    /// output at the output step (the default).
    Dopri5,
    /// The classical Runge–Kutta at a fixed step (output at every step):
    /// what `neckload bench` times Dormand–Prince against.
    Rk4 { step_s: f64 },
}

/// Runs `sim` from `q0`, `qdot0` for `duration_s`, output every
/// `dt_out_s`, by Dormand–Prince.
///
/// Returns: the trajectory, or why it stopped.
pub fn simulate(
    sim: Simulation<'_>,
    start: (&[f64], &[f64]),
    duration_s: f64,
    dt_out_s: f64,
) -> Result<Trajectory, SimulationError> {
    simulate_with(sim, start, duration_s, dt_out_s, Method::Dopri5)
}

/// [`simulate`] by `method`.
pub fn simulate_with(
    sim: Simulation<'_>,
    (q0, qdot0): (&[f64], &[f64]),
    duration_s: f64,
    dt_out_s: f64,
    method: Method,
) -> Result<Trajectory, SimulationError> {
    let k = sim.model.coordinates.len();
    if !(duration_s.is_finite() && duration_s > 0.0 && duration_s <= MAX_DURATION_S) {
        return Err(SimulationError::Input(format!(
            "a duration of {duration_s} s: give one above 0 and at most {MAX_DURATION_S} s"
        )));
    }
    if !(dt_out_s.is_finite() && (MIN_DT_OUT_S..=duration_s).contains(&dt_out_s)) {
        return Err(SimulationError::Input(format!(
            "an output step of {dt_out_s} s: give one from {MIN_DT_OUT_S} s to the duration"
        )));
    }
    if q0.len() != k || qdot0.len() != k {
        return Err(SimulationError::Input(format!(
            "a start of {} coordinates and {} rates for a model of {k}",
            q0.len(),
            qdot0.len()
        )));
    }
    let y0 = DVector::from_iterator(2 * k, q0.iter().chain(qdot0).copied());
    let failed = RefCell::new(None);
    let eq = Equations {
        sim,
        failed: &failed,
    };
    let (result, x, y) = match method {
        Method::Dopri5 => {
            // Integrated half an output step past the end, the outputs
            // after it dropped: ode_solvers 0.6.2 writes its last dense
            // output, when the summed output steps land within rounding of
            // the end, from a stale step (at 150 ms by 50 ms steps a
            // `pitch2` of 91.9° where the step's own end is 36.8°); every
            // output is then an interpolation inside a step.
            let end = duration_s + 0.5 * dt_out_s;
            let mut stepper = Dopri5::new(eq, 0.0, end, dt_out_s, y0, RTOL, ATOL);
            let r = stepper.integrate();
            let keep = stepper
                .x_out()
                .iter()
                .take_while(|t| **t <= duration_s + 1e-9 * dt_out_s)
                .count();
            (
                r,
                stepper.x_out()[..keep].to_vec(),
                stepper.y_out()[..keep].to_vec(),
            )
        }
        Method::Rk4 { step_s } => {
            let mut stepper = Rk4::new(eq, 0.0, y0, duration_s, step_s);
            let r = stepper.integrate();
            (r, stepper.x_out().clone(), stepper.y_out().clone())
        }
    };
    if let Some((time_s, error)) = failed.borrow_mut().take() {
        return Err(SimulationError::Dynamics { time_s, error });
    }
    let stats = result.map_err(|e| SimulationError::Integrator(e.to_string()))?;
    Ok(Trajectory {
        time_s: x,
        q_rad: y.iter().map(|s| s.as_slice()[..k].to_vec()).collect(),
        qdot_rad_s: y.iter().map(|s| s.as_slice()[k..].to_vec()).collect(),
        evaluations: stats.num_eval,
        accepted_steps: stats.accepted_steps,
        rejected_steps: stats.rejected_steps,
    })
}
