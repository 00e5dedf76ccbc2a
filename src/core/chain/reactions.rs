//! The reaction at every joint of a chain model, as OpenSim's
//! JointReaction analysis reports it: the force and moment the joint
//! applies to its child body, at the joint's centre, in the model's
//! frame — from the balance of everything that acts on the child and the
//! bodies beyond it (muscle segments that leave that part of the chain,
//! gravity on it, bushings that cross into it).
//!
//! Layer: statics (tests/layers.rs reads this line).

use glam::{DMat3, DVec3};

use super::model::ChainModel;
use super::statics::{bushing_moments_nm, weights, ChainLoads, ChainSolution};
use crate::core::statics::JointLoad;

/// The load one joint carries.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointReaction {
    /// The body the joint moves (its child).
    pub child: usize,
    /// The joint's centre now (mm).
    pub centre_mm: DVec3,
    /// Force on the child (N) and moment about the centre (N·m), model frame.
    pub force_n: DVec3,
    pub moment_nm: DVec3,
}

/// The reaction at the joint of every body that has a parent, in the
/// order of the bodies.
pub fn joint_reactions(
    model: &ChainModel,
    s: &ChainSolution,
    loads: &ChainLoads,
) -> Vec<JointReaction> {
    let nb = model.bodies.len();
    // Force (N) and moment about the world origin (N·mm) on each body.
    let mut force = vec![DVec3::ZERO; nb];
    let mut moment = vec![DVec3::ZERO; nb];
    let kin = &s.kinematics;
    for (m, muscle) in model.muscles.iter().enumerate() {
        let tension = s.force_n[m];
        let pts = &s.paths.points_mm[m];
        for (i, seg) in pts.windows(2).enumerate() {
            let Some(u) = (seg[1] - seg[0]).try_normalize() else {
                continue;
            };
            let (b0, b1) = (muscle.path[i].body, muscle.path[i + 1].body);
            force[b0] += tension * u;
            moment[b0] += seg[0].cross(tension * u);
            force[b1] -= tension * u;
            moment[b1] -= seg[1].cross(tension * u);
        }
    }
    for (b, at_mm, w) in weights(model, kin, loads) {
        force[b] += w;
        moment[b] += at_mm.cross(w);
    }
    for (bushing, m_child) in model.bushings.iter().zip(bushing_moments_nm(model, kin)) {
        moment[bushing.child] += m_child * 1000.0;
        moment[bushing.parent] -= m_child * 1000.0;
    }
    // Sum each subtree, children before parents (bodies are listed parents first).
    for b in (0..nb).rev() {
        if let Some(p) = model.bodies[b].parent {
            let (f, m) = (force[b], moment[b]);
            force[p] += f;
            moment[p] += m;
        }
    }
    model
        .bodies
        .iter()
        .enumerate()
        .filter_map(|(b, body)| {
            let p = body.parent?;
            let centre = body
                .joint
                .first()
                .map(|r| kin.point_mm(p, r.through_mm))
                .unwrap_or_else(|| kin.point_mm(b, body.frame_origin_mm));
            let f = -force[b];
            let m_origin = -moment[b];
            Some(JointReaction {
                child: b,
                centre_mm: centre,
                force_n: f,
                moment_nm: (m_origin - centre.cross(f)) / 1000.0,
            })
        })
        .collect()
}

/// A joint's reaction as a load in the joint's own frame, with the same
/// meanings as the lumped model's ([`JointLoad`]; docs/model.md §Joint
/// frames): the load the child (the body above) puts on its parent (the
/// body below), `−force_n`; compression + when it squeezes the joint,
/// anterior shear + when the body above pushes the one below forward,
/// lateral shear + when it pushes it to the left.
///
/// The frame: the compression axis n is the body's `compression_axis`
/// (the normal of the disc between the two bodies at neutral, from the
/// model file) turned half way between parent and child, so that it
/// follows the disc's mid-plane; without one, the child's OpenSim y axis.
/// Anterior is the mean of the two bodies' OpenSim x axes made
/// perpendicular to n; left is n × anterior.
pub fn joint_load(model: &ChainModel, s: &ChainSolution, j: &JointReaction) -> JointLoad {
    let kin = &s.kinematics;
    let body = &model.bodies[j.child];
    let turn = |b: usize| kin.world_from_body[b].matrix3;
    let (r_child, r_parent) = (turn(j.child), body.parent.map_or(DMat3::IDENTITY, turn));
    let n = match body.compression_axis {
        Some(n0) => (r_child * n0 + r_parent * n0).normalize_or_zero(),
        None => r_child * body.frame_axes.y_axis,
    };
    let x0 = body.frame_axes.x_axis;
    let x = r_child * x0 + r_parent * x0;
    let ap = (x - n * x.dot(n)).normalize_or_zero();
    let left = n.cross(ap);
    JointLoad::of(-j.force_n, n, ap, left)
}
