//! Sweeps: one head angle stepped over an interval, the others held.

use super::error::InputError;
use super::ids::Angle;
use super::kinematics::{Pose, RANGE_TOL_DEG};
use super::model::Model;
use super::options::SolveOptions;
use super::statics::{Loads, Solution};
use super::wrap::path::PathCache;
use crate::core::ids::MuscleId;

/// The most poses one sweep may have.
pub const MAX_SWEEP_POSES: usize = 1_000_000;

/// An angle stepped from `from_deg` to `to_deg` (inclusive) by `step_deg`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepSpec {
    pub angle: Angle,
    pub from_deg: f64,
    pub to_deg: f64,
    pub step_deg: f64,
}

impl SweepSpec {
    /// The angle values (degrees). The last value is `to_deg` when the
    /// interval is a whole number of steps (to rounding), else the last step
    /// before it.
    pub fn values_deg(&self) -> Result<Vec<f64>, InputError> {
        for (what, v) in [
            ("sweep start", self.from_deg),
            ("sweep end", self.to_deg),
            ("sweep step", self.step_deg),
        ] {
            if !v.is_finite() {
                return Err(InputError::NotFinite { what });
            }
        }
        if self.step_deg <= 0.0 {
            return Err(InputError::LoadOutOfRange {
                what: "sweep step",
                message: format!("{}° must be greater than 0", self.step_deg),
            });
        }
        if self.from_deg > self.to_deg {
            return Err(InputError::LoadOutOfRange {
                what: "sweep",
                message: format!(
                    "start {}° is after end {}°: give --from ≤ --to",
                    self.from_deg, self.to_deg
                ),
            });
        }
        let steps = ((self.to_deg - self.from_deg) / self.step_deg + 1e-9).floor();
        if steps + 1.0 > MAX_SWEEP_POSES as f64 {
            return Err(InputError::LoadOutOfRange {
                what: "sweep",
                message: format!(
                    "{} poses is more than {MAX_SWEEP_POSES}: use a larger --step",
                    steps + 1.0
                ),
            });
        }
        let n = steps as usize + 1;
        Ok((0..n)
            .map(|i| {
                let v = self.from_deg + i as f64 * self.step_deg;
                if (v - self.to_deg).abs() < RANGE_TOL_DEG * 1e3 {
                    self.to_deg
                } else {
                    v
                }
            })
            .collect())
    }
}

/// Solves every pose of a sweep. `base` gives the angles held fixed.
///
/// Returns: one solution per pose, or the first input error (an angle out of
/// range, a bad step).
pub fn run(
    model: &Model,
    options: &SolveOptions,
    base: Pose,
    loads: Loads,
    spec: SweepSpec,
) -> Result<Vec<Solution>, InputError> {
    let values = spec.values_deg()?;
    // Check both ends first so that a bad sweep fails before any work.
    if let (Some(a), Some(b)) = (values.first(), values.last()) {
        base.with(spec.angle, a.to_radians()).check(model)?;
        base.with(spec.angle, b.to_radians()).check(model)?;
    }
    // Warm-start iterative wrapped paths from the neighbouring pose.
    let mut cache = PathCache::default();
    values
        .iter()
        .map(|v| {
            Solution::solve_with(
                model,
                base.with(spec.angle, v.to_radians()),
                loads,
                options,
                &mut cache,
            )
        })
        .collect()
}

/// One curve of a sweep: a force against the swept angle.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// FN, FK, FR; FT; or a muscle's name.
    pub name: String,
    pub kind: super::statics::ForceKind,
    /// One per pose: the magnitude (signed for a contact), `None` where its
    /// step was not solved (no tension-only equilibrium): drawn as a gap.
    pub values: Vec<Option<f64>>,
}

/// How a joint reaction is read (docs/model.md §Joint frames).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum JointReading {
    /// |reaction|, as the paper's figures.
    #[default]
    Magnitude,
    /// Along the joint's axis (+ squeezes the joint).
    Compression,
    /// |shear| in the joint's plane.
    Shear,
}

impl JointReading {
    pub const ALL: [JointReading; 3] = [
        JointReading::Magnitude,
        JointReading::Compression,
        JointReading::Shear,
    ];

    pub fn label(self) -> &'static str {
        match self {
            JointReading::Magnitude => "magnitude",
            JointReading::Compression => "compression",
            JointReading::Shear => "shear",
        }
    }

    /// Step `si`'s reaction in `sol` read this way; `None` if not solved
    /// (or, for compression and shear, if the joint has no frame).
    pub fn of(self, model: &Model, sol: &Solution, si: usize) -> Option<f64> {
        match self {
            JointReading::Magnitude => sol.steps[si].map(|r| r.reaction_n.length()),
            JointReading::Compression => sol.joint_load(model, si).map(|j| j.compression_n),
            JointReading::Shear => sol.joint_load(model, si).map(|j| j.shear_n()),
        }
    }
}

/// Every force of a sweep as a curve: the joint reactions, the contacts,
/// then the muscles, in model order.
pub fn series(model: &Model, sols: &[Solution]) -> Vec<Series> {
    series_as(model, sols, JointReading::Magnitude)
}

/// As [`series`], the joint reactions read as `reading`.
pub fn series_as(model: &Model, sols: &[Solution], reading: JointReading) -> Vec<Series> {
    use super::model::Unknown;
    use super::statics::ForceKind;
    let mut out = Vec::new();
    for (si, s) in model.steps.iter().enumerate() {
        out.push(Series {
            name: s.reaction.name.clone(),
            kind: ForceKind::Reaction,
            values: sols.iter().map(|x| reading.of(model, x, si)).collect(),
        });
    }
    for (ci, c) in model.ligaments.iter().enumerate() {
        out.push(Series {
            name: c.name.clone(),
            kind: ForceKind::Contact,
            values: sols
                .iter()
                .map(|x| {
                    x.solved(model, Unknown::Ligament(ci))
                        .then(|| x.ligament_n[ci])
                })
                .collect(),
        });
    }
    for (mi, m) in model.muscles.iter().enumerate() {
        out.push(Series {
            name: m.name.clone(),
            kind: ForceKind::Muscle,
            values: sols
                .iter()
                .map(|x| {
                    x.solved(model, Unknown::Muscle(MuscleId(mi)))
                        .then(|| x.muscle_n[mi])
                })
                .collect(),
        });
    }
    out
}

/// The runs of consecutive defined, finite values as (x, y) points: each
/// run is drawn as one line, so a pose without an equilibrium is a gap,
/// never a spike to zero.
pub fn runs(x: &[f64], values: &[Option<f64>]) -> Vec<Vec<[f64; 2]>> {
    let mut out: Vec<Vec<[f64; 2]>> = Vec::new();
    let mut current: Vec<[f64; 2]> = Vec::new();
    for (xi, v) in x.iter().zip(values) {
        match v {
            Some(y) if y.is_finite() => current.push([*xi, *y]),
            _ => {
                if !current.is_empty() {
                    out.push(std::mem::take(&mut current));
                }
            }
        }
    }
    if !current.is_empty() {
        out.push(current);
    }
    out
}

/// The intervals of x (from, to) where the sweep has no equilibrium, each
/// widened by half a step on both sides so that it meets its neighbours.
pub fn infeasible_spans(x: &[f64], sols: &[Solution]) -> Vec<(f64, f64)> {
    let flags: Vec<bool> = sols.iter().map(|s| !s.is_ok()).collect();
    spans_where(x, &flags)
}

/// The intervals of x (from, to) where `flags` is true, each widened by
/// half a step on both sides so that it meets its neighbours.
pub fn spans_where(x: &[f64], flags: &[bool]) -> Vec<(f64, f64)> {
    let half = if x.len() > 1 {
        0.5 * (x[1] - x[0]).abs()
    } else {
        0.0
    };
    let mut out: Vec<(f64, f64)> = Vec::new();
    for (xi, on) in x.iter().zip(flags) {
        if !on {
            continue;
        }
        match out.last_mut() {
            Some(last) if (xi - half - last.1).abs() < 1e-9 => last.1 = xi + half,
            _ => out.push((xi - half, xi + half)),
        }
    }
    out
}
