//! The named motions a user picks (`neckload simulate --scenario NAME`,
//! the app's motion mode, `#scenario=` in a link): each a pulse on T1, a
//! duration and a helmet; and the two ways a simulation starts — at rest
//! in the model's neutral pose with the muscles off, or first balanced by
//! the statics, the muscles then holding the tensions that balance
//! neutral under 1 G (docs/model.md §HYOID dynamics, "Starts").
//!
//! Layer: analyses (tests/layers.rs reads this line).

use super::kinematics::ChainKinematics;
use super::model::ChainModel;
use super::simulate::{Pulse, PulseAxis};
use super::statics::{solve_chain_with, ChainHelmet, ChainLoads, ChainOptions, FibreForce};

/// One named motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scenario {
    /// Its name on the command line and in a link.
    pub name: &'static str,
    /// What it is, in a few words (the app's picker).
    pub title: &'static str,
    /// Where its numbers come from.
    pub source: &'static str,
    pub pulse: Pulse<'static>,
    pub duration_s: f64,
    /// A helmet on the skull (kg; its centre the skull's), or 0.
    pub helmet_kg: f64,
}

/// A 100 ms half-sine of `peak_g` forward on T1: its change of speed is
/// `2 peak g T / π` (3.6 G: 8.1 km/h).
const fn sled(peak_g: f64) -> Pulse<'static> {
    Pulse::HalfSine {
        peak_g,
        duration_s: 0.1,
        axis: PulseAxis::Forward,
    }
}

/// Every scenario, in the order the app lists them.
pub static SCENARIOS: [Scenario; 7] = [
    Scenario {
        name: "rear8",
        title: "rear impact, 8 km/h (JARI volunteers)",
        source: "seed 001 §1: the JARI sled, a half-sine of 3.6 G for 100 ms on T1, Δv 8.1 km/h",
        pulse: sled(3.6),
        duration_s: 0.3,
        helmet_kg: 0.0,
    },
    Scenario {
        name: "rear6",
        title: "rear impact, 6 km/h (Ono 1997)",
        source: "Ono et al. 1997's 6 km/h: a 100 ms half-sine of 2.67 G (Δv 6.0 km/h)",
        pulse: sled(2.67),
        duration_s: 0.3,
        helmet_kg: 0.0,
    },
    Scenario {
        name: "rear4",
        title: "rear impact, 4 km/h (Ono 1997)",
        source: "Ono et al. 1997's 4 km/h: a 100 ms half-sine of 1.78 G (Δv 4.0 km/h)",
        pulse: sled(1.78),
        duration_s: 0.3,
        helmet_kg: 0.0,
    },
    Scenario {
        name: "frontal8",
        title: "frontal impact, 8 km/h",
        source: "the rear8 pulse reversed: T1 slowed by 3.6 G for 100 ms",
        pulse: sled(-3.6),
        duration_s: 0.3,
        helmet_kg: 0.0,
    },
    Scenario {
        name: "gz9",
        title: "pilot's +Gz onset, 1 to 9 G in 1 s",
        source: "issue 28: +Gz from 1 to 9 G in 1 s along the trunk, held to 1.5 s",
        pulse: Pulse::Onset {
            to_g: 8.0,
            rise_s: 1.0,
            axis: PulseAxis::Up,
        },
        duration_s: 1.5,
        helmet_kg: 0.0,
    },
    Scenario {
        name: "gz9-helmet",
        title: "pilot's +Gz onset with a 2 kg helmet",
        source: "gz9 with a 2 kg helmet at the skull's centre of mass",
        pulse: Pulse::Onset {
            to_g: 8.0,
            rise_s: 1.0,
            axis: PulseAxis::Up,
        },
        duration_s: 1.5,
        helmet_kg: 2.0,
    },
    Scenario {
        name: "ejection",
        title: "ejection seat, 16 G for 0.2 s",
        source:
            "issue 28: along the spine, peaks of about 12–20 G for about 0.2 s; a half-sine of 16 G",
        pulse: Pulse::HalfSine {
            peak_g: 16.0,
            duration_s: 0.2,
            axis: PulseAxis::Up,
        },
        duration_s: 0.4,
        helmet_kg: 0.0,
    },
];

/// The scenario of a name.
///
/// Returns: it, or an error that lists the names.
pub fn scenario(name: &str) -> Result<&'static Scenario, String> {
    SCENARIOS.iter().find(|s| s.name == name).ok_or_else(|| {
        let names: Vec<&str> = SCENARIOS.iter().map(|s| s.name).collect();
        format!(
            "no scenario {name:?}: choose one of {} (or give --half-sine or --pulse)",
            names.join(", ")
        )
    })
}

/// How a simulation starts, and what its muscles do.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Start {
    /// Neutral, at rest, balanced by the statics under 1 G (and the
    /// helmet): the muscles then hold those tensions, unchanging, through
    /// the motion.
    Balanced,
    /// Neutral, at rest, balanced by the statics with the passive fibre
    /// force and the fibre force along the tendon (what a Millard muscle
    /// gives at rest), each muscle then held at the excitation that
    /// balanced it: a muscle with a rigid tendon whose force follows its
    /// length and speed and whose activation its time constants
    /// (`muscle_dynamics`). The default.
    #[default]
    Excited,
    /// Neutral, at rest, the muscles off: gravity starts to fold the neck
    /// at once (OpenSim's comparison starts so).
    Rest,
}

impl Start {
    pub const ALL: [Start; 3] = [Start::Excited, Start::Balanced, Start::Rest];

    pub fn name(self) -> &'static str {
        match self {
            Start::Balanced => "balanced",
            Start::Excited => "excited",
            Start::Rest => "rest",
        }
    }

    pub fn parse(name: &str) -> Option<Start> {
        Start::ALL.into_iter().find(|s| s.name() == name)
    }

    /// What the muscles do, in words.
    pub fn muscles_label(self) -> &'static str {
        match self {
            Start::Balanced => "muscles hold the tensions that balance neutral under 1 G",
            Start::Excited => "muscles held at the excitations that balance neutral under 1 G, their force following their length and speed (rigid tendons)",
            Start::Rest => "muscles off",
        }
    }
}

/// What the muscles do through a simulation.
#[derive(Debug, Clone, PartialEq)]
pub enum MuscleDrive {
    Off,
    /// Each muscle's tension (N), held.
    Held(Vec<f64>),
    /// Each muscle's excitation, held, and its activation at the start.
    Excited {
        excitation: Vec<f64>,
        activation: Vec<f64>,
    },
}

impl MuscleDrive {
    /// The held tensions, if the muscles hold some.
    pub fn held_n(&self) -> Option<&[f64]> {
        match self {
            MuscleDrive::Held(t) => Some(t),
            _ => None,
        }
    }

    /// The excitations and start activations, if the muscles are driven.
    pub fn excited(&self) -> Option<(&[f64], &[f64])> {
        match self {
            MuscleDrive::Excited {
                excitation,
                activation,
            } => Some((excitation, activation)),
            _ => None,
        }
    }
}

/// A helmet of `mass_kg` at the skull's centre of mass (none for 0).
pub fn helmet_at_skull(model: &ChainModel, mass_kg: f64) -> Option<ChainHelmet> {
    let skull = model.head()?;
    (mass_kg > 0.0).then(|| ChainHelmet {
        mass_kg,
        com_mm: model.bodies[skull].com_mm,
    })
}

/// What the muscles do from a start: off at rest; balanced, the statics'
/// tensions at neutral under `loads` (the pulse's field left out);
/// excited, the activations that balance neutral with the passive force
/// and the force along the tendon, held as excitations.
///
/// Returns: the drive, or why neutral has no balance.
pub fn start_drive(
    model: &ChainModel,
    loads: &ChainLoads,
    start: Start,
) -> Result<MuscleDrive, String> {
    let neutral = vec![0.0; model.coordinates.len()];
    let balance = |options: &ChainOptions| {
        let kin = ChainKinematics::new(model, &neutral).map_err(|e| e.to_string())?;
        solve_chain_with(model, kin, loads, options)
            .map_err(|e| format!("the start cannot be balanced: {e}; give --start rest"))
    };
    match start {
        // No muscles to excite or hold (the nine-body chain, whose dampers
        // act in every start): every start is the rest.
        _ if model.muscles.is_empty() => Ok(MuscleDrive::Off),
        Start::Rest => Ok(MuscleDrive::Off),
        Start::Balanced => Ok(MuscleDrive::Held(
            balance(&ChainOptions::default())?.force_n,
        )),
        Start::Excited => {
            let s = balance(&ChainOptions {
                passive_fibres: true,
                fibre_force: FibreForce::AlongTendon,
                ..ChainOptions::default()
            })?;
            Ok(MuscleDrive::Excited {
                excitation: s.activation.clone(),
                activation: s.activation,
            })
        }
    }
}
