//! The 3D renderer (wgpu). It draws a [`Scene`] into any colour texture
//! view — the window's egui image, the browser canvas's, or an off-screen
//! texture for screenshots — through the same [`Renderer::prepare`] /
//! [`Renderer::paint`] pair.
//!
//! GPU resources (pipelines, the bone meshes, unit cylinder, cone and
//! sphere) are created once in [`Renderer::new`]; each frame only the
//! uniform and the instance buffer are written.

pub mod offscreen;

use std::ops::Range;

use bytemuck::{Pod, Zeroable};
use glam::{Mat4, Vec3};
use wgpu::util::DeviceExt;

use crate::scene::anatomy::Bone;
use crate::scene::mesher::Mesh;
use crate::scene::{tube_matrix, Camera, Scene};

/// The WGSL source of the one shader.
pub const SHADER_WGSL: &str = include_str!("shader.wgsl");
/// Depth format of the 3D view.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth24Plus;
/// Colour format the renderer draws into by default (what egui samples).
pub const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
/// Background, linear RGB.
pub const BACKGROUND: wgpu::Color = wgpu::Color {
    r: 0.030,
    g: 0.036,
    b: 0.048,
    a: 1.0,
};

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Vertex {
    position: [f32; 3],
    normal: [f32; 3],
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Instance {
    m: [[f32; 4]; 4],
    color: [f32; 4],
}

#[repr(C)]
#[derive(Clone, Copy, Pod, Zeroable)]
struct Globals {
    clip_from_world: [[f32; 4]; 4],
    eye: [f32; 4],
    light_dir: [f32; 4],
}

#[derive(Debug, Clone)]
struct GpuMesh {
    indices: Range<u32>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Layer {
    Opaque,
    Translucent,
    Overlay,
}

struct Draw {
    layer: Layer,
    mesh: usize,
    instances: Range<u32>,
}

struct Targets {
    size: [u32; 2],
    msaa: Option<wgpu::TextureView>,
    depth: wgpu::TextureView,
}

/// Unit meshes after the bones.
#[derive(Debug, Clone, Copy)]
struct Units {
    cylinder: usize,
    cone: usize,
    sphere: usize,
}

/// Draws scenes; see the module doc.
pub struct Renderer {
    format: wgpu::TextureFormat,
    sample_count: u32,
    opaque: wgpu::RenderPipeline,
    translucent: wgpu::RenderPipeline,
    globals: wgpu::Buffer,
    bind_group: wgpu::BindGroup,
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    meshes: Vec<GpuMesh>,
    units: Units,
    instances: wgpu::Buffer,
    instance_capacity: usize,
    draws: Vec<Draw>,
    targets: Option<Targets>,
}

impl Renderer {
    /// Creates the pipelines and uploads the meshes.
    ///
    /// `format` is the colour format of the views it will paint into;
    /// `sample_count` 1 or 4 (MSAA).
    pub fn new(
        device: &wgpu::Device,
        format: wgpu::TextureFormat,
        sample_count: u32,
        bones: &[Bone],
    ) -> Renderer {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("neckload shader"),
            source: wgpu::ShaderSource::Wgsl(SHADER_WGSL.into()),
        });
        let bind_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("neckload globals"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: wgpu::BufferSize::new(std::mem::size_of::<Globals>() as u64),
                },
                count: None,
            }],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("neckload layout"),
            bind_group_layouts: &[Some(&bind_layout)],
            immediate_size: 0,
        });
        let pipeline = |label: &str,
                        blend: Option<wgpu::BlendState>,
                        depth_write: bool,
                        cull: Option<wgpu::Face>| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(&layout),
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some("vs_main"),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    buffers: &[
                        Some(wgpu::VertexBufferLayout {
                            array_stride: std::mem::size_of::<Vertex>() as u64,
                            step_mode: wgpu::VertexStepMode::Vertex,
                            attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3],
                        }),
                        Some(wgpu::VertexBufferLayout {
                            array_stride: std::mem::size_of::<Instance>() as u64,
                            step_mode: wgpu::VertexStepMode::Instance,
                            attributes: &wgpu::vertex_attr_array![2 => Float32x4, 3 => Float32x4, 4 => Float32x4, 5 => Float32x4, 6 => Float32x4],
                        }),
                    ],
                },
                primitive: wgpu::PrimitiveState {
                    topology: wgpu::PrimitiveTopology::TriangleList,
                    front_face: wgpu::FrontFace::Ccw,
                    cull_mode: cull,
                    ..Default::default()
                },
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(depth_write),
                    depth_compare: Some(wgpu::CompareFunction::Less),
                    stencil: wgpu::StencilState::default(),
                    bias: wgpu::DepthBiasState::default(),
                }),
                multisample: wgpu::MultisampleState { count: sample_count, mask: !0, alpha_to_coverage_enabled: false },
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some("fs_main"),
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                    targets: &[Some(wgpu::ColorTargetState { format, blend, write_mask: wgpu::ColorWrites::ALL })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let opaque = pipeline("neckload opaque", None, true, Some(wgpu::Face::Back));
        let translucent = pipeline(
            "neckload translucent",
            Some(wgpu::BlendState::ALPHA_BLENDING),
            false,
            None,
        );

        let globals = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("neckload globals"),
            size: std::mem::size_of::<Globals>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("neckload globals"),
            layout: &bind_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: globals.as_entire_binding(),
            }],
        });

        // All meshes in one vertex and one index buffer.
        let mut verts: Vec<Vertex> = Vec::new();
        let mut idx: Vec<u32> = Vec::new();
        let mut meshes = Vec::new();
        // Indices are made global here: WebGL2 has no base vertex.
        let mut add = |m: &Mesh| {
            let base = verts.len() as u32;
            let start = idx.len() as u32;
            verts.extend(m.positions.iter().zip(&m.normals).map(|(p, n)| Vertex {
                position: *p,
                normal: *n,
            }));
            idx.extend(m.indices.iter().map(|i| i + base));
            meshes.push(GpuMesh {
                indices: start..idx.len() as u32,
            });
            meshes.len() - 1
        };
        for b in bones {
            add(&b.mesh);
        }
        let units = Units {
            cylinder: add(&unit_cylinder(20)),
            cone: add(&unit_cone(20)),
            sphere: add(&unit_sphere(18, 12)),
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
        let instance_capacity = 256;
        let instances = Self::instance_buffer(device, instance_capacity);
        Renderer {
            format,
            sample_count,
            opaque,
            translucent,
            globals,
            bind_group,
            vertices,
            indices,
            meshes,
            units,
            instances,
            instance_capacity,
            draws: Vec::new(),
            targets: None,
        }
    }

    fn instance_buffer(device: &wgpu::Device, n: usize) -> wgpu::Buffer {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("neckload instances"),
            size: (n * std::mem::size_of::<Instance>()) as u64,
            usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        })
    }

    /// The colour format this renderer paints into.
    pub fn format(&self) -> wgpu::TextureFormat {
        self.format
    }

    /// Uploads the frame's data: camera, instances; (re)creates the depth and
    /// MSAA targets for `size` (pixels) when it changed.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        scene: &Scene,
        camera: &Camera,
        size: [u32; 2],
    ) {
        let size = [size[0].max(1), size[1].max(1)];
        if self.targets.as_ref().map(|t| t.size) != Some(size) {
            self.targets = Some(self.create_targets(device, size));
        }
        let aspect = size[0] as f32 / size[1] as f32;
        let eye = camera.eye_mm();
        let to_eye = (eye - camera.target_mm).try_normalize().unwrap_or(Vec3::Z);
        let light = (to_eye + Vec3::Z * 0.6 + to_eye.cross(Vec3::Z) * 0.35)
            .try_normalize()
            .unwrap_or(Vec3::Z);
        let g = Globals {
            clip_from_world: camera.clip_from_world(aspect).to_cols_array_2d(),
            eye: eye.extend(1.0).to_array(),
            light_dir: light.extend(0.0).to_array(),
        };
        queue.write_buffer(&self.globals, 0, bytemuck::bytes_of(&g));

        let mut inst: Vec<Instance> = Vec::new();
        self.draws.clear();
        let group = |layer: Layer,
                     mesh: usize,
                     items: &mut dyn Iterator<Item = Instance>,
                     inst: &mut Vec<Instance>,
                     draws: &mut Vec<Draw>| {
            let start = inst.len() as u32;
            inst.extend(items);
            if inst.len() as u32 > start {
                draws.push(Draw {
                    layer,
                    mesh,
                    instances: start..inst.len() as u32,
                });
            }
        };
        let mut draws = Vec::new();
        for b in &scene.bones {
            if b.mesh < self.units.cylinder {
                group(
                    Layer::Opaque,
                    b.mesh,
                    &mut std::iter::once(Instance {
                        m: b.world_from_mesh.to_cols_array_2d(),
                        color: b.color,
                    }),
                    &mut inst,
                    &mut draws,
                );
            }
        }
        group(
            Layer::Opaque,
            self.units.cylinder,
            &mut scene.tubes.iter().map(|t| Instance {
                m: tube_matrix(t.a_mm, t.b_mm, t.radius_mm).to_cols_array_2d(),
                color: t.color,
            }),
            &mut inst,
            &mut draws,
        );
        group(
            Layer::Opaque,
            self.units.sphere,
            &mut scene.markers.iter().map(|m| Instance {
                m: sphere_matrix(m.centre_mm, m.radius_mm),
                color: m.color,
            }),
            &mut inst,
            &mut draws,
        );
        for unit in [crate::scene::Unit::Sphere, crate::scene::Unit::Cylinder] {
            let mesh = match unit {
                crate::scene::Unit::Sphere => self.units.sphere,
                crate::scene::Unit::Cylinder => self.units.cylinder,
            };
            group(
                Layer::Translucent,
                mesh,
                &mut scene
                    .surfaces
                    .iter()
                    .filter(|s| s.unit == unit)
                    .map(|s| Instance {
                        m: s.world_from_unit.to_cols_array_2d(),
                        color: s.color,
                    }),
                &mut inst,
                &mut draws,
            );
        }
        // Arrows: a cylinder shaft and a cone head each.
        let parts: Vec<[Instance; 2]> = scene.arrows.iter().map(arrow_parts).collect();
        for (k, mesh) in [self.units.cylinder, self.units.cone]
            .into_iter()
            .enumerate()
        {
            group(
                Layer::Overlay,
                mesh,
                &mut parts.iter().map(|p| p[k]),
                &mut inst,
                &mut draws,
            );
        }
        group(
            Layer::Overlay,
            self.units.sphere,
            &mut scene.overlay_markers.iter().map(|m| Instance {
                m: sphere_matrix(m.centre_mm, m.radius_mm),
                color: m.color,
            }),
            &mut inst,
            &mut draws,
        );
        self.draws = draws;
        if inst.len() > self.instance_capacity {
            self.instance_capacity = inst.len().next_power_of_two();
            self.instances = Self::instance_buffer(device, self.instance_capacity);
        }
        if !inst.is_empty() {
            queue.write_buffer(&self.instances, 0, bytemuck::cast_slice(&inst));
        }
    }

    fn create_targets(&self, device: &wgpu::Device, size: [u32; 2]) -> Targets {
        let extent = wgpu::Extent3d {
            width: size[0],
            height: size[1],
            depth_or_array_layers: 1,
        };
        let tex = |label: &str, format: wgpu::TextureFormat| {
            device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size: extent,
                    mip_level_count: 1,
                    sample_count: self.sample_count,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                    view_formats: &[],
                })
                .create_view(&wgpu::TextureViewDescriptor::default())
        };
        Targets {
            size,
            msaa: (self.sample_count > 1).then(|| tex("neckload msaa", self.format)),
            depth: tex("neckload depth", DEPTH_FORMAT),
        }
    }

    /// Records the frame into `target` (a view of the size given to
    /// [`Renderer::prepare`], in this renderer's format).
    pub fn paint(&self, encoder: &mut wgpu::CommandEncoder, target: &wgpu::TextureView) {
        let Some(t) = &self.targets else {
            return;
        };
        let (view, resolve) = match &t.msaa {
            Some(m) => (m, Some(target)),
            None => (target, None),
        };
        let passes = [
            (
                wgpu::LoadOp::Clear(BACKGROUND),
                &[Layer::Opaque, Layer::Translucent][..],
                false,
            ),
            (wgpu::LoadOp::Load, &[Layer::Overlay][..], true),
        ];
        for (load, layers, last) in passes {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("neckload 3D"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view,
                    depth_slice: None,
                    resolve_target: if last { resolve } else { None },
                    ops: wgpu::Operations {
                        load,
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &t.depth,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Store,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_bind_group(0, &self.bind_group, &[]);
            pass.set_vertex_buffer(0, self.vertices.slice(..));
            pass.set_vertex_buffer(1, self.instances.slice(..));
            pass.set_index_buffer(self.indices.slice(..), wgpu::IndexFormat::Uint32);
            for layer in layers {
                pass.set_pipeline(if *layer == Layer::Translucent {
                    &self.translucent
                } else {
                    &self.opaque
                });
                for d in self.draws.iter().filter(|d| d.layer == *layer) {
                    if let Some(m) = self.meshes.get(d.mesh) {
                        pass.draw_indexed(m.indices.clone(), 0, d.instances.clone());
                    }
                }
            }
        }
    }
}

/// An arrow's shaft (unit cylinder) and head (unit cone) instances.
fn arrow_parts(a: &crate::scene::Arrow) -> [Instance; 2] {
    let len = (a.tip_mm - a.tail_mm).length();
    let head = (len * 0.28).clamp(6.0, 16.0).min(len);
    let dir = (a.tip_mm - a.tail_mm).try_normalize().unwrap_or(Vec3::Z);
    let neck = a.tip_mm - dir * head;
    [
        Instance {
            m: tube_matrix(a.tail_mm, neck, a.radius_mm).to_cols_array_2d(),
            color: a.color,
        },
        Instance {
            m: tube_matrix(neck, a.tip_mm, a.radius_mm * 2.6).to_cols_array_2d(),
            color: a.color,
        },
    ]
}

fn sphere_matrix(c: Vec3, r: f32) -> [[f32; 4]; 4] {
    Mat4::from_scale_rotation_translation(Vec3::splat(r), glam::Quat::IDENTITY, c)
        .to_cols_array_2d()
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
