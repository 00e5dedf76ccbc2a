//! The chain model file, as read by serde (`kind = "chain"`;
//! docs/model.md §HYOID): the same conventions as the lumped model's
//! file (`schema`, `name`, `source` on every entry, mm in the model's
//! frame, neutral positions, a body's joint as a list of elementary
//! rotations composed `m1 · m2 · …`), with the tables a chain of
//! OpenSim bodies needs.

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
    pub(crate) muscle: Vec<Spanned<RawMuscle>>,
    #[serde(default)]
    pub(crate) bushing: Vec<Spanned<RawBushing>>,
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
    #[serde(default)]
    pub(crate) minimum_activation: f64,
    pub(crate) active_force_length: [f64; 5],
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
    #[allow(dead_code)]
    pub(crate) source: String,
}
