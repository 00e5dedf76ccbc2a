//! What the user has set: the pose, the loads and the solve options (one
//! conversion each to and from the core's [`Loads`] and [`SolveOptions`]),
//! the posture presets and the pilot preset.

use crate::core::wrap::path::PathCache;
use crate::core::{Helmet, Loads, Model, Pose, Solution, SolveOptions};

/// A named posture.
pub struct Preset {
    pub label: &'static str,
    pub beta_deg: f64,
    pub alpha_deg: f64,
    pub gamma_deg: f64,
}

/// The posture presets of the posture panel (the first five are everyday
/// poses; the rest are Table 1's).
pub const PRESETS: [Preset; 11] = [
    Preset {
        label: "neutral",
        beta_deg: 0.0,
        alpha_deg: 0.0,
        gamma_deg: 0.0,
    },
    Preset {
        label: "reading a phone (β 40°)",
        beta_deg: 40.0,
        alpha_deg: 0.0,
        gamma_deg: 0.0,
    },
    Preset {
        label: "looking up (β −40°)",
        beta_deg: -40.0,
        alpha_deg: 0.0,
        gamma_deg: 0.0,
    },
    Preset {
        label: "shoulder check (γ 75°)",
        beta_deg: 0.0,
        alpha_deg: 0.0,
        gamma_deg: 75.0,
    },
    Preset {
        label: "ear to shoulder (α 50°)",
        beta_deg: 0.0,
        alpha_deg: 50.0,
        gamma_deg: 0.0,
    },
    Preset {
        label: "Table 1: α 25°",
        beta_deg: 0.0,
        alpha_deg: 25.0,
        gamma_deg: 0.0,
    },
    Preset {
        label: "Table 1: β −80°",
        beta_deg: -80.0,
        alpha_deg: 0.0,
        gamma_deg: 0.0,
    },
    Preset {
        label: "Table 1: γ 25°",
        beta_deg: 0.0,
        alpha_deg: 0.0,
        gamma_deg: 25.0,
    },
    Preset {
        label: "Table 1: γ 50°",
        beta_deg: 0.0,
        alpha_deg: 0.0,
        gamma_deg: 50.0,
    },
    Preset {
        label: "Table 1: β 40°",
        beta_deg: 40.0,
        alpha_deg: 0.0,
        gamma_deg: 0.0,
    },
    Preset {
        label: "Table 1: α 50°",
        beta_deg: 0.0,
        alpha_deg: 50.0,
        gamma_deg: 0.0,
    },
];

/// What the user has set: the pose (degrees, as shown) and the loads.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    pub angles_deg: [f64; 3],
    pub head_weight_n: f64,
    pub g: [f64; 3],
    pub helmet_on: bool,
    pub helmet_mass_kg: f64,
    pub helmet_com_mm: [f64; 3],
    /// Whether the weights of C1–C7 act (001 Table 4.1).
    pub segment_weights: bool,
    /// Lines of action, load-sharing criterion and muscle stress.
    pub options: SolveOptions,
}

impl Inputs {
    pub fn defaults(model: &Model) -> Inputs {
        let tc = model.points[model.head_load_point].neutral_mm;
        Inputs {
            angles_deg: [0.0; 3],
            head_weight_n: model.head_weight_n,
            g: model.acceleration_g.to_array(),
            helmet_on: false,
            helmet_mass_kg: 1.5,
            helmet_com_mm: [tc.x + 15.0, tc.y, tc.z + 45.0],
            segment_weights: false,
            options: model.defaults,
        }
    }

    pub fn pose(&self) -> Pose {
        Pose::from_deg(self.angles_deg[0], self.angles_deg[1], self.angles_deg[2])
    }

    /// Solves what is set on `model` (`cache` keeps wrapped paths between
    /// neighbouring poses); an input error as its message.
    pub fn solve(&self, model: &Model, cache: &mut PathCache) -> Result<Solution, String> {
        Solution::solve_with(model, self.pose(), self.loads(), &self.options, cache)
            .map_err(|e| e.to_string())
    }

    /// The loads as the core takes them (the one conversion to the core's
    /// [`Loads`]).
    pub fn loads(&self) -> Loads {
        Loads {
            head_weight_n: self.head_weight_n,
            acceleration_g: glam::DVec3::from_array(self.g),
            helmet: self.helmet_on.then(|| Helmet {
                mass_kg: self.helmet_mass_kg,
                com_head_mm: glam::DVec3::from_array(self.helmet_com_mm),
            }),
            segment_weights: self.segment_weights,
        }
    }

    /// Sets every load from the core's [`Loads`] (the one conversion back);
    /// without a helmet the helmet's last mass and place are kept for the
    /// check box.
    pub fn set_loads(&mut self, loads: &Loads) {
        self.head_weight_n = loads.head_weight_n;
        self.g = loads.acceleration_g.to_array();
        self.helmet_on = loads.helmet.is_some();
        if let Some(h) = loads.helmet {
            self.helmet_mass_kg = h.mass_kg;
            self.helmet_com_mm = h.com_head_mm.to_array();
        }
        self.segment_weights = loads.segment_weights;
    }

    /// These inputs with the default loads of `model` (the pose and the
    /// options kept): what "reset loads" does.
    pub fn with_default_loads(&self, model: &Model) -> Inputs {
        Inputs {
            angles_deg: self.angles_deg,
            options: self.options,
            ..Inputs::defaults(model)
        }
    }
}

/// The pilot preset of the load panel: +Gz and a helmet whose centre of
/// mass lies forward of TC.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pilot {
    pub gz: f64,
    pub helmet_kg: f64,
    pub forward_mm: f64,
}

impl Pilot {
    /// Sets these loads in `inputs` (head weight and the rest kept).
    pub fn apply(&self, model: &Model, inputs: &mut Inputs) {
        let l = Loads {
            head_weight_n: inputs.head_weight_n,
            segment_weights: inputs.segment_weights,
            ..Loads::pilot(model, self.gz, self.helmet_kg, self.forward_mm, 0.0)
        };
        inputs.set_loads(&l);
    }
}
