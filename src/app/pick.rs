//! Hover picking: a ray from the camera against the bone meshes (parry3d
//! triangle meshes, fixed in their bodies) and the muscle lines (capsules).

use glam::{Mat4, Vec3};
use parry3d::query::{Ray, RayCast};
use parry3d::shape::{Capsule, TriMesh};

use crate::scene::anatomy::Bone;
use crate::scene::{Pick, Scene};

/// The smallest radius a muscle is picked with, mm (thin lines are hard to hit).
const MUSCLE_PICK_RADIUS_MM: f32 = 3.0;

/// Triangle meshes of the bones, built once.
pub struct Picker {
    meshes: Vec<Option<TriMesh>>,
}

impl Picker {
    pub fn new(bones: &[Bone]) -> Picker {
        let meshes = bones
            .iter()
            .map(|b| TriMesh::new(b.mesh.points(), b.mesh.triangles()).ok())
            .collect();
        Picker { meshes }
    }

    /// The nearest bone or muscle along the ray, with its distance (mm).
    pub fn pick(&self, scene: &Scene, origin: Vec3, dir: Vec3) -> Option<(Pick, f32)> {
        let mut best: Option<(Pick, f32)> = None;
        let mut consider = |p: Pick, t: f32| {
            if best.is_none_or(|(_, b)| t < b) {
                best = Some((p, t));
            }
        };
        for inst in &scene.bones {
            let Some(Some(mesh)) = self.meshes.get(inst.mesh) else {
                continue;
            };
            let inv: Mat4 = inst.world_from_mesh.inverse();
            let o = inv.transform_point3(origin);
            let d = inv.transform_vector3(dir);
            if let Some(t) = mesh.cast_local_ray(&Ray::new(o, d), 1e5, true) {
                consider(Pick::Bone(inst.mesh), t);
            }
        }
        for t in &scene.tubes {
            let c = Capsule::new(t.a_mm, t.b_mm, t.radius_mm.max(MUSCLE_PICK_RADIUS_MM));
            if let Some(hit) = c.cast_local_ray(&Ray::new(origin, dir), 1e5, true) {
                // Muscles lie on the bones' surfaces: prefer them when close.
                consider(Pick::Muscle(t.muscle), hit - 2.0);
            }
        }
        best
    }
}
