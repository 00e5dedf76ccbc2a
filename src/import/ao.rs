//! Ambient occlusion baked per vertex: the share of a hemisphere of rays
//! about the vertex normal that escapes the bones of its body within
//! [`AO_REACH_MM`].

use glam::Vec3;
use parry3d::query::{Ray, RayCast};
use parry3d::shape::TriMesh;

use crate::scene::mesh::Mesh;

/// How far a ray looks for an occluder, mm.
pub const AO_REACH_MM: f32 = 20.0;
/// Rays per vertex.
pub const AO_RAYS: usize = 48;

/// Directions on the upper (z ≥ 0) unit hemisphere, cosine-weighted, on a
/// Fibonacci spiral (deterministic).
fn hemisphere() -> Vec<Vec3> {
    let golden = std::f32::consts::PI * (3.0 - 5f32.sqrt());
    (0..AO_RAYS)
        .map(|i| {
            let r = ((i as f32 + 0.5) / AO_RAYS as f32).sqrt();
            let phi = golden * i as f32;
            Vec3::new(r * phi.cos(), r * phi.sin(), (1.0 - r * r).max(0.0).sqrt())
        })
        .collect()
}

/// Bakes `mesh.ao` against `occluders` (the body's bones, this one
/// included), each ray starting 0.05 mm off the surface.
pub fn bake(mesh: &mut Mesh, occluders: &[TriMesh]) {
    let dirs = hemisphere();
    mesh.ao = mesh
        .positions
        .iter()
        .zip(&mesh.normals)
        .map(|(p, n)| {
            let n = Vec3::from_array(*n);
            let (t, b) = n.any_orthonormal_pair();
            let o = Vec3::from_array(*p) + n * 0.05;
            let open = dirs
                .iter()
                .filter(|d| {
                    let dir = t * d.x + b * d.y + n * d.z;
                    let ray = Ray::new(o, dir);
                    !occluders
                        .iter()
                        .any(|m| m.intersects_local_ray(&ray, AO_REACH_MM))
                })
                .count();
            open as f32 / AO_RAYS as f32
        })
        .collect();
}

/// A parry triangle mesh of `mesh` (none for an empty or broken mesh).
pub fn trimesh(mesh: &Mesh) -> Option<TriMesh> {
    let v: Vec<Vec3> = mesh
        .positions
        .iter()
        .map(|p| Vec3::from_array(*p))
        .collect();
    let i: Vec<[u32; 3]> = mesh
        .indices
        .chunks_exact(3)
        .map(|t| [t[0], t[1], t[2]])
        .collect();
    TriMesh::new(v, i).ok()
}
