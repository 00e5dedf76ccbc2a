//! Helpers for the UI tests: one place owns the snapshot tolerances.
#![allow(dead_code)]

use egui_kittest::{Harness, SnapshotOptions};
use neckload::app::NeckloadApp;

/// Screen size of the UI snapshots (the budget's 1280×720).
pub const UI_SIZE: [f32; 2] = [1280.0, 720.0];

/// The snapshot tolerances, for every snapshot test: per-pixel colour
/// difference threshold and how many pixels may exceed it (anti-aliasing of
/// the software rasteriser may differ by a few pixels between runs).
pub fn snapshot_options() -> SnapshotOptions {
    SnapshotOptions::new().threshold(1.5).max_failed_pixels(400)
}

/// The whole app, rendered with wgpu (on the Vulkan software rasteriser in
/// CI) at full quality, as on a GPU (the snapshots show what most users see;
/// `render::Quality` lightens the view on a software rasteriser otherwise).
pub fn app_harness() -> Harness<'static, NeckloadApp> {
    app_harness_sized(UI_SIZE)
}

/// [`app_harness`] on a screen of `size` points (a phone's, a projector's).
pub fn app_harness_sized(size: [f32; 2]) -> Harness<'static, NeckloadApp> {
    Harness::builder()
        .with_size(egui::vec2(size[0], size[1]))
        .wgpu()
        .build_eframe(|cc| {
            NeckloadApp::new_at_quality(cc, Some(neckload::render::Quality::Full))
                .expect("the built-in model loads")
        })
}

/// Sets the pose and lets the UI settle.
pub fn set_pose(h: &mut Harness<'static, NeckloadApp>, beta: f64, alpha: f64, gamma: f64) {
    h.state_mut().set_pose_deg(beta, alpha, gamma);
    h.run();
}

/// The harness at a lesson step, the body arrived at its pose.
pub fn at_lesson_step(id: &str, step: usize) -> Harness<'static, NeckloadApp> {
    let mut h = app_harness();
    h.run();
    h.state_mut().start_lesson(id, step).expect("a lesson");
    std::thread::sleep(std::time::Duration::from_millis(700));
    for _ in 0..3 {
        h.run();
    }
    h
}

/// A file dropped on the window, as the integration hands it to egui.
#[derive(Debug)]
pub struct Dropped(pub std::path::PathBuf, pub Vec<u8>);

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &std::path::Path {
        &self.0
    }
    fn bytes(&self) -> Result<Vec<u8>, String> {
        Ok(self.1.clone())
    }
}
