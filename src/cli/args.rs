//! Arguments shared by several commands (pose, loads), and the core's own
//! enums as clap values (no copies of them here).

use clap::builder::PossibleValue;
use clap::{Args, ValueEnum};
use glam::DVec3;

use crate::core::models::{
    snijders_loads, snijders_options, Request, RequestLoads, RequestOptions,
};
use crate::core::wrap::PathMode;
use crate::core::{Angle, Criterion, Loads, Model, Pose};

#[derive(Args, Debug, Clone, Copy)]
pub struct PoseArgs {
    /// Flexion (+) / extension (−) β, degrees.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub beta: f64,
    /// Lateral flexion α, degrees, + to the left.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub alpha: f64,
    /// Axial rotation γ, degrees, + to the left.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub gamma: f64,
}

#[derive(Args, Debug, Clone)]
pub struct LoadArgs {
    /// Weight of the head, N (default: the model's, 45 N).
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub head_weight: Option<f64>,
    /// Acceleration along x (ventral), in G.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub gx: f64,
    /// Acceleration along y (left), in G.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub gy: f64,
    /// Acceleration along z (cranial), in G; 1 is gravity, a pilot's +Gz up to 9.
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub gz: f64,
    /// Helmet mass, kg.
    #[arg(long, value_name = "KG", allow_negative_numbers = true)]
    pub helmet_mass: Option<f64>,
    /// Helmet centre of mass in head coordinates, mm, as X,Y,Z (default: TC).
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub helmet_com: Option<String>,
    /// Add the weights of C1–C7 (001 Table 4.1) to the lower steps (the
    /// paper leaves them out).
    #[arg(long)]
    pub segment_weights: bool,
    /// HYOID: the muscles' passive fibre force acts beside their active
    /// force (OpenSim's static optimisation leaves it out).
    #[arg(long)]
    pub passive: bool,
    /// HYOID: each muscle's force at full activation as OpenSim 4.6
    /// computes it (`opensim`, the default) or truly along its tendon
    /// (`along-tendon`: times the fibre's cos(pennation); docs/model.md
    /// §HYOID statics).
    #[arg(long, value_name = "HOW", default_value = "opensim")]
    pub fibre_force: crate::core::chain::statics::FibreForce,
}

impl ValueEnum for crate::core::chain::statics::FibreForce {
    fn value_variants<'a>() -> &'a [Self] {
        &crate::core::chain::statics::FibreForce::ALL
    }
    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(PossibleValue::new(self.name()).help(self.label()))
    }
}

impl ValueEnum for PathMode {
    fn value_variants<'a>() -> &'a [Self] {
        &PathMode::ALL
    }
    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(PossibleValue::new(self.name()))
    }
}

impl ValueEnum for Criterion {
    fn value_variants<'a>() -> &'a [Self] {
        &Criterion::ALL
    }
    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(PossibleValue::new(self.name()))
    }
}

impl ValueEnum for crate::core::options::ForceLength {
    fn value_variants<'a>() -> &'a [Self] {
        &crate::core::options::ForceLength::ALL
    }
    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(PossibleValue::new(self.name()))
    }
}

impl ValueEnum for Angle {
    fn value_variants<'a>() -> &'a [Self] {
        &Angle::ALL
    }
    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(PossibleValue::new(self.name()))
    }
}

impl PoseArgs {
    pub fn pose(&self) -> Pose {
        Pose::from_deg(self.beta, self.alpha, self.gamma)
    }
}

impl LoadArgs {
    /// The 1991 model's loads (its head weight, a helmet at TC where no
    /// centre is given).
    pub fn loads(&self, model: &Model) -> Result<Loads, String> {
        snijders_options(model, &self.options(&RequestOptions::default()))?;
        snijders_loads(model, &self.request_loads()?)
    }

    /// The loads as a request gives them to any model.
    pub fn request_loads(&self) -> Result<RequestLoads, String> {
        let helmet_com_mm = match &self.helmet_com {
            None => None,
            Some(s) => Some(parse_vec3(s).ok_or_else(|| {
                format!("--helmet-com '{s}' is not three numbers: write it as X,Y,Z in mm (the 1991 model: head coordinates; HYOID: its frame, origin the T1–C7 joint centre, x forward, y left, z up), e.g. 80,0,200")
            })?),
        };
        Ok(RequestLoads {
            head_weight_n: self.head_weight,
            acceleration_g: DVec3::new(self.gx, self.gy, self.gz),
            helmet_mass_kg: self.helmet_mass,
            helmet_com_mm,
            segment_weights: self.segment_weights,
        })
    }

    /// The global options with this command's `--passive` and
    /// `--fibre-force`.
    pub fn options(&self, global: &RequestOptions) -> RequestOptions {
        RequestOptions {
            passive: self.passive,
            fibre_force: self.fibre_force,
            ..*global
        }
    }

    /// A whole request: the pose, these loads, `NAME=DEG` coordinates and
    /// the global options.
    pub fn request(
        &self,
        global: &RequestOptions,
        pose: &PoseArgs,
        coordinates: &[String],
    ) -> Result<Request, String> {
        let mut coordinates_deg = Vec::new();
        for c in coordinates {
            let (name, value) = c
                .split_once('=')
                .ok_or_else(|| format!("--coordinate {c:?}: write NAME=DEGREES, e.g. pitch1=10"))?;
            let deg: f64 = value
                .trim()
                .parse()
                .map_err(|_| format!("--coordinate {c:?}: {value:?} is not a number of degrees"))?;
            coordinates_deg.push((name.trim().to_string(), deg));
        }
        Ok(Request {
            head_deg: [pose.beta, pose.alpha, pose.gamma],
            coordinates_deg,
            loads: self.request_loads()?,
            options: self.options(global),
        })
    }
}

pub use crate::core::ids::parse_vec3;
