//! Forward simulation of a chain model: its equations of motion
//! (`dynamics`) integrated by Dormand–Prince 5(4) with an adaptive step
//! (the `ode_solvers` crate), under gravity and a pulse on T1 (the thorax
//! accelerated forward, as a rear impact does; a negative peak is a
//! frontal one), with the muscles off or at given tensions.
//!
//! Layer: analyses (tests/layers.rs reads this line).

use std::cell::RefCell;

#[cfg(not(target_arch = "wasm32"))]
use ode_solvers::Rk4;
use ode_solvers::{DVector, Dopri5, System};

use super::base_motion::{pulse_rotation, BaseRotation};
use super::dynamics::{acceleration_at, DynamicsError, MotionForces};
use super::excitation::ExcitationSeries;
use super::kinematics::ChainKinematics;
use super::limits::RangeLimits;
use super::model::ChainModel;
use super::muscle_dynamics::{activation_rate_per_s, tendon_forces_n};
use super::paths::chain_paths;
use super::restraint::HeadRestraint;
use super::statics::muscle_generalised_nm;
use super::statics::ChainLoads;

pub use super::pulse::{
    parse_pulse_csv, Pulse, PulseAxis, PulseSample, MAX_DURATION_S, MAX_PULSE_G, MAX_T1_RAD_S2,
    PULSE_HEADERS, REAR_8_KM_H,
};

/// The integrator's tolerances: relative, and absolute in radians (and
/// rad/s). Chosen in docs/model.md §HYOID dynamics.
pub const RTOL: f64 = 1e-7;
pub const ATOL: f64 = 1e-9;

/// The finest output step (s).
pub const MIN_DT_OUT_S: f64 = 1e-5;

/// What a simulation runs.
#[derive(Debug, Clone, Copy)]
pub struct Simulation<'a> {
    pub model: &'a ChainModel,
    /// Gravity (its `acceleration_g`, the thorax's frame) and a helmet; the
    /// pulse adds T1's acceleration to it as a field.
    pub loads: ChainLoads,
    pub pulse: Pulse<'a>,
    /// Each muscle's tension, held (N), or none: the muscles off (unless
    /// `excitation` drives them).
    pub muscle_force_n: Option<&'a [f64]>,
    /// Each muscle's excitation (0…1), held: the muscles then act as force
    /// elements with their activation dynamics and a rigid tendon
    /// (`muscle_dynamics`), their activations part of the state. Takes
    /// the place of `muscle_force_n`.
    pub excitation: Option<&'a [f64]>,
    /// Excitations against time, in place of `excitation`'s held ones
    /// (which must still be given: they say the muscles are driven).
    pub excitation_series: Option<&'a ExcitationSeries>,
    /// The activations at the start (none: each muscle's excitation, its
    /// steady state).
    pub activation_start: Option<&'a [f64]>,
    pub bushing_damping: bool,
    /// Range limits on the coordinates (none: as HYOID's file, and
    /// OpenSim's comparison).
    pub limits: Option<RangeLimits>,
    /// A head restraint (none: as HYOID's file, and OpenSim's comparison).
    pub restraint: Option<HeadRestraint>,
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
            excitation: None,
            excitation_series: None,
            activation_start: None,
            bushing_damping: true,
            limits: None,
            restraint: None,
        }
    }
}

impl Simulation<'_> {
    /// The loads at `t_s`: gravity and the helmet with the pulse's
    /// acceleration added to the field.
    pub fn loads_at(&self, t_s: f64) -> ChainLoads {
        self.loads_turned_at(t_s).0
    }

    /// [`Simulation::loads_at`] and T1's turning at `t_s`, found once.
    pub fn loads_turned_at(&self, t_s: f64) -> (ChainLoads, BaseRotation) {
        let mut loads = self.loads;
        // The field fixed in the world turns in T1's frame as T1 turns.
        let rot = pulse_rotation(&self.pulse, t_s);
        loads.acceleration_g =
            rot.field_in_base(loads.acceleration_g) + self.pulse.acceleration_g(t_s);
        (loads, rot)
    }
}

/// The coordinates and their rates at each output time.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    pub time_s: Vec<f64>,
    pub q_rad: Vec<Vec<f64>>,
    pub qdot_rad_s: Vec<Vec<f64>>,
    /// Each muscle's activation at each output time (empty without
    /// `excitation`).
    pub activation: Vec<Vec<f64>>,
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
        let model = self.sim.model;
        let k = model.coordinates.len();
        let y = y.as_slice();
        let (q, v, act) = (&y[..k], &y[k..2 * k], &y[2 * k..]);
        let (loads, rot) = self.sim.loads_turned_at(t);
        let kin = ChainKinematics::unchecked(model, q);
        let driven = self.sim.excitation.map(|held| {
            let series = self.sim.excitation_series.map(|s| s.at(t));
            let u = series.as_deref().unwrap_or(held);
            let paths = chain_paths(model, &kin);
            let rates: Vec<f64> = model
                .muscles
                .iter()
                .zip(act.iter().zip(u))
                .map(|(m, (a, u))| match m.dynamics.activation_dynamics {
                    true => activation_rate_per_s(m, *a, *u),
                    false => 0.0,
                })
                .collect();
            let tensions = tendon_forces_n(model, &paths, v, act);
            (muscle_generalised_nm(&paths, &tensions, k), rates)
        });
        let forces = MotionForces {
            loads: &loads,
            muscle_force_n: self.sim.muscle_force_n,
            muscle_nm: driven.as_ref().map(|d| &d.0[..]),
            bushing_damping: self.sim.bushing_damping,
            limits: self.sim.limits,
            restraint: self.sim.restraint,
            base_rotation: rot,
        };
        let checked = if q.iter().chain(v).all(|x| x.is_finite()) {
            acceleration_at(model, &kin, v, &forces)
        } else {
            Err(DynamicsError::NotFinite)
        };
        match checked {
            Ok(a) => {
                for i in 0..k {
                    dy[i] = v[i];
                    dy[k + i] = a[i];
                }
                if let Some((_, rates)) = &driven {
                    for (i, r) in rates.iter().enumerate() {
                        dy[2 * k + i] = *r;
                    }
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
    /// what `neckload bench` times Dormand–Prince against (not in the web
    /// build, which keeps its size under its budget).
    #[cfg(not(target_arch = "wasm32"))]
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

/// The activations a simulation starts from (none without excitation),
/// checked against the model's muscles.
fn start_activations(sim: &Simulation<'_>) -> Result<Vec<f64>, SimulationError> {
    let n = sim.model.muscles.len();
    let Some(u) = sim.excitation else {
        return Ok(Vec::new());
    };
    let a0 = sim.activation_start.unwrap_or(u);
    if u.len() != n || a0.len() != n {
        return Err(SimulationError::Input(format!(
            "{} excitations and {} start activations for a model of {n} muscles",
            u.len(),
            a0.len()
        )));
    }
    if !u
        .iter()
        .chain(a0)
        .all(|x| x.is_finite() && (0.0..=1.0).contains(x))
    {
        return Err(SimulationError::Input(
            "an excitation or activation outside 0 … 1: give each from 0 to 1".into(),
        ));
    }
    Ok(a0.to_vec())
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
    let activations = start_activations(&sim)?;
    let y0 = DVector::from_iterator(
        2 * k + activations.len(),
        q0.iter().chain(qdot0).chain(&activations).copied(),
    );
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
        #[cfg(not(target_arch = "wasm32"))]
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
    Ok(trajectory(sim, x, y, stats, k))
}

/// The outputs as a trajectory: the state split into coordinates, rates
/// and activations.
fn trajectory(
    sim: Simulation<'_>,
    x: Vec<f64>,
    y: Vec<DVector<f64>>,
    stats: ode_solvers::dop_shared::Stats,
    k: usize,
) -> Trajectory {
    Trajectory {
        time_s: x,
        q_rad: y.iter().map(|s| s.as_slice()[..k].to_vec()).collect(),
        qdot_rad_s: y.iter().map(|s| s.as_slice()[k..2 * k].to_vec()).collect(),
        activation: match sim.excitation {
            Some(_) => y.iter().map(|s| s.as_slice()[2 * k..].to_vec()).collect(),
            None => Vec::new(),
        },
        evaluations: stats.num_eval,
        accepted_steps: stats.accepted_steps,
        rejected_steps: stats.rejected_steps,
    }
}
