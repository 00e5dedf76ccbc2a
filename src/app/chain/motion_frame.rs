//! The frame of one instant of a motion for the scene and the forces
//! panel, and the head restraint drawn in it.

use super::ChainSolved;
use crate::core::chain::kinematics::ChainKinematics;
use crate::core::chain::model::ChainModel;
use crate::core::chain::paths::chain_paths;
use crate::core::chain::reactions::{joint_centre_mm, JointReaction};
use crate::core::chain::run::MotionRun;
use crate::core::chain::statics::{
    bushing_generalised_nm, full_activation_forces_n, gravity_generalised_nm, ChainOptions,
    ChainSolution,
};

/// Linear interpolation between output `i` and `i + 1` at weight `w`.
fn lerp(a: f64, b: f64, w: f64) -> f64 {
    a + (b - a) * w
}

/// The output before `t_s` and the weight of the one after.
fn bracket(time_s: &[f64], t_s: f64) -> (usize, f64) {
    let n = time_s.len();
    if n < 2 {
        return (0, 0.0);
    }
    let i = time_s.partition_point(|t| *t <= t_s).clamp(1, n - 1) - 1;
    let w = ((t_s - time_s[i]) / (time_s[i + 1] - time_s[i])).clamp(0.0, 1.0);
    (i, w)
}

/// The run at `t_s` as a solved pose for the scene and the forces panel:
/// the coordinates and the joint reactions interpolated between outputs,
/// the muscles at their held tensions (none at rest).
pub fn frame_at(model: &ChainModel, run: &MotionRun, t_s: f64) -> ChainSolved {
    let tr = &run.trajectory;
    let (i, w) = bracket(&tr.time_s, t_s);
    let j = (i + 1).min(tr.q_rad.len() - 1);
    let q: Vec<f64> = tr.q_rad[i]
        .iter()
        .zip(&tr.q_rad[j])
        .map(|(a, b)| lerp(*a, *b, w))
        .collect();
    let kin = ChainKinematics::unchecked(model, &q);
    let paths = chain_paths(model, &kin);
    let full = full_activation_forces_n(model, &paths, Default::default());
    let force: Vec<f64> = run.loads[i]
        .tension_n
        .iter()
        .zip(&run.loads[j].tension_n)
        .map(|(a, b)| lerp(*a, *b, w))
        .collect();
    // The activation state where the muscles are driven; else the share
    // of the force at full activation a held tension is.
    let activation = match (tr.activation.get(i), tr.activation.get(j)) {
        (Some(a), Some(b)) => a.iter().zip(b).map(|(x, y)| lerp(*x, *y, w)).collect(),
        _ => force
            .iter()
            .zip(&full)
            .map(|(f, m)| {
                if *m > 0.0 {
                    (f / m).clamp(0.0, 1.0)
                } else {
                    0.0
                }
            })
            .collect(),
    };
    let loads = run.request.loads(model);
    let reactions = run.loads[i]
        .reactions
        .iter()
        .zip(&run.loads[j].reactions)
        .map(|(a, b)| JointReaction {
            child: a.child,
            centre_mm: joint_centre_mm(model, &kin, a.child),
            force_n: a.force_n.lerp(b.force_n, w),
            moment_nm: a.moment_nm.lerp(b.moment_nm, w),
        })
        .collect();
    let solution = ChainSolution {
        gravity_nm: gravity_generalised_nm(model, &kin, &loads),
        bushing_nm: bushing_generalised_nm(model, &kin),
        kinematics: kin,
        paths,
        full_force_n: full,
        activation,
        passive_force_n: vec![0.0; model.muscles.len()],
        force_n: force,
        options: ChainOptions::default(),
    };
    ChainSolved {
        solution,
        reactions,
    }
}

impl super::ChainState {
    /// The head restraint in the scene: its pad (translucent, across the
    /// head) and, where it touches, its push as an arrow.
    pub(super) fn add_restraint(&self, scene: &mut crate::scene::Scene, forces: bool) {
        use crate::core::chain::restraint::{HeadRestraint, PAD_RADIUS_MM};
        use crate::scene::{push_arrow, tube_matrix, SurfaceInstance, Unit};
        let Some([b, h]) = self.motion.restraint else {
            return;
        };
        let Some(axis) = HeadRestraint::new(b, h).pad_axis_mm(&self.model) else {
            return;
        };
        let half = glam::DVec3::Y * 110.0;
        scene.surfaces.push(SurfaceInstance {
            unit: Unit::Cylinder,
            world_from_unit: tube_matrix(
                (axis - half).as_vec3(),
                (axis + half).as_vec3(),
                PAD_RADIUS_MM as f32,
            ),
            color: [0.45, 0.55, 0.75, 0.55],
        });
        let Some(run) = self.motion.ok_run() else {
            return;
        };
        let (i, _) = bracket(&run.trajectory.time_s, self.motion.t_s);
        if let (true, Some(c)) = (forces, run.loads.get(i).and_then(|l| l.restraint)) {
            push_arrow(scene, c.point_mm, c.force_n, [0.45, 0.75, 1.0, 1.0]);
        }
    }
}
