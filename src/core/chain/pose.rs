//! The head angles β, α, γ of the lumped model (flexion +, lateral flexion
//! to the left +, axial rotation to the left +; degrees) on a chain
//! model's own coordinates (docs/model.md §HYOID posture).
//!
//! Rule: each angle is spread over the coordinates that turn the skull
//! about its axis (HYOID: `pitch1` and `pitch2` for β, `roll1`, `roll2`
//! for α, `yaw1`, `yaw2` for γ) in proportion to their ranges in that
//! direction — the same fraction of each range, as the 1991 paper's
//! coupling laws spread a head angle over its joints by their ranges
//! (White and Panjabi). The skull's angle is the sum of each
//! coordinate's neutral rate times its value: exact for a pose in one
//! plane (the axes stay parallel), a first-order split for a combined one.
//!
//! Layer: kinematics (tests/layers.rs reads this line).

use glam::DVec3;

use super::kinematics::ChainKinematics;
use super::model::ChainModel;
use crate::core::error::InputError;
use crate::core::ids::Angle;

/// The skull's axis of each head angle (model frame).
fn axis(a: Angle) -> DVec3 {
    match a {
        Angle::Beta => DVec3::Y,
        Angle::Alpha => -DVec3::X,
        Angle::Gamma => DVec3::Z,
    }
}

/// How the head angles map on the coordinates, computed once per model.
#[derive(Debug, Clone)]
pub struct HeadAngles {
    /// Per angle: (coordinate, its skull rate about the angle's axis).
    parts: [Vec<(usize, f64)>; 3],
    /// Per angle: the range (min, max) in degrees the coordinates allow.
    pub ranges_deg: [(f64, f64); 3],
    ends: Vec<(f64, f64)>,
}

impl HeadAngles {
    /// The split of `model`; `None` without a body named `skull`.
    pub fn new(model: &ChainModel) -> Option<HeadAngles> {
        let skull = model.head()?;
        let kin = ChainKinematics::unchecked(model, &vec![0.0; model.coordinates.len()]);
        let mut parts: [Vec<(usize, f64)>; 3] = Default::default();
        let mut ranges_deg = [(0.0, 0.0); 3];
        for (ai, a) in Angle::ALL.iter().enumerate() {
            for (k, c) in model.coordinates.iter().enumerate() {
                let rate = kin.twists[skull][k].angular.dot(axis(*a));
                // A coordinate belongs to the angle its skull rate serves most.
                let best = Angle::ALL
                    .iter()
                    .map(|b| kin.twists[skull][k].angular.dot(axis(*b)).abs())
                    .fold(0.0, f64::max);
                if rate.abs() > 1e-9 && rate.abs() >= best {
                    parts[ai].push((k, rate));
                    let (lo, hi) = (rate * c.min_rad, rate * c.max_rad);
                    ranges_deg[ai].0 += lo.min(hi).to_degrees();
                    ranges_deg[ai].1 += lo.max(hi).to_degrees();
                }
            }
        }
        let ends = model
            .coordinates
            .iter()
            .map(|c| (c.min_rad, c.max_rad))
            .collect();
        Some(HeadAngles {
            parts,
            ranges_deg,
            ends,
        })
    }

    /// The coordinates (radians) for β, α, γ in degrees.
    ///
    /// Returns: an error naming the angle and its range when one lies
    /// outside what the coordinates allow.
    pub fn coordinates(
        &self,
        beta_deg: f64,
        alpha_deg: f64,
        gamma_deg: f64,
    ) -> Result<Vec<f64>, InputError> {
        let mut q = vec![0.0; self.ends.len()];
        for (ai, (a, v)) in Angle::ALL
            .iter()
            .zip([beta_deg, alpha_deg, gamma_deg])
            .enumerate()
        {
            if !v.is_finite() {
                return Err(InputError::NotFinite { what: a.name() });
            }
            let (lo, hi) = self.ranges_deg[ai];
            if v < lo - 1e-9 || v > hi + 1e-9 {
                return Err(InputError::Coordinates {
                    message: format!(
                        "{} = {v}° is outside this model's range for it: choose a value from {lo:.1}° to {hi:.1}°",
                        a.symbol()
                    ),
                });
            }
            let total = if v >= 0.0 { hi } else { lo };
            let fraction = if total == 0.0 { 0.0 } else { v / total };
            for &(k, rate) in &self.parts[ai] {
                let (min, max) = self.ends[k];
                let end = if (rate > 0.0) == (v >= 0.0) { max } else { min };
                q[k] = fraction * end;
            }
        }
        Ok(q)
    }
}
