//! The 3D renderer (wgpu). It draws a [`Scene`] into any colour texture
//! view — the window's egui image, the browser canvas's, or an off-screen
//! texture for screenshots — through the same [`Renderer::prepare`] /
//! [`Renderer::paint`] pair.
//!
//! GPU resources (pipelines, the bone meshes, unit cylinder, cone and
//! sphere) are created once in [`Renderer::new`]; each frame only the
//! uniform and the instance buffer are written.

mod batch;
mod blit;
mod meshes;
pub mod offscreen;
mod pipeline;
mod quality;

pub use blit::Blit;
pub use meshes::{unit_cone, unit_cylinder, unit_sphere};
pub use quality::Quality;

use std::ops::Range;

use bytemuck::{Pod, Zeroable};
use glam::Vec3;

use crate::scene::anatomy::Bone;
use crate::scene::{Camera, Scene};
use meshes::Meshes;
use pipeline::Pipelines;

/// The WGSL source of the one shader.
pub const SHADER_WGSL: &str = include_str!("shader.wgsl");
/// Depth format of the 3D view.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth24Plus;
/// Colour format the renderer draws into by default (what egui samples).
///
/// Not sRGB: egui shows a texture's values as they are stored (it reads
/// its textures as gamma-encoded), so an sRGB texture, decoded on
/// sampling, showed in the window darker than the same texture saved by
/// the screenshot button or `neckload render` (the view's background 8, 9,
/// 12 on screen and 48, 53, 62 in the PNG). Stored as the shader writes
/// them, the window and every export show the same colours
/// (`tests/render.rs`), and the blending of the translucent layer and the
/// MSAA resolve act on the same values as before.
pub const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
/// Background, RGB as shown.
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
    /// Baked ambient occlusion, 0 (dark) to 1 (open).
    ao: f32,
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
        Renderer::with_quality(device, format, sample_count, bones, Quality::Full)
    }

    /// As [`Renderer::new`], with the unit meshes of `quality`.
    pub fn with_quality(
        device: &wgpu::Device,
        format: wgpu::TextureFormat,
        sample_count: u32,
        bones: &[Bone],
        quality: Quality,
    ) -> Renderer {
        let p = Pipelines::new(device, format, sample_count);
        let m = Meshes::upload(device, bones, quality);
        let instance_capacity = 256;
        let instances = Self::instance_buffer(device, instance_capacity);
        Renderer {
            format,
            sample_count,
            opaque: p.opaque,
            translucent: p.translucent,
            globals: p.globals,
            bind_group: p.bind_group,
            vertices: m.vertices,
            indices: m.indices,
            meshes: m.meshes,
            units: m.units,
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

        let (inst, draws) = batch::instances(scene, &self.units);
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
