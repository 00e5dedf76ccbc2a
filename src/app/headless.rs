//! The whole UI off-screen: `neckload render --ui`. The app runs on a plain
//! egui context with a headless wgpu device; its 3D view renders through
//! the same [`crate::render::Renderer`] as in the window, and egui's own
//! renderer draws the frame into a texture that is read back.

use super::{Inputs, NeckloadApp};
use crate::core::Model;
use crate::render::offscreen::{self, Image};
use crate::render::Quality;

/// Renders the full UI at `width`×`height` pixels for the given inputs.
pub fn render_ui(
    model: Model,
    inputs: Inputs,
    camera: Option<crate::scene::Camera>,
    width: u32,
    height: u32,
) -> Result<Image, String> {
    render_app(
        model,
        &|app| {
            app.inputs = inputs;
            if let Some(c) = camera {
                app.camera = c;
            }
            Ok(())
        },
        width,
        height,
    )
}

/// Renders the full UI at `width`×`height` pixels, the app set up by
/// `setup` first (another model shown, a pose, a camera).
pub fn render_app(
    model: Model,
    setup: &dyn Fn(&mut NeckloadApp) -> Result<(), String>,
    width: u32,
    height: u32,
) -> Result<Image, String> {
    let rs = render_state()?;
    let ctx = egui::Context::default();
    // Off-screen pictures are for documents: always full quality.
    let mut app = NeckloadApp::build(&ctx, Some(&rs), model, Some(Quality::Full));
    setup(&mut app)?;
    let screen =
        egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(width as f32, height as f32));
    let out = run_frames(&ctx, &rs, &mut app, screen)?;
    paint(&ctx, &rs, out, width, height)
}

/// Frame times of an animation, ms: the app's update (solve, scene,
/// plots, layout) and the whole frame (update, tessellation, the 3D view
/// and the UI drawn by wgpu, read back).
pub struct FrameTimes {
    pub update_ms: Vec<f64>,
    pub frame_ms: Vec<f64>,
    /// The adapter that drew them and the 3D view's quality on it.
    pub adapter: String,
}

/// Times `frames` frames of an animation of β with the plot panel open at
/// `width`×`height` pixels, at the quality the adapter suits (as a window
/// on this machine would draw them), after a few frames to settle.
pub fn time_animation(
    model: Model,
    frames: usize,
    width: u32,
    height: u32,
) -> Result<FrameTimes, String> {
    let rs = render_state()?;
    let info = rs.adapter.get_info();
    let ctx = egui::Context::default();
    let mut app = NeckloadApp::build(&ctx, Some(&rs), model, None);
    app.apply_link("#beta=0&plots=1&play=beta");
    let screen =
        egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(width as f32, height as f32));
    run_frames(&ctx, &rs, &mut app, screen)?;
    let mut times = FrameTimes {
        update_ms: Vec::new(),
        frame_ms: Vec::new(),
        adapter: format!(
            "{} ({:?}), 3D view {:?}",
            info.name,
            info.device_type,
            app.quality()
        ),
    };
    for i in 0..frames {
        let input = egui::RawInput {
            screen_rect: Some(screen),
            time: Some(i as f64 / 60.0),
            ..Default::default()
        };
        let t0 = std::time::Instant::now();
        let mut out = ctx.run_ui(input, |ui| app.draw(ui, Some(&rs)));
        times.update_ms.push(t0.elapsed().as_secs_f64() * 1e3);
        upload_textures(&rs, &mut out);
        paint(&ctx, &rs, out, width, height)?;
        times.frame_ms.push(t0.elapsed().as_secs_f64() * 1e3);
    }
    Ok(times)
}

/// Uploads (and frees) the textures a frame's output changed.
fn upload_textures(rs: &egui_wgpu::RenderState, out: &mut egui::FullOutput) {
    let mut r = rs.renderer.write();
    for (id, deltas) in out.textures_delta.set.drain() {
        for delta in &deltas {
            r.update_texture(&rs.device, &rs.queue, id, delta);
        }
    }
    for id in out.textures_delta.free.drain() {
        r.free_texture(&id);
    }
}

/// A headless wgpu device with egui's renderer (Mesa's software Vulkan on a
/// machine without a GPU).
fn render_state() -> Result<egui_wgpu::RenderState, String> {
    let setup =
        egui_wgpu::WgpuSetup::CreateNew(egui_wgpu::WgpuSetupCreateNew::without_display_handle());
    let instance = pollster::block_on(setup.new_instance());
    let config = egui_wgpu::WgpuConfiguration {
        wgpu_setup: setup,
        ..Default::default()
    };
    pollster::block_on(egui_wgpu::RenderState::create(
        &config,
        &instance,
        None,
        egui_wgpu::RendererOptions::PREDICTABLE,
    ))
    .map_err(|e| {
        format!("no GPU adapter for the UI ({e}); on Debian install `mesa-vulkan-drivers`")
    })
}

/// Runs the app's UI a few frames (egui lays out on the first and settles
/// on the next), uploading textures; the last frame's output.
fn run_frames(
    ctx: &egui::Context,
    rs: &egui_wgpu::RenderState,
    app: &mut NeckloadApp,
    screen: egui::Rect,
) -> Result<egui::FullOutput, String> {
    let mut output = None;
    for _ in 0..4 {
        let input = egui::RawInput {
            screen_rect: Some(screen),
            ..Default::default()
        };
        let mut out = ctx.run_ui(input, |ui| app.draw(ui, Some(rs)));
        upload_textures(rs, &mut out);
        output = Some(out);
    }
    output.ok_or_else(|| "no frame".to_string())
}

/// Paints egui's output into a texture and reads it back as RGBA.
fn paint(
    ctx: &egui::Context,
    rs: &egui_wgpu::RenderState,
    out: egui::FullOutput,
    width: u32,
    height: u32,
) -> Result<Image, String> {
    let prims = ctx.tessellate(out.shapes, 1.0);
    let desc = egui_wgpu::ScreenDescriptor {
        size_in_pixels: [width, height],
        pixels_per_point: 1.0,
    };
    let texture = rs.device.create_texture(&wgpu::TextureDescriptor {
        label: Some("neckload ui"),
        size: wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: rs.target_format,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    });
    let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
    // The render state's own egui renderer holds the fonts and the 3D view.
    let mut renderer = rs.renderer.write();
    let mut enc = rs
        .device
        .create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("neckload ui"),
        });
    let user = renderer.update_buffers(&rs.device, &rs.queue, &mut enc, &prims, &desc);
    {
        let mut pass = enc
            .begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("neckload ui"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                ..Default::default()
            })
            .forget_lifetime();
        renderer.render(&mut pass, &prims, &desc);
    }
    drop(renderer);
    let mut img = offscreen::read_blocking(&rs.device, &rs.queue, enc, user, &texture)?;
    if matches!(
        rs.target_format,
        wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb
    ) {
        for p in img.rgba.chunks_exact_mut(4) {
            p.swap(0, 2);
        }
    }
    for p in img.rgba.chunks_exact_mut(4) {
        p[3] = 255;
    }
    Ok(img)
}
