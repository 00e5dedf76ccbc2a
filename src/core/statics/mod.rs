//! Statics (§2.2, Appendix B): the free bodies solved one after another.
//!
//! In each step, the forces already known (loads, forces found in earlier
//! steps, the reversed reaction of the step before) act on the free body.
//! For every subset of three unknown magnitudes the 6×6 system of
//! Appendix B is solved; since the joint reaction has no moment about its
//! own point, this splits into a 3×3 moment system for the magnitudes and the
//! force balance for the reaction. Subsets in which a muscle would push are
//! rejected; of the rest, the one with the smallest joint reaction is kept.

mod forces;
mod joint;
mod loads;
mod step;

use glam::DVec3;

pub use joint::JointLoad;
pub use loads::{
    Helmet, Loads, MAX_ACCELERATION_G, MAX_HEAD_WEIGHT_N, MAX_HELMET_MASS_KG, MAX_HELMET_OFFSET_MM,
    STANDARD_GRAVITY_M_S2,
};

use super::criterion::Criterion;
use super::error::InputError;
use super::kinematics::{Kinematics, Pose};
use super::model::{Model, Unknown, MAX_UNKNOWNS_PER_STEP};
use super::options::SolveOptions;
use super::wrap::path::{muscle_path, MusclePath, PathCache};
use crate::core::ids::{MuscleId, StepId};
use forces::ligament_direction;
use step::{capacity_bounds, criterion_sizes};

/// Length (mm) that turns a moment into a force scale for the tolerances.
const MOMENT_SCALE_MM: f64 = 100.0;

/// What a force is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ForceKind {
    Load,
    Muscle,
    Contact,
    Reaction,
}

/// One force acting on a free body.
#[derive(Debug, Clone, PartialEq)]
pub struct AppliedForce<'m> {
    /// As in the paper: FTRL…FSR, FRC, FN, FK, FR, FT; `W` for the head's
    /// weight under acceleration and `helmet` for the helmet's.
    pub name: &'m str,
    pub kind: ForceKind,
    /// The force as it acts on this body (N).
    pub vector_n: DVec3,
    /// Its point of application (mm).
    pub point_mm: DVec3,
    /// Signed magnitude: ≥ 0 for muscles, loads and reactions; for the ligament,
    /// + along its direction on its own body.
    pub value_n: f64,
}

/// The unknowns a step's criterion made active: the paper's three, or
/// every non-zero one of an optimisation criterion. Reads as a slice.
#[derive(Clone, Copy, PartialEq, Eq)]
pub struct Chosen {
    items: [Unknown; MAX_UNKNOWNS_PER_STEP],
    len: usize,
}

impl Chosen {
    fn new(list: impl IntoIterator<Item = Unknown>) -> Chosen {
        let mut c = Chosen {
            items: [Unknown::Muscle(MuscleId(0)); MAX_UNKNOWNS_PER_STEP],
            len: 0,
        };
        for u in list.into_iter().take(MAX_UNKNOWNS_PER_STEP) {
            c.items[c.len] = u;
            c.len += 1;
        }
        c
    }
}

impl std::ops::Deref for Chosen {
    type Target = [Unknown];
    fn deref(&self) -> &[Unknown] {
        &self.items[..self.len]
    }
}

impl std::fmt::Debug for Chosen {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list().entries(self.iter()).finish()
    }
}

/// The result of one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepSolution {
    /// The chosen unknowns: the paper's subset of three, or those an
    /// optimisation criterion made non-zero.
    pub chosen: Chosen,
    /// The joint reaction on this step's free body (N).
    pub reaction_n: DVec3,
    /// How many subsets gave a tension-only equilibrium.
    pub feasible_subsets: usize,
    /// The optimisation criterion's solver failed and the paper's subset was
    /// kept (never seen in the tests; reported if it happens).
    pub criterion_fallback: bool,
}

/// Why a pose has no solution.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// Every step found a tension-only equilibrium.
    Ok,
    /// Step `step` (index into [`Model::steps`]) has no subset that balances
    /// the body with muscles that only pull; later steps are not solved.
    Infeasible { step: StepId },
}

/// Forces and reactions of the whole model in one pose.
#[derive(Debug, Clone)]
pub struct Solution {
    pub kin: Kinematics,
    pub loads: Loads,
    /// The options it was solved with.
    pub options: SolveOptions,
    /// Each muscle's path (straight or wrapped, as `options.paths`),
    /// indexed as [`Model::muscles`].
    pub paths: Vec<MusclePath>,
    /// Muscle magnitudes (N, ≥ 0 up to rounding), indexed as [`Model::muscles`].
    /// Zero for muscles not chosen and for steps not solved.
    pub muscle_n: Vec<f64>,
    /// Signed ligament magnitudes (N), indexed as [`Model::ligaments`].
    pub ligament_n: Vec<f64>,
    /// One entry per step; `None` where the step was not solved.
    pub steps: Vec<Option<StepSolution>>,
    pub status: Status,
    /// The criterion that shared the loads (`options.criterion`, kept as
    /// the field it has always been).
    pub criterion: Criterion,
    /// Each muscle's weight in the criterion (cross-section in cm² for
    /// min-stress², capacity per N/cm² of stress for min-max-activation);
    /// empty for the other criteria, whose weights are all 1.
    sizes: Vec<f64>,
    /// Each muscle's capacity (N) with the capacity-bounded option; empty
    /// without it.
    upper_n: Vec<f64>,
}

impl Solution {
    /// Places the model and solves every step.
    ///
    /// Returns: an error for an out-of-range pose or implausible loads; a pose
    /// with no tension-only equilibrium is not an error but a
    /// [`Status::Infeasible`] solution.
    ///
    /// # Example
    /// ```
    /// use neckload::core::{Loads, Model, Pose, Solution, Status};
    /// let model = Model::builtin().expect("built-in model");
    /// let s = Solution::solve(&model, Pose::NEUTRAL, Loads::default_for(&model)).expect("valid input");
    /// assert_eq!(s.status, Status::Ok);
    /// let fr = s.reaction_n(&model, "FR").expect("solved").length();
    /// assert!((fr - 130.0).abs() < 5.0); // Table 1: 130 N
    /// ```
    pub fn solve(model: &Model, pose: Pose, loads: Loads) -> Result<Solution, InputError> {
        Solution::solve_with(
            model,
            pose,
            loads,
            &model.defaults,
            &mut PathCache::default(),
        )
    }

    /// As [`Solution::solve`] with `options` instead of the model file's
    /// defaults, warm-starting iterative wrapped paths from (and updating)
    /// `cache`, the state of the last pose solved.
    pub fn solve_with(
        model: &Model,
        pose: Pose,
        loads: Loads,
        options: &SolveOptions,
        cache: &mut PathCache,
    ) -> Result<Solution, InputError> {
        loads.check()?;
        let kin = Kinematics::new(model, pose)?;
        let mut paths = Vec::with_capacity(model.muscles.len());
        for mi in 0..model.muscles.len() {
            let path =
                muscle_path(model, &kin, MuscleId(mi), options.paths, cache).map_err(|e| {
                    InputError::Wrap {
                        muscle: model.muscles[mi].name.clone(),
                        surface: model.surfaces[e.surface].name.clone(),
                        problem: e.error,
                    }
                })?;
            paths.push(path);
        }
        let sizes = criterion_sizes(model, options, &paths)?;
        let upper_n = if options.bounded {
            capacity_bounds(model, options, &paths)?
        } else {
            Vec::new()
        };
        let mut sol = Solution {
            kin,
            loads,
            options: *options,
            paths,
            muscle_n: vec![0.0; model.muscles.len()],
            ligament_n: vec![0.0; model.ligaments.len()],
            steps: vec![None; model.steps.len()],
            status: Status::Ok,
            criterion: options.criterion,
            sizes,
            upper_n,
        };
        let ligament_dir = sol.ligament_dirs(model);
        for si in 0..model.steps.len() {
            match sol.solve_step(model, si, &ligament_dir) {
                Some(s) => sol.steps[si] = Some(s),
                None => {
                    sol.status = Status::Infeasible { step: StepId(si) };
                    break;
                }
            }
        }
        Ok(sol)
    }

    /// The unit direction of each ligament force on its own body in this
    /// pose, in model order.
    fn ligament_dirs(&self, model: &Model) -> Vec<DVec3> {
        model
            .ligaments
            .iter()
            .map(|c| ligament_direction(&self.kin, c))
            .collect()
    }

    /// Every force acting on step `si`'s free body, its own reaction included.
    pub fn forces_on_step<'m>(&self, model: &'m Model, si: usize) -> Vec<AppliedForce<'m>> {
        let dirs = self.ligament_dirs(model);
        let mut out = Vec::new();
        self.for_each_force(model, si, true, &dirs, |f| out.push(f));
        out
    }

    /// The joint reaction of the step whose reaction is called `name`, as it
    /// acts on that step's free body; `None` if not solved.
    pub fn reaction_n(&self, model: &Model, name: &str) -> Option<DVec3> {
        let si = model.steps.iter().position(|s| s.reaction.name == name)?;
        self.steps[si].map(|s| s.reaction_n)
    }

    /// A muscle's force magnitude by name.
    pub fn muscle_by_name(&self, model: &Model, name: &str) -> Option<f64> {
        model.muscle_id(name).map(|i| self.muscle_n[i])
    }

    /// A ligament force's signed magnitude by name.
    pub fn ligament_by_name(&self, model: &Model, name: &str) -> Option<f64> {
        model
            .ligaments
            .iter()
            .position(|c| c.name == name)
            .map(|i| self.ligament_n[i])
    }

    /// The net force (N) and moment about the origin (N·mm) on step `si`'s
    /// free body: zero up to rounding when the step is solved.
    pub fn residual(&self, model: &Model, si: usize) -> (DVec3, DVec3) {
        let mut f = DVec3::ZERO;
        let mut m = DVec3::ZERO;
        for a in self.forces_on_step(model, si) {
            f += a.vector_n;
            m += a.point_mm.cross(a.vector_n);
        }
        (f, m)
    }

    /// Whether the step that solves unknown `u` was solved (false after an
    /// infeasible step, and for unknowns no step lists).
    pub fn solved(&self, model: &Model, u: Unknown) -> bool {
        model
            .steps
            .iter()
            .position(|s| s.unknowns.contains(&u))
            .is_some_and(|si| self.steps[si].is_some())
    }

    /// Contact `ci`'s unit direction on its own body in this pose.
    pub fn ligament_direction(&self, model: &Model, ci: usize) -> DVec3 {
        model
            .ligaments
            .get(ci)
            .map_or(DVec3::ZERO, |c| ligament_direction(&self.kin, c))
    }

    /// Whether every step is solved.
    pub fn is_ok(&self) -> bool {
        self.status == Status::Ok
    }
}
