//! The chain model file, as read by serde (`kind = "chain"`;
//! docs/model.md §HYOID): the same conventions as the lumped model's
//! file (`schema`, `name`, `source` on every entry, mm in the model's
//! frame, neutral positions, a body's joint as a list of elementary
//! rotations composed `m1 · m2 · …`), with the tables a chain of
//! OpenSim bodies needs.
//!
//! Layer: model (tests/layers.rs reads this line).

use serde::Deserialize;
use toml::Spanned;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawChain {
    pub(crate) schema: Spanned<u32>,
    pub(crate) kind: Spanned<String>,
    pub(crate) name: String,
    pub(crate) source: String,
    pub(crate) opensim_origin_m: [f64; 3],
    pub(crate) gravity_m_s2: [f64; 3],
    pub(crate) coordinate: Vec<Spanned<RawCoordinate>>,
    #[serde(default)]
    pub(crate) coupler: Vec<Spanned<RawCoupler>>,
    pub(crate) body: Vec<Spanned<RawBody>>,
    #[serde(default)]
    pub(crate) muscle: Vec<Spanned<RawMuscle>>,
    #[serde(default)]
    pub(crate) bushing: Vec<Spanned<RawBushing>>,
    #[serde(default)]
    pub(crate) damper: Vec<Spanned<RawDamper>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawCoordinate {
    pub(crate) name: String,
    pub(crate) label: String,
    pub(crate) range_rad: [f64; 2],
    #[allow(dead_code)]
    pub(crate) source: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawCoupler {
    pub(crate) name: String,
    pub(crate) independent: Spanned<String>,
    pub(crate) slope: f64,
    #[serde(default)]
    pub(crate) offset: f64,
    #[allow(dead_code)]
    pub(crate) source: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawFrame {
    pub(crate) origin_mm: [f64; 3],
    pub(crate) x: [f64; 3],
    pub(crate) y: [f64; 3],
    pub(crate) z: [f64; 3],
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawRotation {
    pub(crate) through_mm: [f64; 3],
    pub(crate) direction: [f64; 3],
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawMotion {
    pub(crate) coordinate: Spanned<String>,
    pub(crate) rotation: RawRotation,
    pub(crate) scale: f64,
    #[serde(default)]
    pub(crate) offset: f64,
    #[allow(dead_code)]
    pub(crate) source: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawBody {
    pub(crate) name: String,
    pub(crate) label: String,
    pub(crate) parent: Option<Spanned<String>>,
    pub(crate) mass_kg: f64,
    pub(crate) com_mm: [f64; 3],
    pub(crate) inertia_kg_mm2: [f64; 6],
    pub(crate) frame: RawFrame,
    #[serde(default)]
    pub(crate) joint: Vec<Spanned<RawMotion>>,
    /// The compression axis of its joint with its parent at neutral
    /// (model frame; docs/model.md §Joint frames). None: the body frame's
    /// y axis.
    #[serde(default)]
    pub(crate) compression_axis: Option<Spanned<[f64; 3]>>,
    #[allow(dead_code)]
    pub(crate) source: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawPathPoint {
    pub(crate) body: Spanned<String>,
    pub(crate) xyz_mm: [f64; 3],
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawMuscle {
    pub(crate) name: String,
    pub(crate) label: String,
    pub(crate) group: String,
    pub(crate) side: Spanned<String>,
    pub(crate) max_isometric_force_n: f64,
    pub(crate) optimal_fibre_length_mm: f64,
    pub(crate) tendon_slack_length_mm: f64,
    pub(crate) pennation_at_optimal_rad: f64,
    #[serde(default = "defaults::minimum_activation")]
    pub(crate) minimum_activation: f64,
    pub(crate) active_force_length: [f64; 5],
    /// "rigid" or "compliant" (OpenSim's `ignore_tendon_compliance`).
    #[serde(default = "compliant")]
    pub(crate) tendon: Spanned<String>,
    #[serde(default = "defaults::max_contraction_velocity")]
    pub(crate) max_contraction_velocity_per_s: f64,
    #[serde(default = "defaults::activation_time_constant")]
    pub(crate) activation_time_constant_s: f64,
    #[serde(default = "defaults::deactivation_time_constant")]
    pub(crate) deactivation_time_constant_s: f64,
    #[serde(default = "yes")]
    pub(crate) activation_dynamics: bool,
    #[serde(default = "defaults::default_activation")]
    pub(crate) default_activation: f64,
    #[serde(default = "defaults::fibre_damping")]
    pub(crate) fibre_damping: f64,
    #[serde(default = "defaults::maximum_pennation")]
    pub(crate) maximum_pennation_rad: f64,
    #[serde(default = "defaults::force_velocity")]
    pub(crate) force_velocity: [f64; 8],
    #[serde(default = "defaults::tendon_strain")]
    pub(crate) tendon_strain_at_one_norm_force: f64,
    pub(crate) path: Vec<RawPathPoint>,
    #[allow(dead_code)]
    pub(crate) source: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawBushing {
    pub(crate) name: String,
    pub(crate) parent: Spanned<String>,
    pub(crate) child: Spanned<String>,
    pub(crate) axes: [[f64; 3]; 3],
    pub(crate) rotational_stiffness_nm_per_rad: [f64; 3],
    #[serde(default)]
    pub(crate) rotational_damping_nm_s_per_rad: [f64; 3],
    #[allow(dead_code)]
    pub(crate) source: String,
}

/// A linear damper along a path (seed 001's muscles: F = c·v, pulling
/// only).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawDamper {
    pub(crate) name: String,
    pub(crate) label: String,
    pub(crate) damping_n_s_per_m: f64,
    pub(crate) path: Vec<RawPathPoint>,
    #[allow(dead_code)]
    pub(crate) source: String,
}

fn compliant() -> Spanned<String> {
    Spanned::new(0..0, "compliant".to_string())
}

fn yes() -> bool {
    true
}

/// OpenSim 4.6's defaults for a Millard2012EquilibriumMuscle's properties
/// a file leaves out (Muscle.cpp, Millard2012EquilibriumMuscle.cpp,
/// ForceVelocityCurve.cpp, TendonForceLengthCurve.cpp `constructProperties`).
pub mod defaults {
    pub fn max_contraction_velocity() -> f64 {
        10.0
    }
    pub fn activation_time_constant() -> f64 {
        0.010
    }
    pub fn deactivation_time_constant() -> f64 {
        0.040
    }
    pub fn default_activation() -> f64 {
        0.05
    }
    pub fn fibre_damping() -> f64 {
        0.1
    }
    pub fn maximum_pennation() -> f64 {
        0.1f64.acos()
    }
    /// Concentric slope at and near v_max, isometric slope, eccentric
    /// slope at and near v_max, the eccentric force multiplier, concentric
    /// and eccentric curviness.
    pub fn force_velocity() -> [f64; 8] {
        [0.0, 0.25, 5.0, 0.0, 0.15, 1.4, 0.6, 0.9]
    }
    pub fn tendon_strain() -> f64 {
        0.049
    }
    /// OpenSim's default minimum activation.
    pub fn minimum_activation() -> f64 {
        0.01
    }
}
