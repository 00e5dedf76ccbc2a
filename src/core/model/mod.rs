//! The model as data: reading and checking a model file.
//!
//! A model file (TOML, see `assets/models/snijders1991.toml`) holds the
//! points, bodies, joints, muscles, the ligament force, coupling laws and the
//! order of the static steps. [`Model::from_toml`] reads it and checks that
//! it is complete and consistent; every error names the file, the line and
//! what is wrong.
//!
//! # Example
//! ```
//! let model = neckload::core::Model::builtin().expect("the built-in model is valid");
//! assert_eq!(model.point("TC").map(|p| p.neutral_mm.x), Some(71.0));
//! ```

mod check;
mod draft;
mod file;

use glam::{DAffine3, DVec3};

use super::coupling::Coupling;
use super::error::ModelError;
use super::ids::Angle;
pub use super::ids::{AngleRange, BodyId, MuscleId, PointId, StepId, SurfaceId};
use super::options::{Criterion, PathMode, SolveOptions};
use super::wrap::geometry::Shape;
pub use draft::ModelDraft;

/// The built-in model file, embedded in the binary.
pub const BUILTIN_MODEL_TOML: &str = include_str!("../../../assets/models/snijders1991.toml");
/// The name the built-in model is reported under in errors.
pub const BUILTIN_MODEL_NAME: &str = "<built-in snijders1991.toml>";

/// The number of unknown magnitudes per static step: with the three
/// components of the joint reaction they fill the 6×6 system of Appendix B.
pub const UNKNOWNS_PER_STEP: usize = 3;
/// Most unknowns one step may have (the criteria that use them all keep
/// them in a fixed-size set).
pub const MAX_UNKNOWNS_PER_STEP: usize = 16;
/// Largest accepted mass of a segment below the head, kg.
pub const MAX_SEGMENT_MASS_KG: f64 = 10.0;

/// A rigid body. Body 0 is the fixed ground (thorax).
#[derive(Debug, Clone)]
pub struct Body {
    pub name: String,
    pub label: String,
    /// `None` only for the ground.
    pub parent: Option<BodyId>,
    /// Elementary motions relative to the parent, composed left to right.
    pub joint: Vec<Motion>,
    pub source: String,
}

/// One elementary joint motion, driven by one coupled coordinate.
#[derive(Debug, Clone)]
pub struct Motion {
    /// Index into [`Model::couplings`].
    pub coordinate: usize,
    pub kind: MotionKind,
    pub source: String,
}

/// What an elementary motion does, in neutral coordinates.
#[derive(Debug, Clone, Copy)]
pub enum MotionKind {
    /// Right-handed rotation by the coordinate (degrees) about a unit axis
    /// through a point.
    Rotation { through_mm: DVec3, axis: DVec3 },
    /// Translation by (coordinate − reference) millimetres along a unit
    /// direction.
    Translation { direction: DVec3, reference_mm: f64 },
}

/// A named point fixed in a body.
#[derive(Debug, Clone)]
pub struct Point {
    pub name: String,
    pub body: BodyId,
    /// Position in the neutral pose, in the model frame (mm).
    pub neutral_mm: DVec3,
    pub label: String,
    pub source: String,
}

/// Which side of the body a muscle lies on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    Left,
    Right,
    Middle,
}

/// A muscle line of action between two points on different bodies. It only
/// pulls: on each body towards the other point.
#[derive(Debug, Clone)]
pub struct Muscle {
    pub name: String,
    pub label: String,
    pub points: [PointId; 2],
    pub side: Side,
    pub source: String,
    /// Physiological cross-section this line stands for, cm² (docs/model.md
    /// §Muscle capacity); `None` if the model file gives none.
    pub pcsa_cm2: Option<f64>,
    /// The wrap surfaces this muscle may wrap over, in the order the path
    /// meets them from its first point (the order of `[[surface]]`).
    pub wraps: Vec<WrapRef>,
    /// The real muscles (003 Table B3) this line stands for; their
    /// cross-sections sum to `pcsa_cm2` (docs/model.md §Muscle capacity).
    pub represents: Vec<MusclePart>,
}

/// A real muscle, or a part of one, with its cross-section (cm², one side
/// for a line of one side, both sides for a midline line or an
/// unrepresented muscle).
#[derive(Debug, Clone, PartialEq)]
pub struct MusclePart {
    pub muscle: String,
    /// Its name in 003 Table B3.
    pub b3: String,
    pub cm2: f64,
    /// Why no line stands for it (only for [`Model::unrepresented`]).
    pub reason: Option<String>,
}

/// A muscle's use of a wrap surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WrapRef {
    /// Index into [`Model::surfaces`].
    pub surface: SurfaceId,
    /// In the surface's frame: the side the path bends to when its straight
    /// line runs exactly through the centre (towards the muscle's neutral
    /// mid-point; docs/model.md §Wrap surfaces).
    pub side: DVec3,
}

/// The ligament force FT (the transverse ligament of the atlas; `[[contact]]`
/// in the model file): not a muscle, a signed magnitude along a
/// direction computed from the pose.
#[derive(Debug, Clone)]
pub struct Ligament {
    pub name: String,
    pub label: String,
    pub point: PointId,
    /// The body the force acts on with its sign.
    pub body: BodyId,
    /// The body the opposite force acts on.
    pub other: BodyId,
    /// Direction = unit((`along[1]` − `along[0]`) × axis), with `axis` a vector
    /// fixed in `axis_body`.
    pub along: [PointId; 2],
    pub axis: DVec3,
    pub axis_body: BodyId,
    pub source: String,
}

/// One unknown magnitude of a static step.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Unknown {
    Muscle(MuscleId),
    Ligament(usize),
}

/// A joint reaction force solved in a step.
#[derive(Debug, Clone)]
pub struct Reaction {
    pub name: String,
    pub label: String,
    pub point: PointId,
    /// The joint's own axes, for compression and shear; `None` if the
    /// model file gives none (docs/model.md §Joint frames).
    pub frame: Option<JointFrame>,
}

/// How a joint's compression axis is found in a pose: from points, so that
/// it turns with the bones.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum JointNormal {
    /// From the first point to the second.
    Along([PointId; 2]),
    /// Normal to the plane of three points, (p1 − p0) × (p2 − p0).
    Plane([PointId; 3]),
}

/// A joint's frame: the compression axis (cranial, the normal), the
/// anterior–posterior axis (the body's x turned with it, made
/// perpendicular to the normal) and the lateral axis (normal × AP, to the
/// left).
#[derive(Debug, Clone, PartialEq)]
pub struct JointFrame {
    pub normal: JointNormal,
    /// The body above the joint, whose x-axis gives the AP direction.
    pub body: BodyId,
    pub source: String,
}

/// One free body of the sequential statics (§2.2, Appendix B).
#[derive(Debug, Clone)]
pub struct Step {
    pub name: String,
    pub label: String,
    pub bodies: Vec<BodyId>,
    pub reaction: Reaction,
    pub unknowns: Vec<Unknown>,
    /// Every subset of `unknowns` of size [`UNKNOWNS_PER_STEP`], as indices
    /// into `unknowns`, in lexicographic order.
    pub subsets: Vec<[usize; UNKNOWNS_PER_STEP]>,
    pub source: String,
}

/// A checked, ready-to-use model.
#[derive(Debug, Clone)]
pub struct Model {
    pub name: String,
    pub source: String,
    /// Ranges of β, α, γ in that order (see [`Angle::index`]).
    pub ranges: [AngleRange; 3],
    pub head_weight_n: f64,
    pub head_load_point: PointId,
    pub acceleration_g: DVec3,
    /// Parents come before children; body 0 is the ground.
    pub bodies: Vec<Body>,
    pub points: Vec<Point>,
    pub muscles: Vec<Muscle>,
    pub ligaments: Vec<Ligament>,
    pub couplings: Vec<Coupling>,
    pub steps: Vec<Step>,
    /// Wrap surfaces (`[[surface]]`).
    pub surfaces: Vec<Surface>,
    /// The solve options the model file names as its defaults (`paths =
    /// …`, `criterion = …`; paper and paper if it names none). What
    /// [`crate::core::Solution::solve`] uses; anything that lets a user
    /// choose passes its own [`SolveOptions`] instead.
    pub defaults: SolveOptions,
    /// Masses of the segments below the head (`[[segment]]`), used when
    /// [`crate::core::Loads::segment_weights`] is on.
    pub segments: Vec<SegmentMass>,
    /// The muscles of 003 Table B3 (or parts of them) no line stands for,
    /// with the reason (`[[unrepresented]]`).
    pub unrepresented: Vec<MusclePart>,
    /// Constants derived from the model, each computed once (on first use,
    /// by the layer that knows how: e.g. the neutral path lengths by the
    /// muscle paths).
    pub constants: Constants,
}

/// Constants derived from a model, computed once per model (as MuJoCo's
/// `mj_setConst` computes `tendon_length0` when the model is compiled). A
/// clone of the model carries them along.
#[derive(Debug, Clone, Default)]
pub struct Constants {
    /// Each muscle's path length in the neutral pose (mm), per [`PathMode`]
    /// (paper, wrapped): see `crate::core::wrap::path::neutral_lengths_mm`.
    pub neutral_length_mm: [std::sync::OnceLock<Vec<f64>>; 2],
}

/// A wrap surface of the model.
#[derive(Debug, Clone)]
pub struct Surface {
    pub name: String,
    pub label: String,
    /// The body it is fixed in.
    pub body: BodyId,
    pub shape: Shape,
    /// From the surface's own frame to the body's neutral model coordinates
    /// (a rotation and a translation, mm).
    pub body_from_surface: DAffine3,
    /// Indices into [`Model::muscles`] of the muscles that may
    /// wrap over it.
    pub muscles: Vec<MuscleId>,
    pub source: String,
}

/// The mass of a segment below the head (001 Table 4.1).
#[derive(Debug, Clone)]
pub struct SegmentMass {
    pub name: String,
    pub body: BodyId,
    pub mass_kg: f64,
    /// Centre of mass in the neutral pose, model frame (mm).
    pub com_mm: DVec3,
    pub source: String,
}

impl Model {
    /// The built-in model (Snijders et al. 1991).
    ///
    /// Returns an error only if the embedded file is broken, which a test
    /// rules out.
    pub fn builtin() -> Result<Model, ModelError> {
        Model::from_toml(BUILTIN_MODEL_TOML, BUILTIN_MODEL_NAME)
    }

    /// Reads and checks a model file.
    ///
    /// Behavior: parses `text` as TOML, resolves every name, checks ranges,
    /// coupling tables and step structure.
    ///
    /// Returns: the model, or the first problem found with the file name
    /// `file_name`, its line and column.
    pub fn from_toml(text: &str, file_name: &str) -> Result<Model, ModelError> {
        ModelDraft::parse(text, file_name)?.build()
    }

    /// Reads a model file from disk.
    pub fn from_path(path: &std::path::Path) -> Result<Model, ModelError> {
        let name = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| ModelError {
            file: name.clone(),
            line: None,
            column: None,
            message: format!("cannot read the model file: {e}"),
        })?;
        Model::from_toml(&text, &name)
    }

    /// This model with `paths` as its default lines of action, as if its
    /// file said `paths = "…"` (for comparing two models; a user's choice is
    /// a [`SolveOptions`] passed to the solver).
    pub fn with_paths(mut self, paths: PathMode) -> Model {
        self.defaults.paths = paths;
        self
    }

    /// This model with `criterion` as its default load sharing, as if its
    /// file said `criterion = "…"`.
    pub fn with_criterion(mut self, criterion: Criterion) -> Model {
        self.defaults.criterion = criterion;
        self
    }

    /// The point with this name.
    pub fn point(&self, name: &str) -> Option<&Point> {
        self.points.iter().find(|p| p.name == name)
    }

    /// Index of the point with this name.
    pub fn point_id(&self, name: &str) -> Option<PointId> {
        self.points.iter().position(|p| p.name == name).map(PointId)
    }

    /// Index of the body with this name.
    pub fn body_id(&self, name: &str) -> Option<BodyId> {
        self.bodies.iter().position(|b| b.name == name).map(BodyId)
    }

    /// Index of the muscle with this name.
    pub fn muscle_id(&self, name: &str) -> Option<MuscleId> {
        self.muscles
            .iter()
            .position(|m| m.name == name)
            .map(MuscleId)
    }

    /// The muscle on the other side: the one whose neutral points are this
    /// one's mirrored in the mid-sagittal plane (y → −y), to 1e-9 mm;
    /// `None` for a midline muscle.
    pub fn mirror_muscle(&self, id: MuscleId) -> Option<MuscleId> {
        let mirrored = |p: PointId| {
            let v = self.points[p].neutral_mm;
            glam::DVec3::new(v.x, -v.y, v.z)
        };
        let m = self.muscles.get(id.index())?;
        let want = m.points.map(mirrored);
        self.muscles
            .iter()
            .enumerate()
            .filter(|(i, _)| *i != id.index())
            .find(|(_, o)| {
                o.points
                    .iter()
                    .zip(&want)
                    .all(|(p, w)| self.points[*p].neutral_mm.distance(*w) < 1e-9)
            })
            .map(|(i, _)| MuscleId(i))
    }

    /// Index of the coupled coordinate with this name.
    pub fn coupling_id(&self, name: &str) -> Option<usize> {
        self.couplings.iter().position(|c| c.name == name)
    }

    /// Range of one head angle.
    pub fn range(&self, angle: Angle) -> AngleRange {
        self.ranges[angle.index()]
    }

    /// The name of an unknown (muscle or ligament).
    pub fn unknown_name(&self, u: Unknown) -> &str {
        match u {
            Unknown::Muscle(i) => &self.muscles[i].name,
            Unknown::Ligament(i) => &self.ligaments[i].name,
        }
    }

    /// The step whose free body contains `body`.
    pub fn step_of_body(&self, body: BodyId) -> Option<usize> {
        self.steps.iter().position(|s| s.bodies.contains(&body))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builtin_model_loads() {
        let m = Model::builtin().expect("built-in model");
        assert_eq!(m.points.len(), 29);
        assert_eq!(m.muscles.len(), 14);
        assert_eq!(m.steps.len(), 3);
        assert_eq!(m.bodies[0].name, "thorax");
    }
}
