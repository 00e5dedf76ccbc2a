//! Neck strength as a dynamometer measures it (docs/validation.md
//! §Strength).
//!
//! Behavior: for a direction u, the strength is the largest push the
//! muscles can exert on the head along u — a pure moment (N·m), or a force
//! at a pad fixed on the head (N) — such that every free body of the model
//! (head, atlas, C2–C7) is in equilibrium with every muscle between 0 and
//! its capacity in the pose, the joint reactions free and the ligament FT of
//! either sign. With the reactions free, each body's force balance only
//! gives its reaction; what constrains the push are the moment balances of
//! the bodies above each joint about that joint's point (B, E, O): three
//! rows per joint, a linear programme ([`lp::Lp`]) solved exactly.
//!
//! Each joint's *ceiling* is the same programme with only that joint's rows:
//! what the muscles crossing it could hold if the other joints were rigid.
//! The smallest ceiling names the joint that limits; the muscle whose
//! capacity, raised by 1 %, raises the strength most is the one that limits.
//!
//! # Example
//! ```
//! use neckload::core::strength::{Principal, Push, StrengthSetup};
//! use neckload::core::{Loads, Model, Pose};
//! let model = Model::builtin().expect("built-in model");
//! let setup = StrengthSetup::new(&model, Pose::NEUTRAL, Loads::default_for(&model),
//!     &model.defaults, Push::Moment).expect("valid pose");
//! let ext = setup.principal(Principal::Extension);
//! let flex = setup.principal(Principal::Flexion);
//! assert!(ext.chain_nm().expect("holds") > flex.chain_nm().expect("holds"));
//! ```

mod directions;
pub mod lp;
mod measured;

use glam::DVec3;

pub use directions::{sphere, Plane, Principal, MAX_DIRECTIONS};
use lp::{Lp, LpError, LpSolution};
pub use measured::{measured, Measured, MEASURED};

use super::capacity::{capacities, neutral_lengths_mm};
use super::error::InputError;
use super::kinematics::Pose;
use super::model::{BodyId, Model};
use super::options::SolveOptions;
use super::statics::{ForceKind, Loads, Solution};
use super::wrap::path::PathCache;
use crate::core::ids::{MuscleId, StepId};

/// N·mm in a N·m.
const NMM_PER_NM: f64 = 1000.0;
/// Below this a moment coefficient is rounding noise (N·mm, or mm).
const ROUNDING_NMM: f64 = 1e-9;
/// A muscle within this fraction of its capacity is at its capacity.
const AT_CAPACITY_REL: f64 = 1e-6;
/// The largest angle (°) between a direction and the moment about O a
/// pad force can give (beyond it the pad is reported as unable to push).
pub const PAD_OFF_AXIS_DEG: f64 = 25.0;
/// How much one muscle's capacity is raised to see whether it limits.
const PROBE_REL: f64 = 0.01;

/// What pushes against the head.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Push {
    /// A pure moment on the head (strength in N·m).
    Moment,
    /// A force at a pad fixed on the head at `head_mm` (head coordinates:
    /// the model frame in the neutral pose), perpendicular to the lever
    /// from O, so that its moment about O is along the direction (strength
    /// in N, and its moments about O and B in N·m).
    Pad { head_mm: DVec3 },
}

/// The muscles' best push in one direction.
#[derive(Debug, Clone, PartialEq)]
pub struct Hold {
    /// The push: N·m for a moment, N for a pad.
    pub push: f64,
    /// Its moment along the direction about O (C7–T1) and about B
    /// (C0–C1), N·m: both equal to `push` for a pure moment.
    pub about_o_nm: f64,
    pub about_b_nm: f64,
    /// Each muscle's force at the optimum (N), model order.
    pub muscle_n: Vec<f64>,
    /// Each ligament's signed force (N), model order.
    pub ligament_n: Vec<f64>,
}

/// The strength in one direction.
#[derive(Debug, Clone, PartialEq)]
pub struct DirectionStrength {
    /// The muscles' moment on the head, unit, thorax frame.
    pub direction: DVec3,
    pub principal: Option<Principal>,
    /// Every joint's balance at once: what a dynamometer measures.
    pub chain: Result<Hold, LpError>,
    /// Each joint's ceiling in the push's unit, model step order (FN, FK,
    /// FR): unbounded where the free ligament force alone can balance the
    /// push there (FT about E in the sagittal plane), infeasible where that
    /// joint alone cannot hold the pose's loads.
    pub ceilings: Vec<Result<f64, LpError>>,
    /// The joint whose ceiling is the strength (`None`: no single joint,
    /// the chain's coupling limits).
    pub limiting_joint: Option<StepId>,
    /// The muscle (or mirror pair of muscles, raised together) whose
    /// capacity limits most; empty if none does.
    pub limiting_muscles: Vec<MuscleId>,
}

impl DirectionStrength {
    /// The chain's strength as a moment about O, N·m.
    pub fn chain_nm(&self) -> Option<f64> {
        self.chain.as_ref().ok().map(|h| h.about_o_nm)
    }
}

/// One pose's strength problem, built once and asked in many directions.
#[derive(Debug, Clone)]
pub struct StrengthSetup<'m> {
    model: &'m Model,
    pub sol: Solution,
    pub push: Push,
    /// Each muscle's capacity (N) in the pose.
    pub capacity_n: Vec<f64>,
    /// Rows for `x` (muscles, then ligaments) and the loads' right-hand
    /// side, three per joint; the push's column is per direction.
    a: Vec<Vec<f64>>,
    c: Vec<f64>,
    /// Each joint's point (mm), model step order.
    joint_mm: Vec<DVec3>,
    /// The pad's point in the pose (mm).
    pad_mm: Option<DVec3>,
}

impl<'m> StrengthSetup<'m> {
    /// Places the model in `pose` under `loads` and builds the balances.
    ///
    /// Returns: an error for an out-of-range pose, implausible loads, or a
    /// muscle without a cross-section (no capacity).
    pub fn new(
        model: &'m Model,
        pose: Pose,
        loads: Loads,
        options: &SolveOptions,
        push: Push,
    ) -> Result<StrengthSetup<'m>, InputError> {
        let sol = Solution::solve_with(model, pose, loads, options, &mut PathCache::default())?;
        StrengthSetup::from_solution(model, sol, push)
    }

    /// As [`StrengthSetup::new`] from a solution already computed (its
    /// pose, loads, paths and muscle stress; its forces are not used).
    pub fn from_solution(
        model: &'m Model,
        sol: Solution,
        push: Push,
    ) -> Result<StrengthSetup<'m>, InputError> {
        let neutral = neutral_lengths_mm(model, sol.options.paths);
        let capacity_n = capacities(model, &sol, neutral, sol.options.stress)
            .iter()
            .enumerate()
            .map(|(mi, c)| {
                c.map(|c| c.capacity_n)
                    .ok_or_else(|| InputError::Criterion {
                        criterion: "strength",
                        muscle: model.muscles[mi].name.clone(),
                    })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let joint_mm: Vec<DVec3> = model
            .steps
            .iter()
            .map(|s| sol.kin.points_mm[s.reaction.point])
            .collect();
        let pad_mm = match push {
            Push::Pad { head_mm } => {
                let head = model.points[model.head_load_point].body;
                Some(sol.kin.world_from_body[head].transform_point3(head_mm))
            }
            Push::Moment => None,
        };
        let (a, c) = balance_rows(model, &sol, &joint_mm);
        Ok(StrengthSetup {
            model,
            sol,
            push,
            capacity_n,
            a,
            c,
            joint_mm,
            pad_mm,
        })
    }

    pub fn model(&self) -> &'m Model {
        self.model
    }

    /// The point (mm) the moments "about O" are taken about.
    fn o_mm(&self) -> DVec3 {
        self.joint_mm.last().copied().unwrap_or(DVec3::ZERO)
    }

    /// The pad force's unit direction for moment direction `u`: the one
    /// whose moment about O is along u, perpendicular to the lever from O.
    /// `None` for a pure moment, or where the moment of any force at the pad
    /// is more than [`PAD_OFF_AXIS_DEG`] off u (a force's moment about O is
    /// perpendicular to its lever, so a pad above O cannot twist the head
    /// about a vertical axis).
    pub fn pad_force_dir(&self, u: DVec3) -> Option<DVec3> {
        let lever = self.pad_mm? - self.o_mm();
        let d = u.cross(lever);
        let off_axis = lever.normalize_or_zero().dot(u).abs();
        let limit = PAD_OFF_AXIS_DEG.to_radians().sin();
        d.try_normalize().filter(|_| off_axis <= limit)
    }

    /// The push's column (the dynamometer's reaction on the head at unit
    /// push, moment about each joint); `None` if the pad cannot push along u.
    fn push_column(&self, u: DVec3) -> Option<Vec<f64>> {
        let per_joint: Vec<DVec3> = match self.push {
            Push::Moment => self.joint_mm.iter().map(|_| -u * NMM_PER_NM).collect(),
            Push::Pad { .. } => {
                let d = self.pad_force_dir(u)?;
                let p = self.pad_mm?;
                self.joint_mm.iter().map(|j| (p - *j).cross(-d)).collect()
            }
        };
        Some(
            per_joint
                .iter()
                .flat_map(|m| m.to_array().map(clean))
                .collect(),
        )
    }

    /// The programme for direction `u` with muscle capacities `capacity_n`.
    pub fn lp(&self, u: DVec3, capacity_n: &[f64]) -> Option<Lp> {
        let b = self.push_column(u)?;
        let n_lig = self.model.ligaments.len();
        let mut lower = vec![0.0; capacity_n.len()];
        lower.extend(std::iter::repeat_n(f64::NEG_INFINITY, n_lig));
        let mut upper = capacity_n.to_vec();
        upper.extend(std::iter::repeat_n(f64::INFINITY, n_lig));
        Some(Lp {
            a: self.a.clone(),
            b,
            c: self.c.clone(),
            lower,
            upper,
        })
    }

    /// The programme of holding the pose's own loads with the capacities
    /// scaled by 1/t: the muscle forces are t·f with 0 ≤ f ≤ capacity, so
    /// that A f − c t = 0; its largest t is 1/k, k the smallest multiple
    /// of their capacities the muscles need ([`crate::core::validity`]).
    pub fn holding_lp(&self) -> Lp {
        let n_lig = self.model.ligaments.len();
        let mut lower = vec![0.0; self.capacity_n.len()];
        lower.extend(std::iter::repeat_n(f64::NEG_INFINITY, n_lig));
        let mut upper = self.capacity_n.clone();
        upper.extend(std::iter::repeat_n(f64::INFINITY, n_lig));
        Lp {
            a: self.a.clone(),
            b: self.c.iter().map(|c| -c).collect(),
            c: vec![0.0; self.c.len()],
            lower,
            upper,
        }
    }

    /// The strength along `u` (normalised here).
    pub fn along(&self, u: DVec3) -> DirectionStrength {
        let u = u.normalize_or_zero();
        let Some(lp) = self.lp(u, &self.capacity_n) else {
            return self.no_push(u, None);
        };
        let chain = lp.solve().map(|s| self.hold(u, &s));
        let ceilings: Vec<Result<f64, LpError>> = (0..self.joint_mm.len())
            .map(|k| lp.rows(3 * k..3 * k + 3).solve().map(|s| s.t))
            .collect();
        let (limiting_joint, limiting_muscles) = match &chain {
            Ok(h) => (
                limiting_joint(&ceilings, h.push),
                self.limiting_muscles(&lp, h),
            ),
            Err(_) => (None, Vec::new()),
        };
        DirectionStrength {
            direction: u,
            principal: None,
            chain,
            ceilings,
            limiting_joint,
            limiting_muscles,
        }
    }

    /// The chain's strength along `u` alone (no ceilings, no probes): what
    /// an envelope of many directions needs.
    pub fn chain_only(&self, u: DVec3) -> Result<f64, LpError> {
        let u = u.normalize_or_zero();
        let lp = self.lp(u, &self.capacity_n).ok_or(LpError::NoPush)?;
        let s = lp.solve()?;
        Ok(self.hold(u, &s).about_o_nm)
    }

    /// The strength in a principal direction.
    pub fn principal(&self, p: Principal) -> DirectionStrength {
        DirectionStrength {
            principal: Some(p),
            ..self.along(p.moment_dir())
        }
    }

    /// A direction the pad cannot push along.
    fn no_push(&self, u: DVec3, principal: Option<Principal>) -> DirectionStrength {
        DirectionStrength {
            direction: u,
            principal,
            chain: Err(LpError::NoPush),
            ceilings: vec![Err(LpError::NoPush); self.joint_mm.len()],
            limiting_joint: None,
            limiting_muscles: Vec::new(),
        }
    }

    /// The optimum as forces and moments.
    fn hold(&self, u: DVec3, s: &LpSolution) -> Hold {
        let n_m = self.model.muscles.len();
        let (about_o_nm, about_b_nm) = match (self.push, self.pad_force_dir(u), self.pad_mm) {
            (Push::Pad { .. }, Some(d), Some(p)) => {
                let b = self.joint_mm.first().copied().unwrap_or(DVec3::ZERO);
                let m = |j: DVec3| (p - j).cross(d * s.t).dot(u) / NMM_PER_NM;
                (m(self.o_mm()), m(b))
            }
            _ => (s.t, s.t),
        };
        Hold {
            push: s.t,
            about_o_nm,
            about_b_nm,
            muscle_n: s.x[..n_m].to_vec(),
            ligament_n: s.x[n_m..].to_vec(),
        }
    }

    /// Of the muscles at capacity, the one — or the mirror pair, raised
    /// together — whose 1 % more capacity raises the strength most (empty
    /// if none raises it: a symmetric push often needs both sides).
    fn limiting_muscles(&self, lp: &Lp, hold: &Hold) -> Vec<MuscleId> {
        let model = self.model;
        let full: Vec<usize> = (0..hold.muscle_n.len())
            .filter(|&mi| {
                let cap = self.capacity_n[mi];
                cap > 0.0 && hold.muscle_n[mi] >= cap * (1.0 - AT_CAPACITY_REL)
            })
            .collect();
        let mut groups: Vec<Vec<usize>> = full.iter().map(|&mi| vec![mi]).collect();
        for &mi in &full {
            let mirror = model.mirror_muscle(MuscleId(mi)).map(|m| m.index());
            if let Some(mj) = mirror.filter(|mj| *mj > mi && full.contains(mj)) {
                groups.push(vec![mi, mj]);
            }
        }
        let mut best: Option<(f64, &Vec<usize>)> = None;
        for g in &groups {
            let mut probe = lp.clone();
            for &mi in g {
                probe.upper[mi] = self.capacity_n[mi] * (1.0 + PROBE_REL);
            }
            let gain = probe.solve().map_or(0.0, |s| s.t - hold.push);
            // A pair must gain clearly more than its better half alone.
            let needed = best.map_or(hold.push.abs() * 1e-9, |(b, _)| b * (1.0 + 1e-6));
            if gain > needed {
                best = Some((gain, g));
            }
        }
        best.map_or_else(Vec::new, |(_, g)| {
            g.iter().map(|&mi| MuscleId(mi)).collect()
        })
    }
}

/// The principal directions and a set of others, in one pose.
#[derive(Debug, Clone)]
pub struct Study<'s, 'm> {
    pub setup: &'s StrengthSetup<'m>,
    /// In the order of [`Principal::ALL`].
    pub principal: Vec<DirectionStrength>,
    pub others: Vec<DirectionStrength>,
}

impl<'s, 'm> Study<'s, 'm> {
    /// The six principal directions and `others`.
    pub fn run(setup: &'s StrengthSetup<'m>, others: &[DVec3]) -> Study<'s, 'm> {
        Study {
            setup,
            principal: Principal::ALL.iter().map(|p| setup.principal(*p)).collect(),
            others: others.iter().map(|u| setup.along(*u)).collect(),
        }
    }
}

/// The joint whose ceiling equals the chain's strength (to 1e-6), the
/// lowest first.
fn limiting_joint(ceilings: &[Result<f64, LpError>], push: f64) -> Option<StepId> {
    let (k, c) = ceilings
        .iter()
        .enumerate()
        .filter_map(|(k, c)| c.as_ref().ok().map(|c| (k, *c)))
        .min_by(|a, b| a.1.total_cmp(&b.1))?;
    (c <= push + 1e-6 * push.abs().max(1.0)).then_some(StepId(k))
}

/// Rounding noise of a moment (N·mm, or mm per N of a unit column) is
/// zero: a midline muscle's lateral moment comes out as 1e-14, and such a
/// coefficient beside the others' 10–100 would spoil the simplex's scaling.
fn clean(v: f64) -> f64 {
    if v.abs() < ROUNDING_NMM {
        0.0
    } else {
        v
    }
}

/// The moment balance rows of every joint: for joint k, the bodies of
/// steps 0..=k about its point. Columns: each muscle, then each ligament,
/// at unit magnitude; right-hand side: minus the loads' moment (N·mm).
fn balance_rows(model: &Model, sol: &Solution, joint_mm: &[DVec3]) -> (Vec<Vec<f64>>, Vec<f64>) {
    let mut a = Vec::new();
    let mut c = Vec::new();
    let mut bodies: Vec<BodyId> = Vec::new();
    for (k, step) in model.steps.iter().enumerate() {
        bodies.extend(&step.bodies);
        let j = joint_mm[k];
        let mut cols: Vec<DVec3> = sol
            .paths
            .iter()
            .map(|p| {
                p.pulls
                    .iter()
                    .filter(|q| bodies.contains(&q.body))
                    .map(|q| (q.point_mm - j).cross(q.dir))
                    .sum()
            })
            .collect();
        for (ci, l) in model.ligaments.iter().enumerate() {
            let sign = f64::from(u8::from(bodies.contains(&l.body)))
                - f64::from(u8::from(bodies.contains(&l.other)));
            let p = sol.kin.points_mm[l.point];
            cols.push((p - j).cross(sol.ligament_direction(model, ci)) * sign);
        }
        let load: DVec3 = (0..=k)
            .flat_map(|si| sol.forces_on_step(model, si))
            .filter(|f| f.kind == ForceKind::Load)
            .map(|f| (f.point_mm - j).cross(f.vector_n))
            .sum();
        for axis in 0..3 {
            a.push(cols.iter().map(|m| clean(m[axis])).collect());
            c.push(clean(-load[axis]));
        }
    }
    (a, c)
}
