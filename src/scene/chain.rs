//! The scene of a chain model (HYOID 1.2): its own bones placed by its
//! kinematics, the muscles along their via points coloured by activation
//! and thickened by force, and each joint's reaction as an arrow.
//!
//! The bone meshes are the ones the paper's model draws (`assets/bones/`,
//! registered to its points); each carries the inverse of its
//! registration, so the same GPU meshes are placed in HYOID's own frame.

use glam::Mat4;

use super::anatomy::Bone;
use super::{
    bone_instance, brighten, mat4, muscle_radius_mm, push_arrow, Marker, Pick, Scene, SceneStyle,
    Tube, BONE_RGBA, FR_RGBA, INACTIVE_RGBA,
};
use crate::core::chain::kinematics::OSIM_FROM_MODEL_AXES;
use crate::core::chain::model::ChainModel;
use crate::core::chain::reactions::JointReaction;
use crate::core::chain::statics::ChainSolution;

/// Where a bone sits in a chain model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChainBone {
    /// The chain model's body that carries it.
    pub body: usize,
    /// The mesh placed at the chain model's neutral pose (model frame, mm).
    pub neutral_from_mesh: Mat4,
}

/// Each bone's place in `model`, or `None` for a bone whose HYOID body
/// the model lacks (it is not drawn).
///
/// Behavior: the mesh goes back to HYOID's ground by the inverse of its
/// registration, then to the chain model's origin (the T1–C7 joint centre,
/// `opensim_origin_m`).
pub fn chain_bones(model: &ChainModel, bones: &[Bone]) -> Vec<Option<ChainBone>> {
    let origin_mm = (OSIM_FROM_MODEL_AXES.transpose() * model.opensim_origin_m * 1000.0).as_vec3();
    bones
        .iter()
        .map(|b| {
            model.body(&b.osim_body).map(|body| ChainBone {
                body,
                neutral_from_mesh: Mat4::from_translation(-origin_mm) * b.hyoid_from_mesh,
            })
        })
        .collect()
}

/// One solved pose of a chain model, as the scene needs it.
#[derive(Debug, Clone, Copy)]
pub struct ChainPose<'a> {
    pub model: &'a ChainModel,
    pub solution: &'a ChainSolution,
    pub reactions: &'a [JointReaction],
}

/// A muscle's colour for an activation 0…1: grey at its minimum (the
/// optimisation's floor: the muscle does no work beyond it), orange when
/// just above, dark red at full (√ activation, so that the few per cent a
/// neutral pose asks are visible).
pub fn activation_rgba(activation: f64, minimum: f64) -> super::Rgba {
    if activation <= minimum + 1e-4 {
        return INACTIVE_RGBA;
    }
    let t = activation.clamp(0.0, 1.0).sqrt() as f32;
    let lerp = |a: f32, b: f32| a + (b - a) * t;
    [lerp(1.0, 0.75), lerp(0.55, 0.02), lerp(0.10, 0.02), 1.0]
}

/// Builds the scene of a solved chain pose.
pub fn build_chain_scene(
    pose: ChainPose<'_>,
    bones: &[Option<ChainBone>],
    style: SceneStyle,
) -> Scene {
    let mut scene = Scene::default();
    let kin = &pose.solution.kinematics;
    for (i, b) in bones.iter().enumerate() {
        let Some(b) = b else { continue };
        let world_from_mesh = mat4(&kin.world_from_body[b.body]) * b.neutral_from_mesh;
        scene.bones.push(bone_instance(i, world_from_mesh, style));
    }
    push_meshless_bodies(&mut scene, pose, bones);
    if style.show_muscles {
        push_chain_muscles(&mut scene, pose, style);
        push_dampers(&mut scene, pose, style);
    }
    if style.show_forces {
        for r in pose.reactions {
            push_arrow(&mut scene, r.centre_mm, r.force_n, FR_RGBA);
            scene.overlay_markers.push(Marker {
                centre_mm: r.centre_mm.as_vec3(),
                radius_mm: 2.0,
                color: FR_RGBA,
            });
        }
    }
    scene
}

/// A body no bone mesh stands for (the nine-body chain's): a bead at its
/// centre of mass, the head a ball (a fixed body too, T1).
fn push_meshless_bodies(scene: &mut Scene, pose: ChainPose<'_>, bones: &[Option<ChainBone>]) {
    let kin = &pose.solution.kinematics;
    let head = pose.model.head();
    for (b, body) in pose.model.bodies.iter().enumerate() {
        if bones.iter().flatten().any(|c| c.body == b) || body.mass_kg <= 0.0 {
            continue;
        }
        scene.markers.push(Marker {
            centre_mm: kin.point_mm(b, body.com_mm).as_vec3(),
            radius_mm: if Some(b) == head { 42.0 } else { 7.0 },
            color: BONE_RGBA,
        });
    }
}

/// Colour of a damper (seed 001's muscles): steel.
const DAMPER_RGBA: super::Rgba = [0.45, 0.55, 0.70, 1.0];

/// Each damper as tubes through its points; its pick index follows the
/// muscles' (`muscles.len() + d`).
fn push_dampers(scene: &mut Scene, pose: ChainPose<'_>, style: SceneStyle) {
    let kin = &pose.solution.kinematics;
    let n = pose.model.muscles.len();
    for (d, damper) in pose.model.dampers.iter().enumerate() {
        let mut color = DAMPER_RGBA;
        if style.highlight == Some(Pick::Muscle(n + d)) {
            color = brighten(color);
        }
        let pts: Vec<_> = damper
            .path
            .iter()
            .map(|p| kin.point_mm(p.body, p.xyz_mm).as_vec3())
            .collect();
        for ab in pts.windows(2) {
            scene.tubes.push(Tube {
                a_mm: ab[0],
                b_mm: ab[1],
                radius_mm: 2.5,
                color,
                muscle: n + d,
            });
        }
    }
}

/// Each muscle as tubes through its via points.
fn push_chain_muscles(scene: &mut Scene, pose: ChainPose<'_>, style: SceneStyle) {
    let s = pose.solution;
    for (i, pts) in s.paths.points_mm.iter().enumerate() {
        let (f, a) = (s.force_n[i], s.activation[i]);
        let mut color = activation_rgba(a, pose.model.muscles[i].minimum_activation);
        if style.highlight == Some(Pick::Muscle(i)) {
            color = brighten(color);
        }
        // Thinner than the paper's 14 lines: 72 muscles share the neck.
        let radius_mm = 0.7 * muscle_radius_mm(f);
        for ab in pts.windows(2) {
            scene.tubes.push(Tube {
                a_mm: ab[0].as_vec3(),
                b_mm: ab[1].as_vec3(),
                radius_mm,
                color,
                muscle: i,
            });
        }
    }
}
