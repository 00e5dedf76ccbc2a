//! Range limits of a chain model in motion, as OpenSim's
//! CoordinateLimitForce has them: on each independent coordinate, beyond
//! either end of its range, a spring whose stiffness rises from 0 to K over
//! a transition (Simbody's S-curve step, 10x³ − 15x⁴ + 6x⁵), and a damper
//! that the same step switches on. HYOID's file has none: these are an
//! option of the simulation (docs/model.md §HYOID dynamics, "Range
//! limits"), off for the comparison with OpenSim's own simulation.
//!
//! Layer: analyses (tests/layers.rs reads this line).

use super::model::ChainModel;

/// One limit force's values, for every coordinate, in OpenSim's units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RangeLimits {
    /// Beyond the range (N·m per degree).
    pub stiffness_nm_per_deg: f64,
    /// Over how far past the end the stiffness rises to its full value
    /// (degrees).
    pub transition_deg: f64,
    /// Beyond the range (N·m·s per degree).
    pub damping_nm_s_per_deg: f64,
}

/// Our choice (docs/model.md §HYOID dynamics, "Range limits"): a stop 20
/// times stiffer than HYOID's stiffest bushing (27.5 N·m/rad) one
/// transition past the end, over 2°, with damping of 0.1 N·m·s/°; not from
/// a source.
pub const DEFAULT_LIMITS: RangeLimits = RangeLimits {
    stiffness_nm_per_deg: 10.0,
    transition_deg: 2.0,
    damping_nm_s_per_deg: 0.1,
};

/// Simbody's S-curve step from 0 at `x ≤ 0` to 1 at `x ≥ 1`.
fn step(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    x * x * x * (10.0 - 15.0 * x + 6.0 * x * x)
}

impl RangeLimits {
    /// The generalised force on one coordinate at `q_rad`, `qdot_rad_s`
    /// with range `[lo_rad, hi_rad]` (N·m).
    pub fn force_nm(&self, (lo_rad, hi_rad): (f64, f64), q_rad: f64, qdot_rad_s: f64) -> f64 {
        let per_rad = 180.0 / std::f64::consts::PI;
        let k = self.stiffness_nm_per_deg * per_rad;
        let c = self.damping_nm_s_per_deg * per_rad;
        let tr = self.transition_deg.to_radians();
        let up = step((q_rad - hi_rad) / tr);
        let low = 1.0 - step((q_rad - (lo_rad - tr)) / tr);
        -k * up * (q_rad - hi_rad) + k * low * (lo_rad - q_rad) - c * (up + low) * qdot_rad_s
    }

    /// Every coordinate's generalised force (N·m).
    pub fn forces_nm(&self, model: &ChainModel, q_rad: &[f64], qdot_rad_s: &[f64]) -> Vec<f64> {
        model
            .coordinates
            .iter()
            .zip(q_rad.iter().zip(qdot_rad_s))
            .map(|(c, (q, v))| self.force_nm((c.min_rad, c.max_rad), *q, *v))
            .collect()
    }

    /// The spring's potential energy on one coordinate (J): the integral
    /// of its force from the end of the range.
    pub fn energy_j(&self, (lo_rad, hi_rad): (f64, f64), q_rad: f64) -> f64 {
        let k = self.stiffness_nm_per_deg * 180.0 / std::f64::consts::PI;
        let tr = self.transition_deg.to_radians();
        let delta = if q_rad > hi_rad {
            q_rad - hi_rad
        } else if q_rad < lo_rad {
            lo_rad - q_rad
        } else {
            return 0.0;
        };
        if delta >= tr {
            k * (-tr * tr / 7.0 + 0.5 * delta * delta)
        } else {
            let x = delta / tr;
            k * x * x * x * (2.0 - 2.5 * x + 6.0 / 7.0 * x * x) * delta * delta
        }
    }

    /// Checks the values.
    ///
    /// Returns: what is wrong, in words for the user.
    pub fn check(&self) -> Result<(), String> {
        let ok = |v: f64| v.is_finite() && v >= 0.0;
        if !(ok(self.stiffness_nm_per_deg)
            && ok(self.damping_nm_s_per_deg)
            && self.transition_deg.is_finite()
            && self.transition_deg > 0.0)
        {
            return Err(
                "range limits need a stiffness and damping of 0 or more and a transition above 0°"
                    .into(),
            );
        }
        Ok(())
    }
}
