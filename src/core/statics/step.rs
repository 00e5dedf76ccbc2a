//! One step of the sequential statics: the known loads on the free body,
//! the paper's rule over every 3-subset of unknowns (§2.2, Appendix B), and
//! an optimisation criterion from the paper's vertex.

use glam::{DMat3, DVec3};

use super::{Chosen, Solution, StepSolution, MOMENT_SCALE_MM};
use crate::core::criterion::{Criterion, StepProblem, UnitUnknown};
use crate::core::error::InputError;
use crate::core::model::{Model, Step, Unknown};
use crate::core::options::SolveOptions;
use crate::core::wrap::path::{neutral_lengths_mm, MusclePath};

/// A subset whose moment matrix has |det| below this fraction of the product
/// of its column lengths is singular (e.g. a mirror pair in a symmetric pose)
/// and is skipped.
const SINGULAR_REL: f64 = 1e-10;
/// A muscle magnitude above −TENSION_REL × (load scale) counts as tension.
const TENSION_REL: f64 = 1e-9;
/// A candidate replaces the best one only if its reaction is smaller by this
/// fraction (makes the choice stable under rounding and scaling).
const TIE_REL: f64 = 1e-9;
/// An optimisation criterion's unknown above this fraction of the load
/// scale counts as active (listed as chosen).
const ACTIVE_REL: f64 = 1e-6;

/// The paper's choice in one step: the tension-only subset of three with the
/// smallest joint reaction.
struct Vertex {
    /// The three magnitudes, in the order of `subset`.
    k: [f64; 3],
    /// Indices into the step's unknowns.
    subset: [usize; 3],
    reaction_n: DVec3,
    /// How many subsets gave a tension-only equilibrium.
    feasible: usize,
}

impl Solution {
    /// Solves step `si` with the solution's criterion: `None` if no
    /// tension-only equilibrium exists.
    pub(super) fn solve_step(
        &mut self,
        model: &Model,
        si: usize,
        ligament_dir: &[DVec3],
    ) -> Option<StepSolution> {
        let step = &model.steps[si];
        let m_pt = self.kin.points_mm[step.reaction.point];
        let (fg, mg) = self.known_load(model, si, ligament_dir, m_pt);
        let scale = fg.length() + mg.length() / MOMENT_SCALE_MM;
        // Force and moment (about the reaction point) of each unknown at
        // unit magnitude on this step's bodies.
        let mut dirs = Vec::with_capacity(step.unknowns.len());
        let mut moms = Vec::with_capacity(step.unknowns.len());
        for &u in &step.unknowns {
            let (d, m) = self.unit_load(model, si, u, ligament_dir, m_pt);
            dirs.push(d);
            moms.push(m);
        }
        let (dirs, moms) = (&dirs[..], &moms[..]);
        let upper: Vec<f64> = step.unknowns.iter().map(|u| self.upper_of(*u)).collect();
        let vertex = paper_vertex(step, dirs, moms, fg, mg, TENSION_REL * scale, &upper);
        if self.criterion == Criterion::Paper {
            let v = vertex?;
            for (&j, kj) in v.subset.iter().zip(v.k) {
                self.set_unknown(step.unknowns[j], kj);
            }
            return Some(StepSolution {
                chosen: Chosen::new(v.subset.map(|j| step.unknowns[j])),
                reaction_n: v.reaction_n,
                feasible_subsets: v.feasible,
                criterion_fallback: false,
            });
        }
        // An optimisation criterion, from the paper's vertex, or (capacity-
        // bounded, when no 3-subset is within the capacities) from any
        // balance within them.
        let (start, feasible_subsets) = match vertex {
            Some(v) => {
                let mut start = vec![0.0; step.unknowns.len()];
                for (&j, kj) in v.subset.iter().zip(v.k) {
                    start[j] = kj;
                }
                (start, v.feasible)
            }
            None => (bounded_start(step, moms, mg, &upper)?, 0),
        };
        let problem = step_problem_of(
            model,
            si,
            self.criterion,
            (&self.sizes, &self.upper_n),
            dirs,
            moms,
            fg,
            mg,
            scale,
        );
        let (forces, fallback) = if scale > 0.0 {
            match problem.solve(&start) {
                Ok(f) => (f, false),
                Err(_) => (start, true),
            }
        } else {
            (start, false)
        };
        let (reaction, active) = self.apply_forces(step, dirs, fg, &forces, scale);
        Some(StepSolution {
            chosen: Chosen::new(active),
            reaction_n: reaction,
            feasible_subsets,
            criterion_fallback: fallback,
        })
    }

    /// Sets the step's unknowns to `forces`: returns its reaction and the
    /// unknowns active (above rounding).
    fn apply_forces(
        &mut self,
        step: &Step,
        dirs: &[DVec3],
        fg: DVec3,
        forces: &[f64],
        scale: f64,
    ) -> (DVec3, Vec<Unknown>) {
        let mut reaction = -fg;
        let mut active = Vec::new();
        for (j, &u) in step.unknowns.iter().enumerate() {
            let f = forces[j];
            reaction -= dirs[j] * f;
            self.set_unknown(u, f);
            let on = match u {
                Unknown::Muscle(_) => f > ACTIVE_REL * scale,
                Unknown::Ligament(_) => f.abs() > ACTIVE_REL * scale,
            };
            if on {
                active.push(u);
            }
        }
        (reaction, active)
    }

    /// Unknown `u`'s largest magnitude (N): its capacity with the
    /// capacity-bounded option, else infinite.
    fn upper_of(&self, u: Unknown) -> f64 {
        match u {
            Unknown::Muscle(i) => self
                .upper_n
                .get(i.index())
                .copied()
                .unwrap_or(f64::INFINITY),
            Unknown::Ligament(_) => f64::INFINITY,
        }
    }

    /// Sets unknown `u`'s magnitude (N).
    fn set_unknown(&mut self, u: Unknown, value_n: f64) {
        match u {
            Unknown::Muscle(i) => self.muscle_n[i] = value_n,
            Unknown::Ligament(i) => self.ligament_n[i] = value_n,
        }
    }

    /// The net force and moment about `about` of everything already known
    /// on step `si`'s free body (its unknowns at their current values).
    fn known_load(
        &self,
        model: &Model,
        si: usize,
        ligament_dir: &[DVec3],
        about: DVec3,
    ) -> (DVec3, DVec3) {
        let mut fg = DVec3::ZERO;
        let mut mg = DVec3::ZERO;
        self.for_each_force(model, si, false, ligament_dir, |f| {
            fg += f.vector_n;
            mg += (f.point_mm - about).cross(f.vector_n);
        });
        (fg, mg)
    }

    /// Step `si`'s optimisation problem under `criterion`, rebuilt from this
    /// solution (its earlier steps give the known loads), and this
    /// solution's magnitudes of the step's unknowns (N): for checking the
    /// optimality (KKT) conditions. `None` if the step was not solved.
    pub fn step_problem(
        &self,
        model: &Model,
        si: usize,
        criterion: Criterion,
    ) -> Option<(StepProblem, Vec<f64>)> {
        self.steps.get(si)?.as_ref()?;
        let step = &model.steps[si];
        let ligament_dir = self.ligament_dirs(model);
        let m_pt = self.kin.points_mm[step.reaction.point];
        let (mut fg, mut mg) = self.known_load(model, si, &ligament_dir, m_pt);
        let mut dirs = Vec::new();
        let mut moms = Vec::new();
        let mut values = Vec::new();
        for &u in &step.unknowns {
            let (d, m) = self.unit_load(model, si, u, &ligament_dir, m_pt);
            let v = match u {
                Unknown::Muscle(i) => self.muscle_n[i],
                Unknown::Ligament(i) => self.ligament_n[i],
            };
            // The step's own unknowns are in the sums above: take them out.
            fg -= d * v;
            mg -= m * v;
            dirs.push(d);
            moms.push(m);
            values.push(v);
        }
        let scale = fg.length() + mg.length() / MOMENT_SCALE_MM;
        let options = self.options.with_criterion(criterion);
        let sizes = criterion_sizes(model, &options, &self.paths).ok()?;
        let p = step_problem_of(
            model,
            si,
            criterion,
            (&sizes, &self.upper_n),
            &dirs,
            &moms,
            fg,
            mg,
            scale,
        );
        Some((p, values))
    }
}

/// The paper's rule (§2.2, Appendix B): for every 3-subset of the step's
/// unknowns, the 3×3 moment balance about the reaction point by Cramer's
/// rule; subsets in which a muscle would push are rejected; of the rest,
/// the one with the smallest joint reaction. `None` if none pulls only.
// Inlined into `solve_step`, as it was before it was its own function: the
// β sweep took 15–30 % longer in wall time without (same instruction count).
#[inline(always)]
fn paper_vertex(
    step: &Step,
    dirs: &[DVec3],
    moms: &[DVec3],
    fg: DVec3,
    mg: DVec3,
    tension_tol: f64,
    upper: &[f64],
) -> Option<Vertex> {
    let mut best: Option<(f64, Vertex)> = None;
    let mut feasible = 0;
    for sub in &step.subsets {
        let [a, b, c] = *sub;
        let mat = DMat3::from_cols(moms[a], moms[b], moms[c]);
        let det = mat.determinant();
        let col_scale = moms[a].length() * moms[b].length() * moms[c].length();
        // NaN-safe: a NaN determinant is skipped too.
        let regular = det.abs() > SINGULAR_REL * col_scale;
        if !regular {
            continue;
        }
        let rhs = -mg;
        // Cramer's rule.
        let k = [
            DMat3::from_cols(rhs, moms[b], moms[c]).determinant() / det,
            DMat3::from_cols(moms[a], rhs, moms[c]).determinant() / det,
            DMat3::from_cols(moms[a], moms[b], rhs).determinant() / det,
        ];
        let pulls = sub.iter().zip(k).all(|(&j, kj)| match step.unknowns[j] {
            Unknown::Muscle(_) => kj >= -tension_tol && kj <= upper[j] * (1.0 + 1e-9),
            Unknown::Ligament(_) => true,
        });
        if !pulls || !k.iter().all(|v| v.is_finite()) {
            continue;
        }
        feasible += 1;
        let reaction = -fg - dirs[a] * k[0] - dirs[b] * k[1] - dirs[c] * k[2];
        let r = reaction.length();
        let better = match &best {
            None => true,
            Some((rb, _)) => r < rb * (1.0 - TIE_REL),
        };
        if better {
            best = Some((
                r,
                Vertex {
                    k,
                    subset: *sub,
                    reaction_n: reaction,
                    feasible: 0,
                },
            ));
        }
    }
    best.map(|(_, v)| Vertex { feasible, ..v })
}

/// A balance of the step's moments with every muscle between 0 and its
/// upper bound (an LP feasibility problem), for a criterion to start from
/// when no 3-subset is within the capacities; `None` if there is none or no
/// bound is finite (then the 3-subsets were the whole story).
fn bounded_start(step: &Step, moms: &[DVec3], mg: DVec3, upper: &[f64]) -> Option<Vec<f64>> {
    use microlp::{ComparisonOp, OptimizationDirection, Problem};
    if upper.iter().all(|u| u.is_infinite()) {
        return None;
    }
    let mut p = Problem::new(OptimizationDirection::Minimize);
    let vars: Vec<_> = step
        .unknowns
        .iter()
        .zip(upper)
        .map(|(u, up)| match u {
            Unknown::Muscle(_) => p.add_var(1.0, (0.0, *up)),
            Unknown::Ligament(_) => p.add_var(0.0, (f64::NEG_INFINITY, f64::INFINITY)),
        })
        .collect();
    for axis in 0..3 {
        let row: Vec<_> = vars.iter().zip(moms).map(|(v, m)| (*v, m[axis])).collect();
        p.add_constraint(&row[..], ComparisonOp::Eq, -mg[axis]);
    }
    let s = p.solve().ok()?.into_solution().ok()?;
    Some(vars.iter().map(|v| s.var_value(*v)).collect())
}

/// Step `si`'s optimisation problem for `criterion`: each
/// unknown at unit magnitude (`dirs`, `moms`), the known loads, the
/// muscles' weights `sizes` and their upper bounds (capacities; empty:
/// none).
#[allow(clippy::too_many_arguments)]
fn step_problem_of(
    model: &Model,
    si: usize,
    criterion: Criterion,
    (sizes, upper_n): (&[f64], &[f64]),
    dirs: &[DVec3],
    moms: &[DVec3],
    fg: DVec3,
    mg: DVec3,
    scale: f64,
) -> StepProblem {
    StepProblem {
        criterion,
        unknowns: model.steps[si]
            .unknowns
            .iter()
            .enumerate()
            .map(|(j, &u)| UnitUnknown {
                force: dirs[j],
                moment: moms[j],
                muscle: matches!(u, Unknown::Muscle(_)),
                size: match u {
                    Unknown::Muscle(i) => sizes.get(i.index()).copied().unwrap_or(1.0),
                    Unknown::Ligament(_) => 1.0,
                },
                upper_n: match u {
                    Unknown::Muscle(i) => upper_n.get(i.index()).copied().unwrap_or(f64::INFINITY),
                    Unknown::Ligament(_) => f64::INFINITY,
                },
            })
            .collect(),
        known_force_n: fg,
        known_moment_nmm: mg,
        scale_n: scale,
        moment_scale_mm: MOMENT_SCALE_MM,
    }
}

/// Each muscle's capacity per N/cm² of stress: cross-section × the
/// options' force–length factors at its path length (over its neutral
/// length). `for_what` names the option that needs it in the error for a
/// muscle without a cross-section.
fn capacity_per_stress(
    model: &Model,
    options: &SolveOptions,
    paths: &[MusclePath],
    for_what: &'static str,
) -> Result<Vec<f64>, InputError> {
    let neutral = neutral_lengths_mm(model, options.paths);
    model
        .muscles
        .iter()
        .enumerate()
        .map(|(i, m)| {
            let pcsa = m
                .pcsa_cm2
                .filter(|a| *a > 0.0)
                .ok_or_else(|| InputError::Criterion {
                    criterion: for_what,
                    muscle: m.name.clone(),
                })?;
            let l0 = neutral.get(i).copied().filter(|l| *l > 0.0).unwrap_or(1.0);
            let (a, p) = crate::core::muscle::capacity_factors(
                options.force_length,
                paths[i].length_mm / l0,
            );
            Ok(pcsa * (a + p))
        })
        .collect()
}

/// Each muscle's capacity (N) for the capacity-bounded option.
pub(super) fn capacity_bounds(
    model: &Model,
    options: &SolveOptions,
    paths: &[MusclePath],
) -> Result<Vec<f64>, InputError> {
    let per = capacity_per_stress(model, options, paths, "capacity-bounded")?;
    Ok(per.iter().map(|c| c * options.stress.n_per_cm2()).collect())
}

/// Each muscle's weight in the options' criterion (see `Solution::sizes`):
/// the cross-section for min-stress², the capacity per N/cm² for
/// min-max-activation.
pub(super) fn criterion_sizes(
    model: &Model,
    options: &SolveOptions,
    paths: &[MusclePath],
) -> Result<Vec<f64>, InputError> {
    let criterion = options.criterion;
    match criterion {
        Criterion::MinMaxActivation => capacity_per_stress(model, options, paths, criterion.name()),
        Criterion::MinStress2 => model
            .muscles
            .iter()
            .map(|m| {
                m.pcsa_cm2
                    .filter(|a| *a > 0.0)
                    .ok_or_else(|| InputError::Criterion {
                        criterion: criterion.name(),
                        muscle: m.name.clone(),
                    })
            })
            .collect(),
        // Every weight is 1: `step_problem_of` reads a missing one as 1,
        // so nothing is allocated on the paper's path.
        _ => Ok(Vec::new()),
    }
}
