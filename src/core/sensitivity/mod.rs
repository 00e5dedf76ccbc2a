//! The sensitivity analysis of the paper's §4, reproducible.
//!
//! Behavior: the parameters are every non-zero neutral coordinate of every
//! point of the model file (Table 2), the initial inclination φ₀ of the link
//! OE (E turned about O in the sagittal plane, |OE| kept) and the head
//! weight. [`one_at_a_time`] varies each by −10 % and +10 % alone and
//! solves the study poses (neutral and the extreme poses of Table 1);
//! [`RandomStudy`] varies all of them at once, each by a factor drawn
//! uniformly from 0.9…1.1, one seeded sample per index so that samples can
//! be computed in any order, on any number of threads, or a chunk per frame
//! in the browser. Every varied model is built with all the checks of the
//! model file, so a variant that breaks one (a muscle point inside a wrap
//! surface) is counted, not solved. The results are the joint reactions
//! (FN, FK, FR) and FT. docs/model.md §Sensitivity has the choices.
//!
//! # Example
//! ```
//! use neckload::core::model::ModelDraft;
//! use neckload::core::sensitivity::{parameters, RandomStudy, StudySetup};
//! let draft = ModelDraft::builtin().expect("built-in model");
//! let setup = StudySetup::paper(&draft).expect("solvable");
//! assert!(parameters(&draft).iter().any(|p| p.name == "φ₀ (joint)"));
//! let study = RandomStudy::new(setup, 1);
//! let s = study.sample(0);
//! assert_eq!(s.outputs.len(), study.setup.poses.len());
//! ```

use super::criterion::Criterion;
use super::kinematics::Pose;
use super::model::{Model, ModelDraft};
use super::options::SolveOptions;
use super::statics::{Loads, Solution};
use super::wrap::path::PathCache;
use super::wrap::PathMode;

mod one_at_a_time;
mod random;

pub use one_at_a_time::{one_at_a_time, Change, Effect};
pub use random::{spread, RandomStudy, Sample, Spread};

/// The two readings of φ₀ (docs/model.md §Sensitivity).
pub const PHI0_E_ALONE: &str = "φ₀ (E alone)";
pub const PHI0_JOINT: &str = "φ₀ (joint)";

/// The relative change of a parameter (±10 %, §4).
pub const VARIATION: f64 = 0.10;
/// A result moving more than this fraction is "critical" (§4).
pub const CRITICAL: f64 = 0.10;

/// What a parameter changes.
#[derive(Debug, Clone, PartialEq)]
pub enum ParamKind {
    /// One neutral coordinate (0 = x, 1 = y, 2 = z) of a point.
    Coordinate { point: String, axis: usize },
    /// The inclination of OE at neutral, E alone turned about O in the x–z
    /// plane ("φ₀ (E alone)").
    Phi0,
    /// The inclination of OE at neutral as a joint angle: E, C2, C1 and the
    /// head (every moving body) turned about O ("φ₀ (joint)").
    Phi0Joint,
    /// The head weight (a load).
    HeadWeight,
}

/// One parameter of the study.
#[derive(Debug, Clone, PartialEq)]
pub struct Param {
    /// `TC.x`, `φ₀`, `head weight`.
    pub name: String,
    pub kind: ParamKind,
    /// Its value in the model file (mm, degrees or N).
    pub base: f64,
    /// `mm`, `°` or `N`.
    pub unit: &'static str,
}

/// Every parameter of the model file: non-zero point coordinates, φ₀ (if
/// the file has points O and E) and the head weight.
pub fn parameters(draft: &ModelDraft) -> Vec<Param> {
    let mut out = Vec::new();
    for name in draft.point_names() {
        let Some(xyz) = draft.point_mm(&name) else {
            continue;
        };
        for (axis, v) in xyz.iter().enumerate() {
            if *v != 0.0 {
                out.push(Param {
                    name: format!("{name}.{}", ["x", "y", "z"][axis]),
                    kind: ParamKind::Coordinate {
                        point: name.clone(),
                        axis,
                    },
                    base: *v,
                    unit: "mm",
                });
            }
        }
    }
    if let Some(phi) = phi0_deg(draft) {
        out.push(Param {
            name: PHI0_E_ALONE.into(),
            kind: ParamKind::Phi0,
            base: phi,
            unit: "°",
        });
    }
    out.push(Param {
        name: "head weight".into(),
        kind: ParamKind::HeadWeight,
        base: draft.head_weight_n(),
        unit: "N",
    });
    // Last, so that the random study's factors of the others keep their
    // seeds (it does not vary this reading: φ₀ would be varied twice).
    if let Some(phi) = phi0_deg(draft) {
        out.push(Param {
            name: PHI0_JOINT.into(),
            kind: ParamKind::Phi0Joint,
            base: phi,
            unit: "°",
        });
    }
    out
}

/// The inclination of O→E above the ventral horizontal, degrees.
fn phi0_deg(draft: &ModelDraft) -> Option<f64> {
    let (o, e) = (draft.point_mm("O")?, draft.point_mm("E")?);
    Some((e[2] - o[2]).atan2(e[0] - o[0]).to_degrees())
}

/// The draft and loads with each parameter multiplied by its factor
/// (coordinates first, then φ₀ (E alone) turns E, then φ₀ (joint) turns
/// every moving body about O).
fn varied(
    draft: &ModelDraft,
    loads: Loads,
    params: &[Param],
    factors: &[f64],
) -> (ModelDraft, Loads) {
    let mut d = draft.clone();
    let mut l = loads;
    let mut phi_factor = None;
    let mut joint_factor = None;
    for (p, &k) in params.iter().zip(factors) {
        match &p.kind {
            ParamKind::Coordinate { point, axis } => {
                if let Some(mut xyz) = d.point_mm(point) {
                    xyz[*axis] *= k;
                    d.set_point_mm(point, xyz);
                }
            }
            ParamKind::Phi0 => phi_factor = Some(k),
            ParamKind::Phi0Joint => joint_factor = Some(k),
            ParamKind::HeadWeight => l.head_weight_n *= k,
        }
    }
    if let (Some(k), Some(o), Some(e)) = (phi_factor, d.point_mm("O"), d.point_mm("E")) {
        let (dx, dz) = (e[0] - o[0], e[2] - o[2]);
        let r = dx.hypot(dz);
        let phi = dz.atan2(dx) * k;
        d.set_point_mm("E", [o[0] + r * phi.cos(), e[1], o[2] + r * phi.sin()]);
    }
    if let (Some(k), Some(o), Some(phi)) = (joint_factor, d.point_mm("O"), phi0_deg(&d)) {
        d.turn_moving_bodies(o, (phi * (k - 1.0)).to_radians());
    }
    (d, l)
}

/// The poses of the study: neutral and the extreme poses of Table 1.
pub fn study_poses() -> Vec<(String, Pose)> {
    [
        ("neutral", 0.0, 0.0, 0.0),
        ("β 40°", 40.0, 0.0, 0.0),
        ("β −80°", -80.0, 0.0, 0.0),
        ("α 50°", 0.0, 50.0, 0.0),
        ("γ 75°", 0.0, 0.0, 75.0),
    ]
    .into_iter()
    .map(|(n, b, a, g)| (n.to_string(), Pose::from_deg(b, a, g)))
    .collect()
}

/// One varied model at every pose: per pose the results, `None` where
/// there is no equilibrium; `Err` if the varied model file is invalid.
pub type RunResult = Result<Vec<Option<Vec<f64>>>, String>;

/// What every run of a study shares.
#[derive(Clone)]
pub struct StudySetup {
    pub draft: ModelDraft,
    pub params: Vec<Param>,
    /// The lines of action and the criterion every variant is solved with.
    pub options: SolveOptions,
    pub loads: Loads,
    /// Poses whose base model has an equilibrium (others are listed in
    /// `skipped`).
    pub poses: Vec<(String, Pose)>,
    pub skipped: Vec<String>,
    /// The results' names: the joint reactions, then the contacts.
    pub outputs: Vec<String>,
    /// How many of `outputs` are joint reactions.
    pub reactions: usize,
    /// The base model's results, per pose.
    pub base: Vec<Vec<f64>>,
    /// The base head weight (N): FT changes sign across poses, so its
    /// change is measured against the larger of |FT| and this.
    pub head_weight_n: f64,
}

/// The results of one model at one pose (FT signed): one value per output name, or
/// `None` without an equilibrium.
fn outputs_of(model: &Model, sol: &Solution) -> Option<Vec<f64>> {
    if !sol.is_ok() {
        return None;
    }
    let mut v: Vec<f64> = sol
        .steps
        .iter()
        .map(|s| s.map_or(f64::NAN, |r| r.reaction_n.length()))
        .collect();
    v.extend(sol.ligament_n.iter().take(model.ligaments.len()));
    Some(v)
}

impl StudySetup {
    /// A study of `draft` with the paper's settings: straight lines, the
    /// paper's criterion, the file's head weight under 1 G, the study poses.
    pub fn paper(draft: &ModelDraft) -> Result<StudySetup, String> {
        let model = draft.build().map_err(|e| e.to_string())?;
        let loads = Loads::default_for(&model);
        let options = SolveOptions {
            paths: PathMode::Paper,
            criterion: Criterion::Paper,
            ..SolveOptions::default()
        };
        StudySetup::new(draft, options, loads, study_poses())
    }

    /// A study with the given settings and poses.
    pub fn new(
        draft: &ModelDraft,
        options: SolveOptions,
        loads: Loads,
        poses: Vec<(String, Pose)>,
    ) -> Result<StudySetup, String> {
        // Straight lines do not use the wrap surfaces: leave them out, so
        // that a point moved into one does not make the variant invalid.
        let draft = match options.paths {
            PathMode::Paper => draft.clone().without_surfaces(),
            PathMode::Wrapped => draft.clone(),
        };
        let model = draft.build().map_err(|e| e.to_string())?;
        let mut kept = Vec::new();
        let mut skipped = Vec::new();
        let mut base = Vec::new();
        for (name, pose) in poses {
            let sol =
                Solution::solve_with(&model, pose, loads, &options, &mut PathCache::default())
                    .map_err(|e| e.to_string())?;
            match outputs_of(&model, &sol) {
                Some(v) => {
                    kept.push((name, pose));
                    base.push(v);
                }
                None => skipped.push(name),
            }
        }
        let mut outputs: Vec<String> = model
            .steps
            .iter()
            .map(|s| s.reaction.name.clone())
            .collect();
        let reactions = outputs.len();
        outputs.extend(model.ligaments.iter().map(|c| c.name.clone()));
        let head_weight_n = loads.head_weight_n;
        Ok(StudySetup {
            params: parameters(&draft),
            draft,
            head_weight_n,
            options,
            loads,
            poses: kept,
            skipped,
            outputs,
            reactions,
            base,
        })
    }

    /// Builds the model with `factors` and solves every pose: per pose the
    /// results, `None` where there is no equilibrium; `Err` if the varied
    /// model file is invalid.
    pub fn run(&self, factors: &[f64]) -> RunResult {
        let (d, loads) = varied(&self.draft, self.loads, &self.params, factors);
        let model = d.build().map_err(|e| e.message)?;
        Ok(self
            .poses
            .iter()
            .map(|(_, pose)| {
                Solution::solve_with(
                    &model,
                    *pose,
                    loads,
                    &self.options,
                    &mut PathCache::default(),
                )
                .ok()
                .and_then(|s| outputs_of(&model, &s))
            })
            .collect())
    }

    /// Relative change of `value` against the base result `o` at pose `p`:
    /// over |base| for a joint reaction, over max(|base|, head weight) for
    /// a contact (FT).
    pub fn relative(&self, p: usize, o: usize, value: f64) -> f64 {
        let b = self.base[p][o];
        let mut d = b.abs();
        if o >= self.reactions {
            d = d.max(self.head_weight_n);
        }
        (value - b) / d.max(1e-9)
    }
}
