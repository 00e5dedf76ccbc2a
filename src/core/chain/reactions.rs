//! The reaction at every joint of a chain model, as OpenSim's
//! JointReaction analysis reports it: the force and moment the joint
//! applies to its child body, at the joint's centre, in the model's
//! frame — from the balance of everything that acts on the child and the
//! bodies beyond it (muscle segments that leave that part of the chain,
//! gravity on it, bushings that cross into it).
//!
//! Layer: statics (tests/layers.rs reads this line).

use glam::{DMat3, DVec3};

use super::kinematics::ChainKinematics;
use super::model::ChainModel;
use super::paths::ChainPaths;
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

/// The reaction at every joint of a chain model at rest, in the order of
/// the bodies.
pub fn joint_reactions(
    model: &ChainModel,
    s: &ChainSolution,
    loads: &ChainLoads,
) -> Vec<JointReaction> {
    reactions_of(
        model,
        &s.kinematics,
        Some((&s.paths, &s.force_n)),
        loads,
        &[],
    )
}

/// What acts on one body besides its muscles, weights and bushings'
/// stiffness: in motion, its inertia's d'Alembert force and moment and the
/// bushings' damping (N, and N·mm about the model frame's origin).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ExtraLoad {
    pub force_n: DVec3,
    pub moment_nmm: DVec3,
}

/// The reaction at every joint of a chain model, from the muscles'
/// tensions along their paths (none: no muscles), the weights, the
/// bushings' stiffness and `extra` per body (empty: none), in the order
/// of the bodies.
pub fn reactions_of(
    model: &ChainModel,
    kin: &ChainKinematics,
    muscles: Option<(&ChainPaths, &[f64])>,
    loads: &ChainLoads,
    extra: &[ExtraLoad],
) -> Vec<JointReaction> {
    let nb = model.bodies.len();
    // Force (N) and moment about the world origin (N·mm) on each body.
    let mut force = vec![DVec3::ZERO; nb];
    let mut moment = vec![DVec3::ZERO; nb];
    if let Some((paths, tensions)) = muscles {
        for (m, muscle) in model.muscles.iter().enumerate() {
            let tension = tensions[m];
            for (i, seg) in paths.points_mm[m].windows(2).enumerate() {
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
    }
    for (b, at_mm, w) in weights(model, kin, loads) {
        force[b] += w;
        moment[b] += at_mm.cross(w);
    }
    for (bushing, m_child) in model.bushings.iter().zip(bushing_moments_nm(model, kin)) {
        moment[bushing.child] += m_child * 1000.0;
        moment[bushing.parent] -= m_child * 1000.0;
    }
    for (b, e) in extra.iter().enumerate().take(nb) {
        force[b] += e.force_n;
        moment[b] += e.moment_nmm;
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
        .filter(|(_, body)| body.parent.is_some())
        .map(|(b, _)| {
            let centre = joint_centre_mm(model, kin, b);
            let f = -force[b];
            JointReaction {
                child: b,
                centre_mm: centre,
                force_n: f,
                moment_nm: (-moment[b] - centre.cross(f)) / 1000.0,
            }
        })
        .collect()
}

/// The centre of body `b`'s joint with its parent now (mm): its first
/// rotation's point, or the body's frame origin.
pub fn joint_centre_mm(model: &ChainModel, kin: &ChainKinematics, b: usize) -> DVec3 {
    let body = &model.bodies[b];
    match (body.parent, body.joint.first()) {
        (Some(p), Some(r)) => kin.point_mm(p, r.through_mm),
        _ => kin.point_mm(b, body.frame_origin_mm),
    }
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
pub fn joint_load(model: &ChainModel, kin: &ChainKinematics, j: &JointReaction) -> JointLoad {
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
