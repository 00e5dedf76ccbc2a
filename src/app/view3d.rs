//! The 3D view inside egui: the renderer paints into a texture of the
//! view's size, which egui shows as an image. Orbit, pan, zoom and hover
//! picking act on that image; the screenshot button reads the same texture
//! back.

use egui::{Sense, Vec2};

use super::pick::Picker;
use crate::core::Solution;
use crate::render::offscreen;
use crate::render::{Blit, Quality, Renderer, COLOR_FORMAT};
use crate::scene::anatomy::Bone;
use crate::scene::{Camera, Pick, Scene};

struct Target {
    texture: wgpu::Texture,
    view: wgpu::TextureView,
    id: egui::TextureId,
    size: [u32; 2],
    /// On a software rasteriser: the texture bound for [`Blit`], which
    /// draws it instead of egui's image shader.
    blit: Option<wgpu::BindGroup>,
}

/// Paints the view's texture with [`Blit`] inside egui's pass.
struct BlitCallback(wgpu::BindGroup);

impl egui_wgpu::CallbackTrait for BlitCallback {
    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(blit) = resources.get::<Blit>() {
            blit.draw(pass, &self.0);
        }
    }
}

/// A pending screenshot: the frame is copied to a buffer, which maps
/// asynchronously (the browser cannot block).
struct Pending {
    buffer: wgpu::Buffer,
    row: u32,
    size: [u32; 2],
    ready: std::sync::Arc<std::sync::atomic::AtomicU8>,
}

/// The 3D view's GPU state and interaction.
pub struct View3d {
    /// How finely it is drawn (lighter on a software rasteriser).
    quality: Quality,
    renderer: Option<Renderer>,
    picker: Picker,
    target: Option<Target>,
    scene: Scene,
    dirty: bool,
    hover: Option<Pick>,
    /// What a tap (or click) named, and where: it stays named after the
    /// finger lifts, until the next tap or drag.
    tapped: Option<(Pick, egui::Pos2)>,
    label_at: Option<egui::Pos2>,
    last_camera: Option<Camera>,
    screenshot_wanted: bool,
    pending: Option<Pending>,
    /// A finished screenshot: file name and PNG bytes, or why it failed.
    finished: Option<Result<(String, Vec<u8>), String>>,
    /// Frames rendered (for tests: idle frames render nothing).
    pub renders: u64,
}

impl View3d {
    pub fn new(rs: Option<&egui_wgpu::RenderState>, bones: &[Bone], quality: Quality) -> View3d {
        if let (Some(rs), Quality::Software) = (rs, quality) {
            let mut egui_renderer = rs.renderer.write();
            if egui_renderer.callback_resources.get::<Blit>().is_none() {
                let blit = Blit::new(&rs.device, rs.target_format);
                egui_renderer.callback_resources.insert(blit);
            }
        }
        let renderer = rs.map(|rs| {
            Renderer::with_quality(
                &rs.device,
                COLOR_FORMAT,
                quality.sample_count(&rs.adapter),
                bones,
                quality,
            )
        });
        View3d {
            quality,
            renderer,
            picker: Picker::new(bones),
            target: None,
            scene: Scene::default(),
            dirty: true,
            hover: None,
            tapped: None,
            label_at: None,
            last_camera: None,
            screenshot_wanted: false,
            pending: None,
            finished: None,
            renders: 0,
        }
    }

    /// How finely the view is drawn.
    pub fn quality(&self) -> Quality {
        self.quality
    }

    pub fn mark_dirty(&mut self) {
        self.dirty = true;
    }

    pub fn request_screenshot(&mut self) {
        self.screenshot_wanted = true;
    }

    /// A finished screenshot (name and PNG), once, for the app to save.
    pub fn take_screenshot(&mut self) -> Option<Result<(String, Vec<u8>), String>> {
        self.finished.take()
    }

    /// Shows the view in the remaining space; returns what is under the mouse.
    ///
    /// `content` builds the scene for a highlight (`None`: nothing solved
    /// to show); `shot_name` names a screenshot taken now.
    pub fn show(
        &mut self,
        ui: &mut egui::Ui,
        rs: Option<&egui_wgpu::RenderState>,
        content: Option<&dyn Fn(Option<Pick>) -> Scene>,
        shot_name: &str,
        camera: &mut Camera,
    ) -> Option<Pick> {
        let size = ui.available_size().max(Vec2::splat(16.0));
        let (rect, resp) = ui.allocate_exact_size(size, Sense::click_and_drag());
        orbit_pan_zoom(ui, &resp, rect, camera);
        if resp.clicked() {
            self.tapped = resp
                .interact_pointer_pos()
                .and_then(|p| Some((self.pick_at(p, rect, camera)?, p)));
        } else if resp.drag_started() {
            self.tapped = None;
        }
        // A mouse over the view names what is under it; without one (a
        // lifted finger, the mouse elsewhere) the last tap's stays named.
        let (hover, label_at) = match resp.hover_pos() {
            Some(p) => (self.pick_at(p, rect, camera), Some(p)),
            None => (self.tapped.map(|t| t.0), self.tapped.map(|t| t.1)),
        };
        self.label_at = label_at;
        if hover != self.hover {
            self.hover = hover;
            self.dirty = true;
        }
        if self.last_camera != Some(*camera) {
            self.last_camera = Some(*camera);
            self.dirty = true;
        }

        // The scene is plain data: rebuilt on any change, with or without a GPU.
        if let (true, Some(build)) = (self.dirty, content) {
            self.scene = build(self.hover);
        }
        // The texture's pixels: the view's, times the quality's scale (a
        // software rasteriser fills a quarter of them; egui scales up).
        let ppp = ui.ctx().pixels_per_point() * self.quality.render_scale();
        let px = [
            (rect.width() * ppp).round().max(1.0) as u32,
            (rect.height() * ppp).round().max(1.0) as u32,
        ];
        let (Some(rs), Some(renderer), Some(_)) = (rs, self.renderer.as_mut(), content) else {
            placeholder(ui, rect, content.is_none());
            self.dirty = false;
            return hover;
        };
        if ensure_target(&mut self.target, rs, px, self.quality) {
            self.dirty = true;
        }
        let Some(target) = &self.target else {
            return hover;
        };
        if self.dirty {
            renderer.prepare(&rs.device, &rs.queue, &self.scene, camera, px);
            let mut enc = rs
                .device
                .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                    label: Some("neckload view"),
                });
            renderer.paint(&mut enc, &target.view);
            rs.queue.submit(std::iter::once(enc.finish()));
            self.dirty = false;
            self.renders += 1;
        }
        show_target(ui, rect, target);
        self.screenshot(ui.ctx(), rs, shot_name);
        hover
    }

    /// Where the name of what is picked goes: the mouse, or where the last
    /// tap was while no mouse is over the view.
    pub fn label_pos(&self) -> Option<egui::Pos2> {
        self.label_at
    }

    /// What lies under `p`, picked against the scene last drawn.
    fn pick_at(&self, p: egui::Pos2, rect: egui::Rect, camera: &Camera) -> Option<Pick> {
        let aspect = rect.width() / rect.height().max(1.0);
        let ndc = glam::Vec2::new(
            (p.x - rect.left()) / rect.width() * 2.0 - 1.0,
            1.0 - (p.y - rect.top()) / rect.height() * 2.0,
        );
        let (o, d) = camera.ray(ndc, aspect);
        self.picker.pick(&self.scene, o, d).map(|(p, _)| p)
    }

    /// Starts a screenshot when asked, and finishes it once the copy is mapped.
    fn screenshot(&mut self, ctx: &egui::Context, rs: &egui_wgpu::RenderState, name: &str) {
        use std::sync::atomic::Ordering;
        if self.screenshot_wanted && self.pending.is_none() {
            self.screenshot_wanted = false;
            if let Some(t) = &self.target {
                let mut enc = rs
                    .device
                    .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                        label: Some("neckload screenshot"),
                    });
                let (buffer, row) = offscreen::begin_readback(&rs.device, &mut enc, &t.texture);
                rs.queue.submit(std::iter::once(enc.finish()));
                let ready = std::sync::Arc::new(std::sync::atomic::AtomicU8::new(0));
                let flag = ready.clone();
                buffer.slice(..).map_async(wgpu::MapMode::Read, move |r| {
                    flag.store(if r.is_ok() { 1 } else { 2 }, Ordering::SeqCst)
                });
                self.pending = Some(Pending {
                    buffer,
                    row,
                    size: t.size,
                    ready,
                });
            }
        }
        let Some(p) = &self.pending else {
            return;
        };
        let _ = rs.device.poll(wgpu::PollType::Poll);
        match p.ready.load(Ordering::SeqCst) {
            0 => ctx.request_repaint(),
            1 => {
                let result = offscreen::finish_readback(&p.buffer, p.row, p.size[0], p.size[1])
                    .and_then(|img| offscreen::encode_png(&img))
                    .map(|png| (name.to_string(), png));
                self.finished = Some(result);
                self.pending = None;
                ctx.request_repaint();
            }
            _ => {
                self.finished = Some(Err("the GPU could not map the frame".into()));
                self.pending = None;
            }
        }
    }
}

/// Shows the rendered view in `rect`: by [`Blit`] on a software rasteriser,
/// as an egui image otherwise.
fn show_target(ui: &egui::Ui, rect: egui::Rect, target: &Target) {
    match &target.blit {
        Some(group) => {
            let paint = egui_wgpu::Callback::new_paint_callback(rect, BlitCallback(group.clone()));
            ui.painter().add(paint);
        }
        None => {
            ui.painter().image(
                target.id,
                rect,
                egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0)),
                egui::Color32::WHITE,
            );
        }
    }
}

/// (Re)creates the target texture when the view's size in pixels changed;
/// true if it did.
fn ensure_target(
    target: &mut Option<Target>,
    rs: &egui_wgpu::RenderState,
    px: [u32; 2],
    quality: Quality,
) -> bool {
    if target.as_ref().map(|t| t.size) == Some(px) {
        return false;
    }
    let texture = offscreen::target_texture(&rs.device, px[0], px[1]);
    let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
    let mut egui_renderer = rs.renderer.write();
    let id = match &*target {
        Some(t) => {
            egui_renderer.update_egui_texture_from_wgpu_texture(
                &rs.device,
                &view,
                wgpu::FilterMode::Linear,
                t.id,
            );
            t.id
        }
        None => egui_renderer.register_native_texture(&rs.device, &view, wgpu::FilterMode::Linear),
    };
    let blit = match quality {
        Quality::Software => egui_renderer
            .callback_resources
            .get::<Blit>()
            .map(|b| b.bind(&rs.device, &view)),
        Quality::Full => None,
    };
    *target = Some(Target {
        texture,
        view,
        id,
        size: px,
        blit,
    });
    true
}

/// What the 3D view shows without a solution or a GPU renderer.
fn placeholder(ui: &egui::Ui, rect: egui::Rect, no_solution: bool) {
    ui.painter()
        .rect_filled(rect, 0.0, egui::Color32::from_gray(20));
    let text = if no_solution {
        "no solution to show"
    } else {
        "3D view unavailable: no GPU renderer (the forces panel still works)"
    };
    ui.painter().text(
        rect.center(),
        egui::Align2::CENTER_CENTER,
        text,
        egui::FontId::proportional(16.0),
        egui::Color32::LIGHT_GRAY,
    );
}

/// Drag (one finger) to orbit, right-drag, Shift-drag or two fingers to
/// pan, scroll or pinch to zoom, double-click to reset the camera.
fn orbit_pan_zoom(ui: &egui::Ui, resp: &egui::Response, rect: egui::Rect, camera: &mut Camera) {
    let h = rect.height();
    // Two fingers pan (and pinch, through zoom_delta below); one orbits.
    let touch = ui
        .input(|i| i.multi_touch())
        .filter(|t| rect.contains(t.center_pos));
    if let Some(t) = touch {
        camera.pan(
            glam::Vec2::new(t.translation_delta.x, t.translation_delta.y),
            h,
        );
    } else if resp.dragged_by(egui::PointerButton::Primary) && !ui.input(|i| i.modifiers.shift) {
        let d = resp.drag_delta();
        camera.orbit(glam::Vec2::new(d.x, d.y), h);
    } else if resp.dragged_by(egui::PointerButton::Secondary)
        || resp.dragged_by(egui::PointerButton::Middle)
        || (resp.dragged() && ui.input(|i| i.modifiers.shift))
    {
        let d = resp.drag_delta();
        camera.pan(glam::Vec2::new(d.x, d.y), h);
    }
    if resp.hovered() || touch.is_some() {
        let (scroll, zoom) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
        if scroll != 0.0 {
            camera.zoom((scroll * 0.0025).exp());
        }
        if zoom != 1.0 {
            camera.zoom(zoom);
        }
    }
    if resp.double_clicked() {
        *camera = Camera::preset(crate::scene::View::Oblique);
    }
}

/// The screenshot's file name: pose in it, e.g. `neckload-b30-a0-g10.png`.
pub fn screenshot_name(sol: &Solution) -> String {
    use crate::core::Angle;
    let p = sol.kin.pose;
    format!(
        "{}.png",
        super::export::pose_stem([p.deg(Angle::Beta), p.deg(Angle::Alpha), p.deg(Angle::Gamma)])
    )
}
