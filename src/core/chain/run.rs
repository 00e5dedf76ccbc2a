//! One simulation as a user asks for it (`neckload simulate`, the app's
//! motion mode, the JS API): a pulse or a scenario, a start, a duration
//! and an output step in; out, the trajectory with everything read from
//! it at each output time — the loads (`motion`), the head's rotation and
//! retraction relative to T1, NIC and Nkm (`injury`), and the first time
//! a coordinate leaves its range.
//!
//! Layer: analyses (tests/layers.rs reads this line).

use super::excitation::ExcitationSeries;
use super::injury::{nic_m2_s2, nic_max, nkm, Nkm};
use super::kinematics::ChainKinematics;
use super::limits::{RangeLimits, DEFAULT_LIMITS};
use super::model::ChainModel;
use super::motion::{loads_along, MotionLoads};
use super::restraint::HeadRestraint;
use super::scenario::{helmet_at_skull, scenario, start_drive, MuscleDrive, Scenario, Start};
use super::simulate::{simulate, Pulse, PulseSample, Simulation, Trajectory};
use super::statics::ChainLoads;

/// A pulse the request owns (a table read from a file, or a fixed one).
#[derive(Debug, Clone, PartialEq)]
pub enum PulseSource {
    Fixed(Pulse<'static>),
    Table(Vec<PulseSample>),
}

impl PulseSource {
    pub fn pulse(&self) -> Pulse<'_> {
        match self {
            PulseSource::Fixed(p) => *p,
            PulseSource::Table(t) => Pulse::Table(t),
        }
    }
}

/// What to simulate.
#[derive(Debug, Clone, PartialEq)]
pub struct MotionRequest {
    /// The scenario's name, when the pulse is one's.
    pub scenario: Option<&'static str>,
    pub pulse: PulseSource,
    pub duration_s: f64,
    pub dt_out_s: f64,
    pub start: Start,
    /// A helmet at the skull's centre of mass (kg), or 0.
    pub helmet_kg: f64,
    pub bushing_damping: bool,
    /// Every muscle held at this excitation from neutral at rest (the
    /// start's muscles then do not apply), or none.
    pub excitation: Option<f64>,
    /// Every muscle's excitation against time (from neutral at rest, the
    /// activations starting at the first sample's), in place of
    /// `excitation` and the start's muscles; or none.
    pub excitation_series: Option<ExcitationSeries>,
    /// Range limits on the coordinates (a scenario's: [`DEFAULT_LIMITS`]),
    /// or none.
    pub limits: Option<RangeLimits>,
    /// A head restraint (a scenario has none), or none.
    pub restraint: Option<HeadRestraint>,
}

impl MotionRequest {
    /// A scenario's request: its pulse, duration and helmet, the excited
    /// start (muscles at the excitations that balance neutral), damped bushings, the default range limits, output every
    /// millisecond.
    pub fn of(s: &'static Scenario) -> MotionRequest {
        MotionRequest {
            scenario: Some(s.name),
            pulse: PulseSource::Fixed(s.pulse),
            duration_s: s.duration_s,
            dt_out_s: 0.001,
            start: Start::Excited,
            helmet_kg: s.helmet_kg,
            bushing_damping: true,
            excitation: None,
            excitation_series: None,
            limits: Some(DEFAULT_LIMITS),
            restraint: None,
        }
    }

    /// The request of a scenario's name.
    ///
    /// Returns: it, or an error that lists the names.
    pub fn named(name: &str) -> Result<MotionRequest, String> {
        scenario(name).map(MotionRequest::of)
    }

    /// How it starts, by name: the start's, or `excitation` when every
    /// muscle is held at one.
    pub fn start_name(&self) -> &'static str {
        match (&self.excitation_series, self.excitation) {
            (Some(_), _) => "excitation-file",
            (None, Some(_)) => "excitation",
            (None, None) => self.start.name(),
        }
    }

    /// What the muscles do in `model`, in words.
    pub fn muscles_words(&self, model: &ChainModel) -> String {
        if model.muscles.is_empty() {
            let names: Vec<&str> = model.dampers.iter().map(|d| d.name.as_str()).collect();
            return match names.is_empty() {
                true => "no muscles".into(),
                false => format!(
                    "no muscles: the dampers ({}) pull c·v as they lengthen",
                    names.join(", ")
                ),
            };
        }
        if let Some(s) = &self.excitation_series {
            return format!(
                "every muscle driven by the excitation file's {} samples from neutral at rest (rigid tendons)",
                s.time_s.len()
            );
        }
        match self.excitation {
            Some(u) => format!(
                "every muscle held at an excitation of {u} from neutral at rest (rigid tendons)"
            ),
            None => self.start.muscles_label().to_string(),
        }
    }

    /// The loads besides the pulse: 1 G and the helmet.
    pub fn loads(&self, model: &ChainModel) -> ChainLoads {
        ChainLoads {
            helmet: helmet_at_skull(model, self.helmet_kg),
            ..ChainLoads::default()
        }
    }
}

/// The head relative to T1 at one output time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeadMotion {
    /// The skull's rotation about the model's y axis (degrees, + back).
    pub extension_deg: f64,
    /// Its centre of mass's x from where it started (mm, + forward: a
    /// retraction is negative).
    pub retraction_mm: f64,
    /// Its centre of mass now (model frame, mm).
    pub com_mm: glam::DVec3,
}

/// A simulation and everything read from it.
#[derive(Debug, Clone)]
pub struct MotionRun {
    pub request: MotionRequest,
    /// What the muscles did: held tensions, excitations, or off.
    pub drive: MuscleDrive,
    /// The same in words (the request's, for its model).
    pub muscles_words: String,
    pub trajectory: Trajectory,
    pub loads: Vec<MotionLoads>,
    /// The head at each output time; empty without a body named `skull`.
    pub head: Vec<HeadMotion>,
    /// NIC at each output time (m²/s²) and its maximum in the first 150 ms
    /// with its time.
    pub nic_m2_s2: Vec<f64>,
    pub nic_max: Option<(f64, f64)>,
    /// Nkm at each output time and its largest with its time.
    pub nkm: Vec<Nkm>,
    pub nkm_max: Option<(Nkm, f64)>,
    /// The first output time a coordinate leaves its range, and its name.
    pub leaves_range: Option<(f64, String)>,
}

/// The skull's extension (degrees) and centre of mass at `q_rad`.
fn head_at(model: &ChainModel, skull: usize, q_rad: &[f64]) -> (f64, glam::DVec3) {
    let kin = ChainKinematics::unchecked(model, q_rad);
    let r = kin.world_from_body[skull].matrix3;
    // The skull's up axis tipped forward is flexion: extension is minus.
    let extension_deg = -r.z_axis.x.atan2(r.z_axis.z).to_degrees();
    (
        extension_deg,
        kin.point_mm(skull, model.bodies[skull].com_mm),
    )
}

/// What the muscles do through a request: an excitation file's, a held
/// excitation's, or the start's.
fn muscle_drive(
    model: &ChainModel,
    request: &MotionRequest,
    loads: &ChainLoads,
) -> Result<MuscleDrive, String> {
    Ok(match (&request.excitation_series, request.excitation) {
        (Some(series), _) => {
            if series.values.first().map(Vec::len) != Some(model.muscles.len()) {
                return Err("the excitation file does not give every muscle of this model".into());
            }
            MuscleDrive::Excited {
                excitation: series.at(0.0),
                activation: series.at(0.0),
            }
        }
        (None, Some(u)) => {
            if !(u.is_finite() && (0.0..=1.0).contains(&u)) {
                return Err(format!("an excitation of {u}: give one from 0 to 1"));
            }
            let all = vec![u; model.muscles.len()];
            MuscleDrive::Excited {
                excitation: all.clone(),
                activation: all,
            }
        }
        (None, None) => start_drive(model, loads, request.start)?,
    })
}

/// The head relative to T1 at every output time (none without a skull).
fn head_series(model: &ChainModel, trajectory: &Trajectory) -> Vec<HeadMotion> {
    let rest = vec![0.0; model.coordinates.len()];
    match model.head() {
        Some(skull) => {
            let start_x = head_at(model, skull, &rest).1.x;
            trajectory
                .q_rad
                .iter()
                .map(|q| {
                    let (extension_deg, com_mm) = head_at(model, skull, q);
                    HeadMotion {
                        extension_deg,
                        retraction_mm: com_mm.x - start_x,
                        com_mm,
                    }
                })
                .collect()
        }
        None => Vec::new(),
    }
}

/// Runs `request` on `model`.
///
/// Returns: the run, or what stopped it, in words for the user.
pub fn run_motion(model: &ChainModel, request: MotionRequest) -> Result<MotionRun, String> {
    if let Some(l) = &request.limits {
        l.check()?;
    }
    if let Some(r) = &request.restraint {
        r.check()?;
    }
    let loads = request.loads(model);
    let drive = muscle_drive(model, &request, &loads)?;
    let sim = Simulation {
        model,
        loads,
        pulse: request.pulse.pulse(),
        muscle_force_n: drive.held_n(),
        excitation: drive.excited().map(|d| d.0),
        excitation_series: request.excitation_series.as_ref(),
        activation_start: drive.excited().map(|d| d.1),
        bushing_damping: request.bushing_damping,
        limits: request.limits,
        restraint: request.restraint,
    };
    let rest = vec![0.0; model.coordinates.len()];
    let trajectory = simulate(sim, (&rest, &rest), request.duration_s, request.dt_out_s)
        .map_err(|e| e.to_string())?;
    let motion_loads =
        loads_along(&sim, &trajectory).map_err(|(t, e)| format!("at t = {t:.4} s: {e}"))?;
    let head = head_series(model, &trajectory);
    let nic = nic_m2_s2(model, &trajectory).unwrap_or_default();
    let nic_max = nic_max(model, &trajectory);
    let nkm_series: Vec<Nkm> = motion_loads
        .iter()
        .filter_map(|l| l.head.as_ref().map(nkm))
        .collect();
    let nkm_max = nkm_series
        .iter()
        .zip(&trajectory.time_s)
        .map(|(n, t)| (*n, *t))
        .reduce(|a, b| if b.0.value > a.0.value { b } else { a });
    let leaves_range = first_out_of_range(model, &trajectory);
    Ok(MotionRun {
        muscles_words: request.muscles_words(model),
        request,
        drive,
        trajectory,
        loads: motion_loads,
        head,
        nic_m2_s2: nic,
        nic_max,
        nkm: nkm_series,
        nkm_max,
        leaves_range,
    })
}

/// Whether every coordinate of `q_rad` is within its range (by 1e-9 rad).
pub fn in_range(model: &ChainModel, q_rad: &[f64]) -> bool {
    out_of_range(model, q_rad).is_none()
}

/// The first coordinate of `q_rad` outside its range.
fn out_of_range<'m>(model: &'m ChainModel, q_rad: &[f64]) -> Option<&'m str> {
    model
        .coordinates
        .iter()
        .zip(q_rad)
        .find(|(c, q)| **q < c.min_rad - 1e-9 || **q > c.max_rad + 1e-9)
        .map(|(c, _)| c.name.as_str())
}

/// The first output time at which a coordinate leaves its range: (time,
/// the coordinate's name).
pub fn first_out_of_range(model: &ChainModel, t: &Trajectory) -> Option<(f64, String)> {
    t.time_s
        .iter()
        .zip(&t.q_rad)
        .find_map(|(time, q)| out_of_range(model, q).map(|n| (*time, n.to_string())))
}
