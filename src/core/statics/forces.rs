//! The forces on a free body: loads, muscle pulls, the ligament, the
//! reactions of the step before, and each unknown at unit magnitude.

use glam::DVec3;

use super::{AppliedForce, ForceKind, Solution, STANDARD_GRAVITY_M_S2};
use crate::core::kinematics::Kinematics;
use crate::core::model::{Ligament, Model, Unknown};

impl Solution {
    /// The force and the moment about `about` of unknown `u` at unit
    /// magnitude on step `si`'s bodies (a wrapped muscle may act on them at
    /// several points).
    pub(super) fn unit_load(
        &self,
        model: &Model,
        si: usize,
        u: Unknown,
        ligament_dir: &[DVec3],
        about: DVec3,
    ) -> (DVec3, DVec3) {
        let bodies = &model.steps[si].bodies;
        match u {
            Unknown::Muscle(i) => self.paths[i]
                .pulls
                .iter()
                .filter(|p| bodies.contains(&p.body))
                .fold((DVec3::ZERO, DVec3::ZERO), |(f, m), p| {
                    (f + p.dir, m + (p.point_mm - about).cross(p.dir))
                }),
            Unknown::Ligament(i) => {
                let d = ligament_dir[i];
                let p = self.kin.points_mm[model.ligaments[i].point];
                (d, (p - about).cross(d))
            }
        }
    }

    /// Calls `f` with every force acting on step `si`'s free body: loads,
    /// every muscle and ligament force with a point on it (zero if not chosen), the
    /// reversed reaction of the step before, and (if `with_reaction`) its own
    /// reaction.
    pub(super) fn for_each_force<'m>(
        &self,
        model: &'m Model,
        si: usize,
        with_reaction: bool,
        ligament_dir: &[DVec3],
        mut f: impl FnMut(AppliedForce<'m>),
    ) {
        let bodies = &model.steps[si].bodies;
        self.for_each_load(model, si, &mut f);
        for (i, m) in model.muscles.iter().enumerate() {
            for pull in self.paths[i]
                .pulls
                .iter()
                .filter(|p| bodies.contains(&p.body))
            {
                f(AppliedForce {
                    name: &m.name,
                    kind: ForceKind::Muscle,
                    vector_n: pull.dir * self.muscle_n[i],
                    point_mm: pull.point_mm,
                    value_n: self.muscle_n[i],
                });
            }
        }
        for (i, c) in model.ligaments.iter().enumerate() {
            let sign = if bodies.contains(&c.body) {
                1.0
            } else if bodies.contains(&c.other) {
                -1.0
            } else {
                continue;
            };
            f(AppliedForce {
                name: &c.name,
                kind: ForceKind::Contact,
                vector_n: ligament_dir[i] * self.ligament_n[i] * sign,
                point_mm: self.kin.points_mm[c.point],
                value_n: self.ligament_n[i],
            });
        }
        if si > 0 {
            if let Some(prev) = &self.steps[si - 1] {
                let r = &model.steps[si - 1].reaction;
                f(AppliedForce {
                    name: &r.name,
                    kind: ForceKind::Reaction,
                    vector_n: -prev.reaction_n,
                    point_mm: self.kin.points_mm[r.point],
                    value_n: prev.reaction_n.length(),
                });
            }
        }
        if with_reaction {
            if let Some(own) = &self.steps[si] {
                let r = &model.steps[si].reaction;
                f(AppliedForce {
                    name: &r.name,
                    kind: ForceKind::Reaction,
                    vector_n: own.reaction_n,
                    point_mm: self.kin.points_mm[r.point],
                    value_n: own.reaction_n.length(),
                });
            }
        }
    }

    /// Calls `f` with each load on step `si`'s free body: the head's
    /// weight W and the helmet's on the head's step, and (if on) the
    /// weights of the segments of its bodies, all under the acceleration.
    fn for_each_load<'m>(&self, model: &'m Model, si: usize, f: &mut impl FnMut(AppliedForce<'m>)) {
        let bodies = &model.steps[si].bodies;
        let head_body = model.points[model.head_load_point].body;
        if bodies.contains(&head_body) {
            let a = self.loads.acceleration_g;
            let w = -a * self.loads.head_weight_n;
            f(AppliedForce {
                name: "W",
                kind: ForceKind::Load,
                vector_n: w,
                point_mm: self.kin.points_mm[model.head_load_point],
                value_n: w.length(),
            });
            if let Some(h) = self.loads.helmet {
                let v = -a * h.mass_kg * STANDARD_GRAVITY_M_S2;
                f(AppliedForce {
                    name: "helmet",
                    kind: ForceKind::Load,
                    vector_n: v,
                    point_mm: self.kin.world_from_body[head_body].transform_point3(h.com_head_mm),
                    value_n: v.length(),
                });
            }
        }
        if self.loads.segment_weights {
            let a = self.loads.acceleration_g;
            for seg in model.segments.iter().filter(|s| bodies.contains(&s.body)) {
                let v = -a * seg.mass_kg * STANDARD_GRAVITY_M_S2;
                f(AppliedForce {
                    name: &seg.name,
                    kind: ForceKind::Load,
                    vector_n: v,
                    point_mm: self.kin.world_from_body[seg.body].transform_point3(seg.com_mm),
                    value_n: v.length(),
                });
            }
        }
    }
}

/// A ligament force's unit direction on its own body in the current pose.
pub(super) fn ligament_direction(kin: &Kinematics, c: &Ligament) -> DVec3 {
    let along = kin.points_mm[c.along[1]] - kin.points_mm[c.along[0]];
    let axis = kin.world_from_body[c.axis_body].transform_vector3(c.axis);
    along.cross(axis).try_normalize().unwrap_or(DVec3::ZERO)
}
