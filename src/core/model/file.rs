//! The model file format, as read by serde: every table of
//! `assets/models/*.toml`, each item kept with its place in the file
//! (`Spanned`) so that a check can name the line. `check` turns these into
//! the model's types.

use serde::Deserialize;
use toml::Spanned;

#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawModel {
    pub(crate) schema: Spanned<u32>,
    pub(crate) name: String,
    pub(crate) source: String,
    pub(crate) points: Vec<Spanned<RawPoint>>,
    pub(crate) ranges: RawRanges,
    pub(crate) loads: RawLoads,
    pub(crate) body: Vec<Spanned<RawBody>>,
    pub(crate) muscle: Vec<Spanned<RawMuscle>>,
    #[serde(default)]
    pub(crate) contact: Vec<Spanned<RawContact>>,
    pub(crate) coupling: Vec<Spanned<RawCoupling>>,
    pub(crate) step: Vec<Spanned<RawStep>>,
    #[serde(default)]
    pub(crate) surface: Vec<Spanned<RawSurface>>,
    pub(crate) paths: Option<Spanned<String>>,
    pub(crate) criterion: Option<Spanned<String>>,
    #[serde(default)]
    pub(crate) segment: Vec<Spanned<RawMass>>,
    #[serde(default)]
    pub(crate) unrepresented: Vec<Spanned<RawPart>>,
}

/// A real muscle (or part of one) a line stands for, or that no line
/// stands for (`[[unrepresented]]`, with its `reason`).
#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawPart {
    pub(crate) muscle: String,
    /// Its name in 003 Table B3.
    pub(crate) b3: String,
    pub(crate) cm2: f64,
    #[serde(default)]
    pub(crate) reason: Option<String>,
}

#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawMass {
    pub(crate) name: String,
    pub(crate) body: String,
    pub(crate) mass_kg: f64,
    pub(crate) com_mm: [f64; 3],
    pub(crate) source: String,
}

#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawSurface {
    pub(crate) name: String,
    #[serde(default)]
    pub(crate) label: String,
    pub(crate) body: String,
    pub(crate) shape: String,
    pub(crate) radius_mm: Option<f64>,
    pub(crate) half_length_mm: Option<f64>,
    pub(crate) radii_mm: Option<[f64; 3]>,
    pub(crate) centre_mm: [f64; 3],
    #[serde(default = "z_axis")]
    pub(crate) axis: [f64; 3],
    pub(crate) x_axis: Option<[f64; 3]>,
    pub(crate) muscles: Vec<String>,
    pub(crate) source: String,
}

pub(crate) fn z_axis() -> [f64; 3] {
    [0.0, 0.0, 1.0]
}

#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawRanges {
    pub(crate) beta: Spanned<RawRange>,
    pub(crate) alpha: Spanned<RawRange>,
    pub(crate) gamma: Spanned<RawRange>,
}

#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawRange {
    pub(crate) min_deg: f64,
    pub(crate) max_deg: f64,
    #[allow(dead_code)]
    pub(crate) source: String,
}

#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawLoads {
    pub(crate) head_weight_n: Spanned<RawScalar>,
    pub(crate) head_load_point: Spanned<RawPointRef>,
    pub(crate) acceleration_g: Spanned<RawVector>,
}

#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawScalar {
    pub(crate) value: f64,
    #[allow(dead_code)]
    pub(crate) source: String,
}

#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawVector {
    pub(crate) value: [f64; 3],
    #[allow(dead_code)]
    pub(crate) source: String,
}

#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawPointRef {
    pub(crate) point: String,
    #[allow(dead_code)]
    pub(crate) source: String,
}

#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawPoint {
    pub(crate) name: String,
    pub(crate) body: String,
    pub(crate) xyz_mm: [f64; 3],
    #[serde(default)]
    pub(crate) label: String,
    pub(crate) source: String,
}

#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawBody {
    pub(crate) name: String,
    #[serde(default)]
    pub(crate) label: String,
    pub(crate) parent: Option<String>,
    #[serde(default)]
    pub(crate) joint: Vec<Spanned<RawMotion>>,
    pub(crate) source: String,
}

#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawMotion {
    pub(crate) coordinate: String,
    pub(crate) rotation: Option<RawAxis>,
    pub(crate) translation: Option<RawTranslation>,
    pub(crate) source: String,
}

#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawAxis {
    pub(crate) through: String,
    pub(crate) direction: Option<[f64; 3]>,
    pub(crate) toward: Option<String>,
    pub(crate) bisector: Option<[RawDir; 2]>,
    #[serde(default)]
    pub(crate) flip: bool,
}

#[derive(Deserialize, Clone)]
#[serde(untagged)]
pub(crate) enum RawDir {
    Point(String),
    Vector([f64; 3]),
}

#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawTranslation {
    pub(crate) from: String,
    pub(crate) toward: String,
    pub(crate) reference_mm: f64,
}

#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawMuscle {
    pub(crate) name: String,
    #[serde(default)]
    pub(crate) label: String,
    pub(crate) points: [String; 2],
    pub(crate) side: String,
    pub(crate) source: String,
    pub(crate) pcsa: Option<RawPcsa>,
}

#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawPcsa {
    pub(crate) cm2: f64,
    #[allow(dead_code)]
    pub(crate) source: String,
    #[serde(default)]
    pub(crate) represents: Vec<RawPart>,
}

#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawContact {
    pub(crate) name: String,
    #[serde(default)]
    pub(crate) label: String,
    pub(crate) point: String,
    pub(crate) body: String,
    pub(crate) other: String,
    pub(crate) direction_cross: RawCross,
    pub(crate) source: String,
}

#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawCross {
    pub(crate) along: [String; 2],
    pub(crate) axis: [f64; 3],
    pub(crate) axis_body: String,
}

#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawCoupling {
    pub(crate) coordinate: String,
    #[serde(default)]
    pub(crate) label: String,
    pub(crate) driver: String,
    pub(crate) unit: String,
    pub(crate) source: String,
    pub(crate) segments: Vec<Spanned<RawPiece>>,
}

#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawPiece {
    pub(crate) from: f64,
    pub(crate) to: f64,
    pub(crate) at: f64,
    pub(crate) value: f64,
    pub(crate) slope: [f64; 2],
}

#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawStep {
    pub(crate) name: String,
    #[serde(default)]
    pub(crate) label: String,
    pub(crate) bodies: Vec<String>,
    pub(crate) reaction: RawReaction,
    pub(crate) unknowns: Vec<String>,
    pub(crate) choose: usize,
    pub(crate) source: String,
}

#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawReaction {
    pub(crate) name: String,
    pub(crate) point: String,
    #[serde(default)]
    pub(crate) label: String,
    #[serde(default)]
    pub(crate) frame: Option<RawJointFrame>,
}

/// `frame = { along = [P, Q] | plane = [P, Q, R], body = B, source = … }`.
#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawJointFrame {
    #[serde(default)]
    pub(crate) along: Option<Vec<String>>,
    #[serde(default)]
    pub(crate) plane: Option<Vec<String>>,
    pub(crate) body: String,
    pub(crate) source: String,
}
