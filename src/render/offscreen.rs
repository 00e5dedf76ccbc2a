//! Off-screen rendering: a headless wgpu device, one frame of the same
//! [`Renderer`] into a texture, read back as RGBA bytes and written as PNG.
//! Used by `neckload render`, the screenshot button and the tests.

#[cfg(not(target_arch = "wasm32"))]
use super::Renderer;
use super::COLOR_FORMAT;
#[cfg(not(target_arch = "wasm32"))]
use crate::scene::{Camera, Scene};

/// A device and queue without a window.
pub struct Gpu {
    pub adapter: wgpu::Adapter,
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
}

/// An RGBA8 image (sRGB), rows top to bottom.
#[derive(Debug, Clone, PartialEq)]
pub struct Image {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
}

impl Image {
    /// How many pixels differ from the top-left pixel by more than `tol` in
    /// some channel: 0 for a blank image.
    pub fn non_background_pixels(&self, tol: u8) -> usize {
        let bg = &self.rgba[..4.min(self.rgba.len())];
        self.rgba
            .chunks_exact(4)
            .filter(|p| p.iter().zip(bg).any(|(a, b)| a.abs_diff(*b) > tol))
            .count()
    }

    /// How many pixels differ between two images of one size.
    pub fn differing_pixels(&self, other: &Image, tol: u8) -> usize {
        self.rgba
            .chunks_exact(4)
            .zip(other.rgba.chunks_exact(4))
            .filter(|(a, b)| a.iter().zip(b.iter()).any(|(x, y)| x.abs_diff(*y) > tol))
            .count()
    }
}

#[cfg(not(target_arch = "wasm32"))]
impl Gpu {
    /// Finds an adapter (a real GPU or a software rasteriser such as Mesa's
    /// lavapipe) and opens a device on it.
    ///
    /// Returns: a message that says what to install if there is none.
    pub fn headless() -> Result<Gpu, String> {
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
        desc.backends = wgpu::Backends::VULKAN
            | wgpu::Backends::GL
            | wgpu::Backends::METAL
            | wgpu::Backends::DX12;
        let instance = wgpu::Instance::new(desc);
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter: false,
            compatible_surface: None,
            ..Default::default()
        }))
        .map_err(|e| {
            format!("no GPU adapter found ({e}); on Debian install a software renderer with `apt-get install mesa-vulkan-drivers`")
        })?;
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("neckload headless"),
            required_features: wgpu::Features::empty(),
            required_limits:
                wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits()),
            ..Default::default()
        }))
        .map_err(|e| format!("cannot open the GPU device: {e}"))?;
        Ok(Gpu {
            adapter,
            device,
            queue,
        })
    }

    /// A short description of the adapter, e.g. `llvmpipe (LLVM 15…) (Vulkan)`.
    pub fn describe(&self) -> String {
        let i = self.adapter.get_info();
        format!("{} ({:?})", i.name, i.backend)
    }
}

/// MSAA sample count to use with `adapter` for the colour format.
pub fn sample_count(adapter: &wgpu::Adapter) -> u32 {
    let f = adapter.get_texture_format_features(COLOR_FORMAT);
    if f.flags.sample_count_supported(4)
        && adapter
            .get_texture_format_features(super::DEPTH_FORMAT)
            .flags
            .sample_count_supported(4)
    {
        4
    } else {
        1
    }
}

/// A colour texture the renderer can paint into and that can be copied out.
pub fn target_texture(device: &wgpu::Device, width: u32, height: u32) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
        label: Some("neckload target"),
        size: wgpu::Extent3d {
            width: width.max(1),
            height: height.max(1),
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: COLOR_FORMAT,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT
            | wgpu::TextureUsages::TEXTURE_BINDING
            | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    })
}

/// Bytes per row of a read-back buffer, padded as wgpu requires.
fn padded_row(width: u32) -> u32 {
    let unpadded = width * 4;
    let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    unpadded.div_ceil(align) * align
}

/// Starts copying `texture` into a mappable buffer; returns the buffer and
/// its padded row length. Finish with [`finish_readback`] once mapped.
pub fn begin_readback(
    device: &wgpu::Device,
    encoder: &mut wgpu::CommandEncoder,
    texture: &wgpu::Texture,
) -> (wgpu::Buffer, u32) {
    let row = padded_row(texture.width());
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("neckload readback"),
        size: (row * texture.height()) as u64,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    encoder.copy_texture_to_buffer(
        texture.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(row),
                rows_per_image: None,
            },
        },
        wgpu::Extent3d {
            width: texture.width(),
            height: texture.height(),
            depth_or_array_layers: 1,
        },
    );
    (buffer, row)
}

/// Reads a mapped read-back buffer into an image.
pub fn finish_readback(
    buffer: &wgpu::Buffer,
    row: u32,
    width: u32,
    height: u32,
) -> Result<Image, String> {
    let data = buffer
        .slice(..)
        .get_mapped_range()
        .map_err(|e| format!("cannot read the frame back: {e:?}"))?;
    let mut rgba = Vec::with_capacity((width * height * 4) as usize);
    for r in data.chunks_exact(row as usize).take(height as usize) {
        rgba.extend_from_slice(&r[..(width * 4) as usize]);
    }
    drop(data);
    buffer.unmap();
    Ok(Image {
        width,
        height,
        rgba,
    })
}

/// Renders one frame off-screen and reads it back (blocking).
#[cfg(not(target_arch = "wasm32"))]
pub fn render_image(
    gpu: &Gpu,
    renderer: &mut Renderer,
    scene: &Scene,
    camera: &Camera,
    width: u32,
    height: u32,
) -> Result<Image, String> {
    let texture = target_texture(&gpu.device, width, height);
    let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
    renderer.prepare(&gpu.device, &gpu.queue, scene, camera, [width, height]);
    let mut encoder = gpu
        .device
        .create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("neckload offscreen"),
        });
    renderer.paint(&mut encoder, &view);
    read_blocking(&gpu.device, &gpu.queue, encoder, Vec::new(), &texture)
}

/// Submits `before` and `encoder` (which drew into `texture`), copies the
/// texture out and waits for it (native only: the browser cannot block).
#[cfg(not(target_arch = "wasm32"))]
pub fn read_blocking(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    mut encoder: wgpu::CommandEncoder,
    before: Vec<wgpu::CommandBuffer>,
    texture: &wgpu::Texture,
) -> Result<Image, String> {
    let (buffer, row) = begin_readback(device, &mut encoder, texture);
    let index = queue.submit(before.into_iter().chain(std::iter::once(encoder.finish())));
    let (tx, rx) = std::sync::mpsc::channel();
    buffer
        .slice(..)
        .map_async(wgpu::MapMode::Read, move |r| drop(tx.send(r)));
    device
        .poll(wgpu::PollType::Wait {
            submission_index: Some(index),
            timeout: Some(std::time::Duration::from_secs(60)),
        })
        .map_err(|e| format!("the GPU did not finish the frame: {e}"))?;
    rx.recv()
        .map_err(|e| e.to_string())?
        .map_err(|e| format!("cannot map the frame: {e}"))?;
    finish_readback(&buffer, row, texture.width(), texture.height())
}

/// Encodes an image as PNG.
pub fn encode_png(img: &Image) -> Result<Vec<u8>, String> {
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, img.width, img.height);
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
        let mut w = enc.write_header().map_err(|e| e.to_string())?;
        w.write_image_data(&img.rgba).map_err(|e| e.to_string())?;
    }
    Ok(out)
}
