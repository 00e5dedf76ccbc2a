//! The meshes on the GPU: every bone and the unit cylinder, cone and sphere
//! in one vertex and one index buffer, uploaded once.

use wgpu::util::DeviceExt;

use super::{GpuMesh, Quality, Units, Vertex};
use crate::scene::anatomy::Bone;
use crate::scene::mesh::Mesh;

/// The uploaded meshes.
pub(super) struct Meshes {
    pub vertices: wgpu::Buffer,
    pub indices: wgpu::Buffer,
    pub meshes: Vec<GpuMesh>,
    pub units: Units,
}

impl Meshes {
    /// Uploads the bones' meshes, then the unit meshes (as fine as
    /// `quality` asks).
    pub fn upload(device: &wgpu::Device, bones: &[Bone], quality: Quality) -> Meshes {
        let (round, (seg, rings)) = quality.segments();
        // All meshes in one vertex and one index buffer.
        let mut verts: Vec<Vertex> = Vec::new();
        let mut idx: Vec<u32> = Vec::new();
        let mut meshes = Vec::new();
        // Indices are made global here: WebGL2 has no base vertex.
        let mut add = |m: &Mesh| {
            let base = verts.len() as u32;
            let start = idx.len() as u32;
            verts.extend(
                m.positions
                    .iter()
                    .zip(&m.normals)
                    .enumerate()
                    .map(|(i, (p, n))| Vertex {
                        position: *p,
                        normal: *n,
                        ao: m.ao.get(i).copied().unwrap_or(1.0),
                    }),
            );
            idx.extend(m.indices.iter().map(|i| i + base));
            meshes.push(GpuMesh {
                indices: start..idx.len() as u32,
            });
            meshes.len() - 1
        };
        // A software rasteriser draws the bones before subdivision (29,929
        // triangles instead of 114,982).
        for b in bones {
            add(if quality == Quality::Software {
                &b.coarse
            } else {
                &b.mesh
            });
        }
        let units = Units {
            cylinder: add(&unit_cylinder(round)),
            cone: add(&unit_cone(round)),
            sphere: add(&unit_sphere(seg, rings)),
        };
        let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("neckload vertices"),
            contents: bytemuck::cast_slice(&verts),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let indices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("neckload indices"),
            contents: bytemuck::cast_slice(&idx),
            usage: wgpu::BufferUsages::INDEX,
        });
        Meshes {
            vertices,
            indices,
            meshes,
            units,
        }
    }
}

/// A closed cylinder of radius 1 from z = 0 to z = 1.
pub fn unit_cylinder(n: usize) -> Mesh {
    let mut m = Mesh::default();
    for i in 0..=n {
        let a = std::f32::consts::TAU * i as f32 / n as f32;
        let (s, c) = a.sin_cos();
        for z in [0.0, 1.0] {
            m.positions.push([c, s, z]);
            m.normals.push([c, s, 0.0]);
        }
    }
    for i in 0..n as u32 {
        let (a, b, c, d) = (2 * i, 2 * i + 1, 2 * i + 2, 2 * i + 3);
        m.indices.extend_from_slice(&[a, c, b, b, c, d]);
    }
    for (z, nz) in [(0.0f32, -1.0f32), (1.0, 1.0)] {
        let centre = m.positions.len() as u32;
        m.positions.push([0.0, 0.0, z]);
        m.normals.push([0.0, 0.0, nz]);
        for i in 0..=n {
            let a = std::f32::consts::TAU * i as f32 / n as f32;
            m.positions.push([a.cos(), a.sin(), z]);
            m.normals.push([0.0, 0.0, nz]);
        }
        for i in 0..n as u32 {
            let (p, q) = (centre + 1 + i, centre + 2 + i);
            if nz > 0.0 {
                m.indices.extend_from_slice(&[centre, p, q]);
            } else {
                m.indices.extend_from_slice(&[centre, q, p]);
            }
        }
    }
    m
}

/// A cone of base radius 1 at z = 0 and apex at z = 1, with its base.
pub fn unit_cone(n: usize) -> Mesh {
    let mut m = Mesh::default();
    let k = std::f32::consts::FRAC_1_SQRT_2;
    for i in 0..=n {
        let a = std::f32::consts::TAU * i as f32 / n as f32;
        let (s, c) = a.sin_cos();
        m.positions.push([c, s, 0.0]);
        m.normals.push([c * k, s * k, k]);
        m.positions.push([0.0, 0.0, 1.0]);
        m.normals.push([c * k, s * k, k]);
    }
    for i in 0..n as u32 {
        let (a, apex, b) = (2 * i, 2 * i + 1, 2 * i + 2);
        m.indices.extend_from_slice(&[a, b, apex]);
    }
    let centre = m.positions.len() as u32;
    m.positions.push([0.0, 0.0, 0.0]);
    m.normals.push([0.0, 0.0, -1.0]);
    for i in 0..=n {
        let a = std::f32::consts::TAU * i as f32 / n as f32;
        m.positions.push([a.cos(), a.sin(), 0.0]);
        m.normals.push([0.0, 0.0, -1.0]);
    }
    for i in 0..n as u32 {
        m.indices
            .extend_from_slice(&[centre, centre + 2 + i, centre + 1 + i]);
    }
    m
}

/// A UV sphere of radius 1.
pub fn unit_sphere(seg: usize, rings: usize) -> Mesh {
    let mut m = Mesh::default();
    for r in 0..=rings {
        let th = std::f32::consts::PI * r as f32 / rings as f32;
        for s in 0..=seg {
            let ph = std::f32::consts::TAU * s as f32 / seg as f32;
            let p = [th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos()];
            m.positions.push(p);
            m.normals.push(p);
        }
    }
    let w = seg as u32 + 1;
    for r in 0..rings as u32 {
        for s in 0..seg as u32 {
            let (a, b, c, d) = (
                r * w + s,
                r * w + s + 1,
                (r + 1) * w + s,
                (r + 1) * w + s + 1,
            );
            m.indices.extend_from_slice(&[a, c, b, b, c, d]);
        }
    }
    m
}
