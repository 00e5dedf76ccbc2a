//! Sweeps: one head angle stepped over an interval, the others held.

use super::error::{Angle, InputError};
use super::kinematics::{Pose, RANGE_TOL_DEG};
use super::model::Model;
use super::statics::{Loads, Solution};
use super::wrap::path::PathCache;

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
            Solution::solve_cached(
                model,
                base.with(spec.angle, v.to_radians()),
                loads,
                &mut cache,
            )
        })
        .collect()
}
