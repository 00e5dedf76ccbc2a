//! A head restraint in motion: a pad fixed to the seat (so to T1, in whose
//! frame the simulation runs), a cylinder across the head (its axis along
//! the model's y) whose front is a backset behind the back of the head and
//! whose top is a height above or below the head's centre of mass, both at
//! neutral; and the back of the head as a sphere about the skull's centre
//! of mass. Where they overlap by δ the pad pushes the head along the line
//! between them with k δ + c δ̇, never pulling (docs/model.md §HYOID
//! dynamics, "Head restraint"). A pad whose top is below the head's centre
//! lets the head roll back over it.
//!
//! Layer: analyses (tests/layers.rs reads this line).

use glam::DVec3;

use super::kinematics::ChainKinematics;
use super::model::ChainModel;

/// The back of the head: a sphere of this radius about the skull's centre
/// of mass (mm; HYOID's skull mesh reaches about 100 mm behind it).
pub const HEAD_RADIUS_MM: f64 = 100.0;
/// The pad's radius (mm).
pub const PAD_RADIUS_MM: f64 = 50.0;
/// The pad's stiffness (N/mm) and damping (N·s/mm): our choice, not from
/// a source (docs/model.md).
pub const PAD_STIFFNESS_N_PER_MM: f64 = 30.0;
pub const PAD_DAMPING_N_S_PER_MM: f64 = 0.2;
/// The backsets and heights a restraint may have (mm).
pub const BACKSET_RANGE_MM: (f64, f64) = (0.0, 200.0);
pub const HEIGHT_RANGE_MM: (f64, f64) = (-200.0, 150.0);

/// A head restraint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeadRestraint {
    /// The gap from the back of the head to the pad's front at neutral (mm).
    pub backset_mm: f64,
    /// The pad's top above the head's centre of mass at neutral (mm; below
    /// is negative).
    pub height_mm: f64,
    pub stiffness_n_per_mm: f64,
    pub damping_n_s_per_mm: f64,
}

/// The pad's push on the head at one state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// Where it acts: the head's surface point nearest the pad (mm).
    pub point_mm: DVec3,
    /// The force on the head (N).
    pub force_n: DVec3,
}

impl HeadRestraint {
    /// A restraint at `backset_mm` and `height_mm` with our pad.
    pub fn new(backset_mm: f64, height_mm: f64) -> HeadRestraint {
        HeadRestraint {
            backset_mm,
            height_mm,
            stiffness_n_per_mm: PAD_STIFFNESS_N_PER_MM,
            damping_n_s_per_mm: PAD_DAMPING_N_S_PER_MM,
        }
    }

    /// Checks the values.
    ///
    /// Returns: what is wrong, in words for the user.
    pub fn check(&self) -> Result<(), String> {
        let (b0, b1) = BACKSET_RANGE_MM;
        let (h0, h1) = HEIGHT_RANGE_MM;
        if !(self.backset_mm.is_finite() && (b0..=b1).contains(&self.backset_mm)) {
            return Err(format!(
                "a backset of {} mm: give one from {b0} to {b1} mm",
                self.backset_mm
            ));
        }
        if !(self.height_mm.is_finite() && (h0..=h1).contains(&self.height_mm)) {
            return Err(format!(
                "a restraint height of {} mm: give one from {h0} to {h1} mm (the pad's top above the head's centre of mass; below is negative)",
                self.height_mm
            ));
        }
        let ok = |v: f64| v.is_finite() && v >= 0.0;
        if !(ok(self.stiffness_n_per_mm) && ok(self.damping_n_s_per_mm)) {
            return Err("a pad's stiffness and damping must be 0 or more".into());
        }
        Ok(())
    }

    /// The head sphere's centre at neutral (mm): the skull's centre of mass.
    fn head_centre_mm(model: &ChainModel) -> Option<(usize, DVec3)> {
        let skull = model.head()?;
        Some((skull, model.bodies[skull].com_mm))
    }

    /// The pad's axis (a point on it, y = 0; mm), fixed to T1.
    pub fn pad_axis_mm(&self, model: &ChainModel) -> Option<DVec3> {
        let (_, c) = HeadRestraint::head_centre_mm(model)?;
        Some(DVec3::new(
            c.x - HEAD_RADIUS_MM - self.backset_mm - PAD_RADIUS_MM,
            0.0,
            c.z + self.height_mm - PAD_RADIUS_MM,
        ))
    }

    /// The pad's push at `kin`, `qdot_rad_s`; `None` without contact (or
    /// without a skull).
    pub fn contact(
        &self,
        model: &ChainModel,
        kin: &ChainKinematics,
        qdot_rad_s: &[f64],
    ) -> Option<Contact> {
        let (skull, c0) = HeadRestraint::head_centre_mm(model)?;
        let axis = self.pad_axis_mm(model)?;
        let c = kin.point_mm(skull, c0);
        let mut d = c - axis;
        d.y = 0.0;
        let dist = d.length();
        let overlap_mm = HEAD_RADIUS_MM + PAD_RADIUS_MM - dist;
        if overlap_mm <= 0.0 || dist < 1e-9 {
            return None;
        }
        let n = d / dist;
        let point = c - HEAD_RADIUS_MM * n;
        let velocity_mm_s: DVec3 = kin.twists[skull]
            .iter()
            .zip(qdot_rad_s)
            .map(|(t, w)| t.velocity_of(point) * *w)
            .sum();
        // The overlap grows as the point moves against n.
        let rate_mm_s = -velocity_mm_s.dot(n);
        let push =
            (self.stiffness_n_per_mm * overlap_mm + self.damping_n_s_per_mm * rate_mm_s).max(0.0);
        (push > 0.0).then_some(Contact {
            point_mm: point,
            force_n: push * n,
        })
    }

    /// The pad's generalised force about each coordinate (N·m).
    pub fn generalised_nm(
        &self,
        model: &ChainModel,
        kin: &ChainKinematics,
        qdot_rad_s: &[f64],
    ) -> Vec<f64> {
        let k = model.coordinates.len();
        match (self.contact(model, kin, qdot_rad_s), model.head()) {
            (Some(c), Some(skull)) => kin.twists[skull]
                .iter()
                .map(|t| c.force_n.dot(t.velocity_of(c.point_mm)) / 1000.0)
                .collect(),
            _ => vec![0.0; k],
        }
    }
}
