//! The external load case: head weight, acceleration (G), helmet, and the
//! weights of the segments below the head; its plausibility checks.

use glam::DVec3;

use crate::core::error::InputError;
use crate::core::model::Model;

/// Standard gravity, m/s² (to turn a helmet mass into a weight).
pub const STANDARD_GRAVITY_M_S2: f64 = 9.80665;
/// Largest accepted acceleration, in G.
pub const MAX_ACCELERATION_G: f64 = 20.0;
/// Largest accepted head weight, N.
pub const MAX_HEAD_WEIGHT_N: f64 = 500.0;
/// Largest accepted helmet mass, kg.
pub const MAX_HELMET_MASS_KG: f64 = 20.0;
/// Largest accepted distance of a helmet's centre of mass from the origin, mm.
pub const MAX_HELMET_OFFSET_MM: f64 = 1000.0;

/// A helmet: mass and centre of mass, fixed in the head.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Helmet {
    pub mass_kg: f64,
    /// Centre of mass in head coordinates: the model frame at the neutral
    /// pose, moving with the head (mm).
    pub com_head_mm: DVec3,
}

/// The external load case.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Loads {
    /// Weight of the head (N) at the model's head load point (TC).
    pub head_weight_n: f64,
    /// Acceleration in G in the thorax frame; (0, 0, 1) is gravity. Every
    /// weight acts along −acceleration_g times its size: a pilot's +Gz of 9 is
    /// (0, 0, 9).
    pub acceleration_g: DVec3,
    pub helmet: Option<Helmet>,
    /// Whether the weights of the segments below the head (the model's
    /// `[[segment]]`, 001 Table 4.1) act on the lower steps. The paper
    /// ignores them; off by default.
    pub segment_weights: bool,
}

impl Loads {
    /// The model's default loads: its head weight under its default
    /// acceleration, no helmet.
    pub fn default_for(model: &Model) -> Loads {
        Loads {
            head_weight_n: model.head_weight_n,
            acceleration_g: model.acceleration_g,
            helmet: None,
            segment_weights: false,
        }
    }

    /// A pilot's load case: `gz` G along +z and, if `helmet_kg` > 0, a
    /// helmet with its centre of mass `forward_mm` forward of (and
    /// `up_mm` above) the head's load point TC.
    pub fn pilot(model: &Model, gz: f64, helmet_kg: f64, forward_mm: f64, up_mm: f64) -> Loads {
        let tc = model.points[model.head_load_point].neutral_mm;
        Loads {
            head_weight_n: model.head_weight_n,
            acceleration_g: DVec3::new(0.0, 0.0, gz),
            helmet: (helmet_kg > 0.0).then(|| Helmet {
                mass_kg: helmet_kg,
                com_head_mm: tc + DVec3::new(forward_mm, 0.0, up_mm),
            }),
            segment_weights: false,
        }
    }

    /// Checks that every number is finite and plausible.
    pub fn check(&self) -> Result<(), InputError> {
        if !self.head_weight_n.is_finite() {
            return Err(InputError::NotFinite {
                what: "head weight",
            });
        }
        if !(0.0..=MAX_HEAD_WEIGHT_N).contains(&self.head_weight_n) {
            return Err(InputError::LoadOutOfRange {
                what: "head weight",
                message: format!(
                    "{} N is not a head weight: give 0 to {MAX_HEAD_WEIGHT_N} N (the paper uses 45 N)",
                    self.head_weight_n
                ),
            });
        }
        if !self.acceleration_g.is_finite() {
            return Err(InputError::NotFinite {
                what: "acceleration",
            });
        }
        if self.acceleration_g.length() > MAX_ACCELERATION_G {
            return Err(InputError::LoadOutOfRange {
                what: "acceleration",
                message: format!(
                    "|G| = {:.3} is over {MAX_ACCELERATION_G} G: give an acceleration of at most {MAX_ACCELERATION_G} G",
                    self.acceleration_g.length()
                ),
            });
        }
        if let Some(h) = self.helmet {
            if !h.mass_kg.is_finite() {
                return Err(InputError::NotFinite {
                    what: "helmet mass",
                });
            }
            if !h.com_head_mm.is_finite() {
                return Err(InputError::NotFinite {
                    what: "helmet centre of mass",
                });
            }
            if !(0.0..=MAX_HELMET_MASS_KG).contains(&h.mass_kg) {
                return Err(InputError::LoadOutOfRange {
                    what: "helmet mass",
                    message: format!("{} kg: give 0 to {MAX_HELMET_MASS_KG} kg", h.mass_kg),
                });
            }
            if h.com_head_mm.length() > MAX_HELMET_OFFSET_MM {
                return Err(InputError::LoadOutOfRange {
                    what: "helmet centre of mass",
                    message: format!("more than {MAX_HELMET_OFFSET_MM} mm from the origin; coordinates are in mm"),
                });
            }
        }
        Ok(())
    }

    /// These loads with every force multiplied by `k` (head weight and helmet
    /// mass scaled).
    pub fn scaled(&self, k: f64) -> Loads {
        Loads {
            head_weight_n: self.head_weight_n * k,
            acceleration_g: self.acceleration_g,
            helmet: self.helmet.map(|h| Helmet {
                mass_kg: h.mass_kg * k,
                com_head_mm: h.com_head_mm,
            }),
            segment_weights: self.segment_weights,
        }
    }
}
